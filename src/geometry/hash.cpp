#include "sr/geometry/hash.h"

#include "sr/util/fingerprint.h"

namespace sr {

std::uint64_t image_hash(const Image& img) {
    Fingerprint f;
    f.bytes(img.pixels.data(), img.pixels.size() * sizeof(glm::vec3));
    return f.h;
}

std::uint64_t scene_hash(const PlacedScene& s) {
    Fingerprint f;
    for (const StoredObject& o : s.objects()) {
        f.value(o.positions.size());
        f.bytes(o.positions.data(), o.positions.size() * sizeof(glm::dvec3));
        f.value(o.corners.size());
        f.bytes(o.corners.data(), o.corners.size() * sizeof(std::uint32_t));
        f.bytes(o.starts.data(), o.starts.size() * sizeof(std::uint32_t));
        f.bytes(o.colors.data(), o.colors.size() * sizeof(glm::vec3));
    }
    for (const Placement& p : s.placements()) {
        f.value(p.object);
        f.value(p.matrix);
        f.value(p.mirrored);
    }
    return f.h;
}

std::uint64_t settings_hash(const UserSettings& u, const std::string& extra) {
    Fingerprint f;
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
    if (u.crease) f.value(*u.crease);  // none hashes as before there was a crease
    f.bytes(extra.data(), extra.size());
    return f.h;
}


}  // namespace sr
