#include "sr/raca/tracer.h"

#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sr/raca/exact_test.h"

namespace sr::raca {

namespace {

/// Whether the ray meets the sphere somewhere with t in (tmin, tmax).
bool hits_sphere(const Ray& r, const Sphere& s, double tmin, double tmax) {
    const glm::dvec3 oc = s.center - r.origin;
    const double dd = glm::dot(r.direction, r.direction);
    const double b = glm::dot(oc, r.direction) / dd;  // t of the closest approach
    const glm::dvec3 off = oc - b * r.direction;      // computed this way to avoid cancellation
    const double d2 = glm::dot(off, off), r2 = s.radius * s.radius;
    if (d2 > r2) return false;
    const double half = std::sqrt((r2 - d2) / dd);
    return b + half > tmin && b - half < tmax;
}

}  // namespace

Tracer::Tracer(const Scene& scene, Accel accel, int threads) : scene_(scene), accel_(accel) {
    if (accel_ != Accel::Bvh) return;
    // The hierarchy over the polygons' boxes; a zero-area polygon is never hit.
    const std::size_t n = scene_.polygons.size();
    auto keep = [&](std::uint32_t i) { return !scene_.polygons[i].degenerate(); };
    auto box_of = [&](std::uint32_t i, glm::dvec3& lo, glm::dvec3& hi) {
        const Polygon& p = scene_.polygons[i];
        lo = hi = scene_.corner_position(p, 0);
        for (std::uint32_t k = 1; k < p.count; ++k) {
            lo = glm::min(lo, scene_.corner_position(p, k));
            hi = glm::max(hi, scene_.corner_position(p, k));
        }
    };
    bvh_ = build_bvh(bvh_items(static_cast<std::uint32_t>(n), threads, keep, box_of), threads);
}

bool Tracer::hit_polygon(const RaySpace& rs, std::uint32_t index, double tmin, double& t, std::uint64_t& tests) const {
    const Polygon& p = scene_.polygons[index];
    if (p.degenerate()) return false;
    ++tests;
    double tt;
    auto corner = [&](std::uint32_t k) -> const glm::dvec3& { return scene_.corner_position(p, k); };
    if (p.bent) {  // its fan, not its plane (exact_test.h, meets_fan)
        if (!passes_inside(rs, p.count, corner) || !meets_fan(rs, p.count, corner, tmin, tt)) return false;
    } else if (!meets_plane(rs, p.normal, p.offset, tmin, tt) || !passes_inside(rs, p.count, corner)) {
        return false;
    }
    t = tt;
    return true;
}

template <class Visit>
void Tracer::walk_spheres(const RaySpace& rs, double tmin, const double& tmax, Visit&& visit, TraceCounts& c) const {
    // The paper's two-level culling, following the object hierarchy: a placed object's
    // sphere first, then its polygons' spheres, and only then the exact test.
    std::uint32_t stack[256];
    std::vector<std::uint32_t> overflow;
    int top = 0;
    stack[top++] = 0;
    while (top > 0 || !overflow.empty()) {
        std::uint32_t ni;
        if (!overflow.empty()) {
            ni = overflow.back();
            overflow.pop_back();
        } else {
            ni = stack[--top];
        }
        const Node& n = scene_.nodes[ni];
        ++c[TraceCount::ObjectSphereTests];
        if (!hits_sphere(rs.ray, n.sphere, tmin, tmax)) continue;
        for (std::uint32_t i = n.first_polygon; i < n.first_polygon + n.polygon_count; ++i) {
            ++c[TraceCount::PolygonSphereTests];
            if (hits_sphere(rs.ray, scene_.polygons[i].sphere, tmin, tmax))
                if (!visit(i)) return;
        }
        for (std::uint32_t k = 0; k < n.child_count; ++k) {
            if (top < 256) stack[top++] = n.first_child + k;
            else overflow.push_back(n.first_child + k);
        }
    }
}

template <WalkOrder kOrder, class Visit>
void Tracer::walk(const RaySpace& rs, double tmin, const double& tmax, Visit&& visit, TraceCounts& c) const {
    if (accel_ == Accel::Spheres) return walk_spheres(rs, tmin, tmax, visit, c);
    // Counted here and added once at the end: a counter kept in memory through the loop
    // costs a store per box.
    std::uint64_t boxes = 0;
    walk_bvh<kOrder>(bvh_, rs.slab, tmax, 0.0, boxes, visit);
    c[TraceCount::BoxTests] += boxes;
}

Hit Tracer::nearest(const Ray& ray, double tmin, TraceCounts& c) const {
    const RaySpace rs(ray);
    Hit best;
    double tmax = std::numeric_limits<double>::infinity();
    std::uint64_t tests = 0;  // in a register; added to c once
    walk<WalkOrder::NearestFirst>(rs, tmin, tmax, [&](std::uint32_t i) {
        double t;
        if (hit_polygon(rs, i, tmin, t, tests) && nearer_hit(t, i, best.t, best.polygon)) {
            best.t = t;
            best.polygon = i;
            tmax = t * (1 + numerics::kTie);  // still admits ties within the tolerance
        }
        return true;
    }, c);
    c[TraceCount::PolygonTests] += tests;
    return best;
}

bool Tracer::blocked(const Ray& ray, double tmin, double tmax, std::int64_t skip, TraceCounts& c) const {
    const RaySpace rs(ray);
    bool found = false;
    std::uint64_t tests = 0;
    walk<WalkOrder::Any>(rs, tmin, tmax, [&](std::uint32_t i) {  // any blocker will do
        double t;
        if (static_cast<std::int64_t>(i) != skip && hit_polygon(rs, i, tmin, t, tests) && t < tmax) found = true;
        return !found;
    }, c);
    c[TraceCount::PolygonTests] += tests;
    return found;
}

}  // namespace sr::raca
