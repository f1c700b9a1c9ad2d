#pragma once
// The vertices of a mesh read as single-precision corners (binary STL, binary PLY, and each
// mesh Assimp gives): corners at the same position one vertex, numbered in the order they first come, each with the
// coordinates it first came with. The same position: the same floats, -0 taken as 0 (they
// compare equal), as the Assimp path's merge by position has it.
#include <cstdint>
#include <cstring>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/util/big_array.h"

namespace sr {

class VertexMerge {
public:
    /// Room for about `expected` distinct vertices without growing the table.
    explicit VertexMerge(std::size_t expected) {
        while (slots_ < 2 * expected + 2) slots_ <<= 1;
        table_.assign(slots_, kEmpty);
        keys_.reserve(expected);
        first_.reserve(expected);
    }

    /// The number of the vertex at `p`.
    std::uint32_t add(const glm::vec3& p) {
        Key key;
        std::memcpy(key.bits, &p, sizeof key.bits);
        for (std::uint32_t& b : key.bits)
            if (b == 0x80000000u) b = 0;
        std::size_t s = hash(key) & (slots_ - 1);
        while (table_[s] != kEmpty && !(keys_[table_[s]] == key)) s = (s + 1) & (slots_ - 1);
        if (table_[s] != kEmpty) return table_[s];
        const std::uint32_t v = static_cast<std::uint32_t>(keys_.size());
        table_[s] = v;
        keys_.push_back(key);
        first_.push_back(p);
        if (2 * keys_.size() > slots_) grow();
        return v;
    }

    /// The vertices' positions, in their numbers' order, appended to `out`.
    void append_to(BigArray<glm::dvec3>& out) const {
        out.reserve(out.size() + first_.size());
        for (const glm::vec3& p : first_) out.emplace_back(p);
    }

private:
    struct Key {
        std::uint32_t bits[3];
        bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
    };
    static constexpr std::uint32_t kEmpty = ~0u;
    static std::uint64_t hash(const Key& k) {
        std::uint64_t h = (std::uint64_t(k.bits[0]) << 32 | k.bits[1]) * 0x9E3779B97F4A7C15ull;
        h ^= (h >> 29) ^ (std::uint64_t(k.bits[2]) * 0xC2B2AE3D27D4EB4Full);
        return h ^ (h >> 32);
    }
    void grow() {
        slots_ <<= 1;
        table_.assign(slots_, kEmpty);
        for (std::uint32_t v = 0; v < keys_.size(); ++v) {
            std::size_t s = hash(keys_[v]) & (slots_ - 1);
            while (table_[s] != kEmpty) s = (s + 1) & (slots_ - 1);
            table_[s] = v;
        }
    }
    std::size_t slots_ = 16;
    std::vector<std::uint32_t> table_;
    std::vector<Key> keys_;
    std::vector<glm::vec3> first_;
};

}  // namespace sr
