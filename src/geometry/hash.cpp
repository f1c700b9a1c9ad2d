#include "sr/geometry/hash.h"

#include <cstdio>
#include <cstring>

namespace sr {

namespace {

struct Fnv {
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

}  // namespace

std::uint64_t scene_hash(const Scene& s) {
    Fnv f;
    f.bytes(s.positions.data(), s.positions.size() * sizeof(glm::dvec3));
    f.bytes(s.corners.data(), s.corners.size() * sizeof(std::uint32_t));
    for (const Polygon& p : s.polygons) {
        f.value(p.first);
        f.value(p.count);
        f.value(p.color);
    }
    return f.h;
}

std::uint64_t settings_hash(const UserSettings& u, const std::string& extra) {
    Fnv f;
    f.value(u.eye);
    f.value(u.forward);
    f.value(u.up);
    f.value(u.fov);
    f.value(u.width);
    f.value(u.height);
    for (const Light& l : u.lights) {
        f.value(l.position);
        f.value(l.intensity);
        f.value(l.color);
    }
    f.value(u.ambient);
    f.value(u.kd);
    f.value(u.ks);
    f.value(u.gloss);
    f.value(u.shadow);
    f.value(u.background);
    f.bytes(extra.data(), extra.size());
    return f.h;
}

std::string hex64(std::uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

}  // namespace sr
