#pragma once
/// Work counters for --stats: one array indexed by an enum, so that a counter added to the
/// enum is summed across workers and reported with no other line to write. The enum lists
/// the counters and ends with `count`; a table of the same length gives each its key.
#include <array>
#include <cstddef>
#include <cstdint>

#include "sr/util/stats.h"

namespace sr {

template <class E>
struct Counters {
    static constexpr std::size_t kSize = static_cast<std::size_t>(E::count);
    using Keys = std::array<const char*, kSize>;

    std::array<std::uint64_t, kSize> value{};

    std::uint64_t& operator[](E e) { return value[static_cast<std::size_t>(e)]; }
    std::uint64_t operator[](E e) const { return value[static_cast<std::size_t>(e)]; }
    Counters& operator+=(const Counters& o) {
        for (std::size_t i = 0; i < kSize; ++i) value[i] += o.value[i];
        return *this;
    }
    /// Every counter under its key, in the enum's order.
    void report(const Keys& keys, Stats& s) const {
        for (std::size_t i = 0; i < kSize; ++i) s.set(keys[i], value[i]);
    }
};

/// Whether every counter has a key: a table written shorter than its enum leaves the last
/// ones null, which the static_assert beside each table refuses.
template <std::size_t N>
constexpr bool every_key_given(const std::array<const char*, N>& keys) {
    for (const char* k : keys)
        if (k == nullptr || *k == '\0') return false;
    return true;
}

}  // namespace sr
