#pragma once
/// The adaptive refinement's memory of one row's sub-pixel samples, by key: a flat table
/// with open addressing (linear probing), emptied for the next row at once by a new
/// generation stamp, doubled past half full. A hash map's node per sample, freed again
/// each row, cost more than the lookups (raca's "outside samples" time).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace sr::raca {

class SampleCache {
public:
    /// Forgets every sample.
    void clear() {
        count_ = 0;
        if (++generation_ != 0) return;
        for (Slot& s : slots_) s.stamp = 0;  // the stamps wrapped: none may look current
        generation_ = 1;
    }

    /// The sample kept for `key`, or null.
    const glm::vec3* find(std::uint64_t key) const {
        for (std::size_t i = home(key);; i = (i + 1) & (slots_.size() - 1)) {
            const Slot& s = slots_[i];
            if (s.stamp != generation_) return nullptr;
            if (s.key == key) return &s.value;
        }
    }

    /// Keeps `value` for `key` (not kept yet).
    void insert(std::uint64_t key, const glm::vec3& value) {
        if (2 * (count_ + 1) > slots_.size()) grow();
        place(key, value);
        ++count_;
    }

private:
    struct Slot {
        std::uint64_t key = 0;
        std::uint32_t stamp = 0;  ///< generation_ where the slot holds a sample of this row
        glm::vec3 value{0.0f};
    };

    std::size_t home(std::uint64_t key) const {
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
    }
    void place(std::uint64_t key, const glm::vec3& value) {
        std::size_t i = home(key);
        while (slots_[i].stamp == generation_) i = (i + 1) & (slots_.size() - 1);
        slots_[i] = {key, generation_, value};
    }
    void grow() {
        std::vector<Slot> old(slots_.size() * 2);
        old.swap(slots_);
        --shift_;
        const std::uint32_t live = generation_;
        generation_ = 1;  // the new table's stamps are all 0
        for (const Slot& s : old)
            if (s.stamp == live) place(s.key, s.value);
    }

    static constexpr int kFirstBits = 10;
    std::vector<Slot> slots_ = std::vector<Slot>(std::size_t(1) << kFirstBits);
    int shift_ = 64 - kFirstBits;
    std::uint32_t generation_ = 1;
    std::size_t count_ = 0;
};

}  // namespace sr::raca
