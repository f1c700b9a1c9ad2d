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
#include "sr/raca/bvh_packet.h"
#include "sr/util/numerics.h"

namespace sr::raca {

/// A ray with a frame (u, v) perpendicular to its direction. A polygon is hit where the
/// origin lies inside the polygon's corners projected onto (u, v) — the same projection
/// for every polygon, so two polygons that share an edge see exactly the same edge and no
/// ray slips between them (a watertight test, after Woop, Benthin and Wald 2013).
struct RayFrame {
    Ray ray;
    glm::dvec3 u, v;
    RayFrame() = default;  ///< to be assigned (a packet's room for its rays)
    explicit RayFrame(const Ray& r) : ray(r) {
        const glm::dvec3& d = r.direction;
        const glm::dvec3 a = std::abs(d.x) < std::abs(d.y)
                                 ? (std::abs(d.x) < std::abs(d.z) ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1))
                                 : (std::abs(d.y) < std::abs(d.z) ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
        u = glm::normalize(glm::cross(d, a));
        v = glm::normalize(glm::cross(d, u));
    }
};

/// The frame and the ray as the box tests see it: what a ray walked alone needs.
struct RaySpace : RayFrame {
    SlabRay slab;
    explicit RaySpace(const Ray& r) : RayFrame(r), slab(r.origin, r.direction) {}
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
bool passes_inside(const RayFrame& rs, std::uint32_t count, Corner&& corner) {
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

/// A packet's frames, component by component, for passes_inside on several rays at once.
struct FramePacket {
    double origin[3][kPacketRays], u[3][kPacketRays], v[3][kPacketRays];
    /// Lane k from frames[k] for k < n, the others from frames[0].
    void set(const RayFrame* frames, unsigned n) {
        for (unsigned k = 0; k < kPacketRays; ++k) {
            const RayFrame& f = frames[k < n ? k : 0];
            for (int a = 0; a < 3; ++a) {
                origin[a][k] = f.ray.origin[a];
                u[a][k] = f.u[a];
                v[a][k] = f.v[a];
            }
        }
    }
};

/// passes_inside for each ray of `m` at once, two lanes to an SSE2 vector: bit k set where
/// ray k passes inside. Each lane takes passes_inside's operations in its order (a dot
/// product is (x·x' + y·y') + z·z', as glm's), so each answer is the same bit.
template <class Corner>
PacketMask passes_inside(const FramePacket& f, PacketMask m, std::uint32_t count, Corner&& corner) {
    using bvh_detail::Doubles2;
    using bvh_detail::Longs2;
    using bvh_detail::load2;
    PacketMask out = 0;
    // The pairs of lanes that hold a ray of m (bit g: lanes g and g + 1); a leaf's test
    // mostly has one ray (written-out 1M: 1.33 rays a call).
    for (unsigned pairs = (m | m >> 1) & 0x55; pairs != 0; pairs &= pairs - 1) {
        const unsigned g = static_cast<unsigned>(__builtin_ctz(pairs));
        const Doubles2 ox = load2(&f.origin[0][g]), oy = load2(&f.origin[1][g]), oz = load2(&f.origin[2][g]);
        const Doubles2 ux = load2(&f.u[0][g]), uy = load2(&f.u[1][g]), uz = load2(&f.u[2][g]);
        const Doubles2 vx = load2(&f.v[0][g]), vy = load2(&f.v[1][g]), vz = load2(&f.v[2][g]);
        const glm::dvec3& last = corner(count - 1);
        Doubles2 qx = last.x - ox, qy = last.y - oy, qz = last.z - oz;
        Doubles2 au = (qx * ux + qy * uy) + qz * uz, av = (qx * vx + qy * vy) + qz * vz;
        Longs2 inside = Longs2{} + 0, a_up = av > 0.0;  // a_up: the edge's first end's av > 0
        for (std::uint32_t k = 0; k < count; ++k) {
            const glm::dvec3& c = corner(k);
            qx = c.x - ox;
            qy = c.y - oy;
            qz = c.z - oz;
            const Doubles2 bu = (qx * ux + qy * uy) + qz * uz, bv = (qx * vx + qy * vy) + qz * vz;
            const Doubles2 cross = au * bv - bu * av;
            const Longs2 b_up = bv > 0.0;
            inside ^= (a_up ^ b_up) & ~((cross > 0.0) ^ (bv > av)) & (cross != 0.0);
            au = bu;
            av = bv;
            a_up = b_up;
        }
        out |= static_cast<PacketMask>(inside[0] & 1) << g | static_cast<PacketMask>(inside[1] & 1) << (g + 1);
    }
    return out & m;
}

/// Where the ray meets the plane dot(normal, x) == offset, if at t > tmin (a ray parallel
/// to the plane, edge-on, never does).
inline bool meets_plane(const RayFrame& rs, const glm::dvec3& normal, double offset, double tmin, double& t) {
    const double denom = glm::dot(normal, rs.ray.direction);
    if (denom == 0) return false;
    const double tt = (offset - glm::dot(normal, rs.ray.origin)) / denom;
    if (!(tt > tmin)) return false;
    t = tt;
    return true;
}

/// Where the ray meets a bent polygon (sr::bent: corners off its Newell plane), whose
/// outline it passes inside: on the first triangle of its fan from corner 0 whose outline
/// it passes inside too, if at t > tmin. The point then lies in that triangle, within the
/// corners' hull, which every tracer's bounds (boxes, spheres, a copy's object-space boxes)
/// enclose as they enclose a flat polygon — where the Newell plane can be met far outside
/// them by a grazing ray, and one tracer would cull what another tests. The fan's inner
/// edges are shared, and the inside test is watertight, so a ray inside the outline is
/// inside a fan triangle (an odd number of them). The triangle's normal is scaled by a
/// power of two (exactly) before its plane is made, so nothing overflows.
template <class Corner>
bool meets_fan(const RayFrame& rs, std::uint32_t count, Corner&& corner, double tmin, double& t) {
    const glm::dvec3 a = corner(0);
    for (std::uint32_t k = 1; k + 1 < count; ++k) {
        const glm::dvec3 tri[3] = {a, corner(k), corner(k + 1)};
        if (!passes_inside(rs, 3, [&](std::uint32_t j) -> const glm::dvec3& { return tri[j]; })) continue;
        glm::dvec3 n = glm::cross(tri[1] - a, tri[2] - a);
        const double most = numerics::max_abs(n);
        if (!(most > 0)) return false;
        const int e = std::ilogb(most);
        n = glm::dvec3(std::ldexp(n.x, -e), std::ldexp(n.y, -e), std::ldexp(n.z, -e));
        return meets_plane(rs, n, glm::dot(n, a), tmin, t);
    }
    return false;
}

/// The nearest-hit rule of both renderers: a hit at t replaces the best one (t_best, index
/// best) when nearer beyond the tie tolerance, or within it and of a lower index.
inline bool nearer_hit(double t, std::int64_t index, double t_best, std::int64_t best) {
    return best < 0 || numerics::nearer(t, t_best) || (numerics::ties(t, t_best) && index < best);
}

}  // namespace sr::raca
