#pragma once
/// The illumination model of docs/illumination.md, one function for both renderers:
///   I = Ia·C + Σ_i S_i · Ip_i · Lc_i ⊙ ( kd·C·max(0, L_i·N) + ks·(R_i·V)^n )
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "sr/file/user_file.h"
#include "sr/util/counters.h"
#include "sr/util/numerics.h"

namespace sr {

/// Work counters of the illumination function (for --stats; per thread, then summed).
enum class ShadeCount {
    Evaluations,  ///< calls of illuminate()
    Diffuse,      ///< light terms with L·N > 0 (each asks the shadow callback once)
    Specular,     ///< specular powers evaluated
    count
};
using ShadeCounts = Counters<ShadeCount>;
inline constexpr ShadeCounts::Keys kShadeKeys = {"shade.evaluations", "shade.diffuse_terms", "shade.specular_terms"};
static_assert(every_key_given(kShadeKeys), "a counter without a --stats key");

/// Lights and material of a user file, ready for shading.
struct Lighting {
    std::vector<Light> lights;
    double ambient = 0.1, kd = 0.7, ks = 0.3, gloss = 10.0;
    explicit Lighting(const UserSettings& u)
        : lights(u.lights), ambient(u.ambient), kd(u.kd), ks(u.ks), gloss(u.gloss) {}
};

/// The shadow callback of a renderer that casts no shadows.
struct NoShadows {
    double operator()(std::size_t, const glm::dvec3&) const { return 1.0; }
};

/// Light i as seen from point `p` with unit normal `n` (turned toward the eye): the vector
/// to it, its unit direction and L·N.
struct LightPath {
    glm::dvec3 to_light, l;
    double ln;
};

/// Whether light i can contribute at `p` (n as above), and its path there: it shines, has a
/// direction, and stands in front of the surface. "In front" is beyond the plane by more
/// than the rounding of L, whose direction is off by about the point's and the light's
/// magnitudes in ulps over their distance (scale-safe, docs/numerics.md); without it a light
/// lying in a plane lights speckles of full highlight on it.
inline bool light_reaches(const Lighting& lt, std::size_t i, const glm::dvec3& p, const glm::dvec3& n,
                          LightPath& path) {
    const Light& light = lt.lights[i];
    if (light.intensity == 0) return false;
    path.to_light = light.position - p;
    const double dist = glm::length(path.to_light);
    if (!(dist > 0)) return false;  // a light exactly at the point has no direction
    path.l = path.to_light / dist;
    path.ln = glm::dot(path.l, n);
    const double mag = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), std::abs(light.position.x),
                                 std::abs(light.position.y), std::abs(light.position.z)});
    return path.ln > numerics::kLightInPlaneUlps * numerics::kEpsilon * mag / dist;
}

/// Intensity at a point with unit normal `n` already turned toward the eye, unit vector `v`
/// toward the eye, colour `c`, where reach(i, path) says whether light i can contribute
/// there and with what path (light_reaches' answer; a renderer that needed it already, for
/// its shadow rays, gives it again instead of making it twice). `shadow(i, p_to_light)`
/// returns S_i; it is asked only where light i could contribute. Channels are clamped to
/// [0, 1].
template <class ReachFn, class ShadowFn>
glm::vec3 illuminate_paths(const Lighting& lt, const glm::dvec3& n, const glm::dvec3& v, const glm::vec3& c,
                           ReachFn&& reach, ShadowFn&& shadow, ShadeCounts& counts) {
    ++counts[ShadeCount::Evaluations];
    const glm::dvec3 color(c);
    glm::dvec3 out = lt.ambient * color;
    for (std::size_t i = 0; i < lt.lights.size(); ++i) {
        LightPath path;
        if (!reach(i, path)) continue;
        const Light& light = lt.lights[i];
        const glm::dvec3& l = path.l;
        const double ln = path.ln;
        ++counts[ShadeCount::Diffuse];
        const double s = shadow(i, path.to_light);
        if (s == 0) continue;
        glm::dvec3 term = lt.kd * ln * color;
        if (lt.ks > 0) {
            const glm::dvec3 r = 2.0 * ln * n - l;  // L reflected about N
            const double rv = glm::dot(r, v);
            if (rv > 0) {
                ++counts[ShadeCount::Specular];
                // rv ≤ 1 up to rounding: clamp so huge exponents cannot overflow.
                term += glm::dvec3(lt.ks * std::pow(std::min(rv, 1.0), lt.gloss));
            }
        }
        out += (s * light.intensity) * glm::dvec3(light.color) * term;
    }
    return glm::vec3(glm::clamp(out, 0.0, 1.0));
}

/// Intensity at point `p` with unit normal `n` already turned toward the eye, unit
/// vector `v` toward the eye, colour `c`. `shadow(i, p_to_light)` returns S_i; it is asked
/// only where light i could contribute (L·N > 0). Channels are clamped to [0, 1].
template <class ShadowFn>
glm::vec3 illuminate(const Lighting& lt, const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& v,
                     const glm::vec3& c, ShadowFn&& shadow, ShadeCounts& counts) {
    return illuminate_paths(lt, n, v, c, [&](std::size_t i, LightPath& path) { return light_reaches(lt, i, p, n, path); },
                            shadow, counts);
}

}  // namespace sr
