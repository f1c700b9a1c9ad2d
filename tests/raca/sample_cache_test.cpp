// The adaptive refinement's row memory (sample_cache.h): what is kept is found again,
// through its growth from 1024 slots and past colliding homes; nothing survives clear().
// (The stamps' wrap after 2^32 rows is not tried: that many clears take seconds.)
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <unordered_map>

#include "sr/raca/sample_cache.h"

namespace {

glm::vec3 value_of(std::uint64_t key) { return glm::vec3(static_cast<float>(key % 977), static_cast<float>(key % 31), 1.0f); }

TEST(RacaSampleCache, FindsWhatItKeptAndForgetsItOnClear) {
    sr::raca::SampleCache cache;
    std::mt19937_64 rng(11);
    for (int row = 0; row < 4; ++row) {
        std::unordered_map<std::uint64_t, glm::vec3> want;
        // Keys as the refinement makes them (column × steps, rows) and random ones, far
        // more than the first table holds.
        for (std::uint64_t x = 0; x < 3000; ++x) {
            const std::uint64_t key = row % 2 == 0 ? x * 3 + 1 : rng();
            if (want.count(key)) continue;
            ASSERT_EQ(cache.find(key), nullptr) << "row " << row << " key " << key;
            cache.insert(key, value_of(key));
            want[key] = value_of(key);
        }
        for (const auto& [key, v] : want) {
            const glm::vec3* got = cache.find(key);
            ASSERT_NE(got, nullptr) << "row " << row << " key " << key;
            EXPECT_EQ(*got, v);
        }
        cache.clear();
        for (const auto& [key, v] : want) ASSERT_EQ(cache.find(key), nullptr) << "cleared, key " << key;
    }
}

}  // namespace
