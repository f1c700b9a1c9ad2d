#pragma once
/// 64-bit FNV-1a: the fingerprint of bytes that the scene, settings and image hashes use.
#include <cstddef>
#include <cstdint>
#include <string>

namespace sr {

struct Fnv1a {
    std::uint64_t h = 1469598103934665603ull;
    void bytes(const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    }
    template <class T>
    void value(const T& v) {
        bytes(&v, sizeof v);
    }
};

/// 16 lower-case hex digits.
std::string hex64(std::uint64_t v);

}  // namespace sr
