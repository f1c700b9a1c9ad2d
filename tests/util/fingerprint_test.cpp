// The 64-bit fingerprint of the scene, settings and image hashes: any one bit changed, any
// byte added or taken away, in whole words or in the last few bytes, changes it.
#include <cstdint>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "sr/util/fingerprint.h"

namespace {

std::uint64_t print_of(const std::vector<unsigned char>& b) {
    sr::Fingerprint f;
    f.bytes(b.data(), b.size());
    return f.h;
}

TEST(Fingerprint, EveryBitAndLengthCounts) {
    std::vector<unsigned char> base(29);  // three words and 5 bytes over
    for (std::size_t i = 0; i < base.size(); ++i) base[i] = static_cast<unsigned char>(37 * i + 11);
    std::set<std::uint64_t> seen{print_of(base)};
    for (std::size_t i = 0; i < base.size(); ++i)
        for (int bit = 0; bit < 8; ++bit) {
            std::vector<unsigned char> b = base;
            b[i] ^= static_cast<unsigned char>(1u << bit);
            EXPECT_TRUE(seen.insert(print_of(b)).second) << "byte " << i << " bit " << bit;
        }
    // Trailing zeros are bytes too: lengths 29 to 40 all differ (the last word holds its count).
    for (std::size_t n = base.size() + 1; n <= 40; ++n) {
        std::vector<unsigned char> b = base;
        b.resize(n, 0);
        EXPECT_TRUE(seen.insert(print_of(b)).second) << n << " bytes";
    }
}

// A difference in a word's top bit reaches the low half of the fingerprint (a multiply alone
// carries bits upward only: without the fold it would flip the top bit and nothing else).
TEST(Fingerprint, TheTopBitReachesTheLowHalf) {
    std::vector<unsigned char> a(16, 0), b(16, 0);
    b[7] = 0x80;  // bit 63 of the first word
    const std::uint64_t x = print_of(a), y = print_of(b);
    EXPECT_NE(x & 0xffffffffu, y & 0xffffffffu);
    // Values split across calls hash as the same bytes in one call, whole words or not.
    sr::Fingerprint whole, parts;
    const std::uint64_t v[2] = {0x0123456789abcdefull, 0xfedcba9876543210ull};
    whole.bytes(v, sizeof v);
    parts.value(v[0]);
    parts.value(v[1]);
    EXPECT_EQ(whole.h, parts.h);
}

}  // namespace
