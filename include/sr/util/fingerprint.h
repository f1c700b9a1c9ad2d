#pragma once
/// A 64-bit fingerprint of bytes, for the scene, settings and image hashes: FNV-1a's step
/// (xor, then multiply by its prime) on 8-byte words rather than on bytes, with a fold of
/// the high half into the low after each step (a multiply carries bits upward only, so a
/// difference in a word's top bit would otherwise reach the top bit alone). One step per 8
/// bytes: a 1M-polygon scene's 80 MB are hashed in about 15 ms, not 100.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace sr {

struct Fingerprint {
    std::uint64_t h = 1469598103934665603ull;
    void bytes(const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        std::size_t i = 0;
        for (; i + 8 <= n; i += 8) {
            std::uint64_t w;
            std::memcpy(&w, b + i, sizeof w);
            step(w);
        }
        if (i < n) {  // the last bytes as one word, their count in its top byte
            std::uint64_t w = static_cast<std::uint64_t>(n - i) << 56;
            std::memcpy(&w, b + i, n - i);
            step(w);
        }
    }
    template <class T>
    void value(const T& v) {
        bytes(&v, sizeof v);
    }

private:
    void step(std::uint64_t w) {
        h = (h ^ w) * 1099511628211ull;
        h ^= h >> 32;
    }
};

/// 16 lower-case hex digits.
std::string hex64(std::uint64_t v);

}  // namespace sr
