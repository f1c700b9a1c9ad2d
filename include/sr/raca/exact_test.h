#pragma once
/// The exact ray–polygon test that decides every hit, whatever found the candidate: the
/// plane, then the crossing number of the ray in a frame of its own. Both tracers call it
/// on world-space doubles, so they agree to the bit.
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "sr/geometry/camera.h"
#include "sr/raca/bvh.h"
#include "sr/util/numerics.h"

namespace sr::raca {

/// A ray with a frame (u, v) perpendicular to its direction. A polygon is hit where the
/// origin lies inside the polygon's corners projected onto (u, v) — the same projection
/// for every polygon, so two polygons that share an edge see exactly the same edge and no
/// ray slips between them (a watertight test, after Woop, Benthin and Wald 2013).
struct RaySpace {
    Ray ray;
    glm::dvec3 u, v;
    SlabRay slab;
    explicit RaySpace(const Ray& r) : ray(r), slab(r.origin, r.direction) {
        const glm::dvec3& d = r.direction;
        const glm::dvec3 a = std::abs(d.x) < std::abs(d.y)
                                 ? (std::abs(d.x) < std::abs(d.z) ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1))
                                 : (std::abs(d.y) < std::abs(d.z) ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
        u = glm::normalize(glm::cross(d, a));
        v = glm::normalize(glm::cross(d, u));
    }
};

/// Whether the ray passes inside the polygon whose world corners are corner(0..count).
/// Crossing number of the origin in ray space, half-open in v: an edge counts when it
/// crosses v = 0 at u > 0. The sign is computed from the edge's two ends symmetrically
/// (a×b and (b.v - a.v) both flip for the reversed edge), so neighbours agree exactly.
/// Without a branch per edge (whether an edge crosses is the data's coin toss): the cross
/// product is made for every edge, and stays finite: world coordinates and origins are
/// within kMaxCoordinate = 1e150, so |au|, |bv| <= 2 sqrt(3) 1e150, each product is below
/// 1.3e301 and their difference far from overflow.
template <class Corner>
bool passes_inside(const RaySpace& rs, std::uint32_t count, Corner&& corner) {
    bool inside = false;
    const glm::dvec3 last = corner(count - 1) - rs.ray.origin;
    double au = glm::dot(last, rs.u), av = glm::dot(last, rs.v);
    for (std::uint32_t k = 0; k < count; ++k) {
        const glm::dvec3 q = corner(k) - rs.ray.origin;
        const double bu = glm::dot(q, rs.u), bv = glm::dot(q, rs.v);
        const double cross = au * bv - bu * av;
        inside ^= ((av > 0) != (bv > 0)) & ((cross > 0) == (bv > av)) & (cross != 0);
        au = bu;
        av = bv;
    }
    return inside;
}

/// Where the ray meets the plane dot(normal, x) == offset, if at t > tmin (a ray parallel
/// to the plane, edge-on, never does).
inline bool meets_plane(const RaySpace& rs, const glm::dvec3& normal, double offset, double tmin, double& t) {
    const double denom = glm::dot(normal, rs.ray.direction);
    if (denom == 0) return false;
    const double tt = (offset - glm::dot(normal, rs.ray.origin)) / denom;
    if (!(tt > tmin)) return false;
    t = tt;
    return true;
}

/// The nearest-hit rule of both renderers: a hit at t replaces the best one (t_best, index
/// best) when nearer beyond the tie tolerance, or within it and of a lower index.
inline bool nearer_hit(double t, std::int64_t index, double t_best, std::int64_t best) {
    return best < 0 || numerics::nearer(t, t_best) || (numerics::ties(t, t_best) && index < best);
}

}  // namespace sr::raca
