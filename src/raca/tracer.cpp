#include "sr/raca/tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace sr::raca {

/// A ray with a frame (u, v) perpendicular to its direction. A polygon is hit where the
/// origin lies inside the polygon's corners projected onto (u, v) — the same projection
/// for every polygon, so two polygons that share an edge see exactly the same edge and no
/// ray slips between them (a watertight test, after Woop, Benthin and Wald 2013).
struct Tracer::RaySpace {
    Ray ray;
    glm::dvec3 u, v;
    glm::dvec3 inv_dir;
    explicit RaySpace(const Ray& r) : ray(r) {
        const glm::dvec3& d = r.direction;
        glm::dvec3 a = std::abs(d.x) < std::abs(d.y) ? (std::abs(d.x) < std::abs(d.z) ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1))
                                                     : (std::abs(d.y) < std::abs(d.z) ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
        u = glm::normalize(glm::cross(d, a));
        v = glm::normalize(glm::cross(d, u));
        // A zero component has no inverse: its slab is tested by position (flat_axis).
        for (int a = 0; a < 3; ++a) {
            flat_axis[a] = d[a] == 0;
            inv_dir[a] = flat_axis[a] ? 0.0 : 1.0 / d[a];
        }
    }
    bool flat_axis[3];  ///< the direction is parallel to this axis's slabs
};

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

Tracer::Tracer(const Scene& scene, Accel accel) : scene_(scene), accel_(accel) {
    if (accel_ == Accel::Bvh) build_bvh();
}

bool Tracer::hit_polygon(const RaySpace& rs, std::uint32_t index, double tmin, double& t, std::uint64_t& tests) const {
    const Polygon& p = scene_.polygons[index];
    if (p.degenerate()) return false;
    ++tests;
    const double denom = glm::dot(p.normal, rs.ray.direction);
    if (denom == 0) return false;  // parallel to the plane (edge-on): never hit
    const double tt = (p.offset - glm::dot(p.normal, rs.ray.origin)) / denom;
    if (!(tt > tmin)) return false;
    // Crossing number of the origin in ray space, half-open in v: an edge counts when it
    // crosses v = 0 at u > 0. The sign is computed from the edge's two ends symmetrically
    // (a×b and (b.v - a.v) both flip for the reversed edge), so neighbours agree exactly.
    bool inside = false;
    const glm::dvec3& last = scene_.corner_position(p, p.count - 1);
    double au = glm::dot(last - rs.ray.origin, rs.u), av = glm::dot(last - rs.ray.origin, rs.v);
    for (std::uint32_t k = 0; k < p.count; ++k) {
        const glm::dvec3 q = scene_.corner_position(p, k) - rs.ray.origin;
        const double bu = glm::dot(q, rs.u), bv = glm::dot(q, rs.v);
        if ((av > 0) != (bv > 0)) {
            const double cross = au * bv - bu * av;
            if ((cross > 0) == (bv > av) && cross != 0) inside = !inside;
        }
        au = bu;
        av = bv;
    }
    if (!inside) return false;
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
        ++c.object_sphere_tests;
        if (!hits_sphere(rs.ray, n.sphere, tmin, tmax)) continue;
        for (std::uint32_t i = n.first_polygon; i < n.first_polygon + n.polygon_count; ++i) {
            ++c.polygon_sphere_tests;
            if (hits_sphere(rs.ray, scene_.polygons[i].sphere, tmin, tmax))
                if (!visit(i)) return;
        }
        for (std::uint32_t k = 0; k < n.child_count; ++k) {
            if (top < 256) stack[top++] = n.first_child + k;
            else overflow.push_back(n.first_child + k);
        }
    }
}

template <class Visit>
void Tracer::walk_bvh(const RaySpace& rs, const double& tmax, Visit&& visit, TraceCounts& c) const {
    if (bvh_.empty()) return;
    const glm::dvec3& o = rs.ray.origin;
    const glm::dvec3& inv = rs.inv_dir;
    // Where the ray enters node n's box, or +inf if it misses it before tmax. The far slab
    // bound is widened by a few ulps so rounding never culls a hit.
    constexpr double kMiss = std::numeric_limits<double>::infinity();
    // Counted here and added once at the end: a counter kept in memory through the loop
    // costs a store per box.
    struct Tally {
        std::uint64_t boxes = 0;
        TraceCounts& c;
        ~Tally() { c.box_tests += boxes; }
    } tally{0, c};
    auto enter = [&](const BvhNode& n) {
        ++tally.boxes;
        double t0 = 0, t1 = tmax;
        for (int a = 0; a < 3; ++a) {
            if (rs.flat_axis[a]) {  // parallel to the slabs: inside them or a miss
                if (o[a] < n.lo[a] || o[a] > n.hi[a]) return kMiss;
                continue;
            }
            double lo = (n.lo[a] - o[a]) * inv[a], hi = (n.hi[a] - o[a]) * inv[a];
            if (lo > hi) std::swap(lo, hi);
            t0 = std::max(t0, lo);
            t1 = std::min(t1, hi * (1 + 4 * std::numeric_limits<double>::epsilon()));
        }
        return t0 <= t1 ? t0 : kMiss;
    };
    // Both children's boxes are tested at their parent: the nearer is entered at once, the
    // farther waits on the stack with its entry t, dropped if a hit has come nearer since.
    struct Pending {
        std::uint32_t node;
        double t;
    } stack[128];
    int top = 0;
    if (enter(bvh_[0]) == kMiss) return;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode& n = bvh_[node];
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
                if (!visit(order_[i])) return;
        } else {
            const std::uint32_t left = node + 1, right = n.first;
            const double tl = enter(bvh_[left]), tr = enter(bvh_[right]);
            if (tl != kMiss && tr != kMiss) {
                const bool left_first = tl <= tr;
                stack[top++] = {left_first ? right : left, left_first ? tr : tl};
                node = left_first ? left : right;
                continue;
            }
            if (tl != kMiss || tr != kMiss) {
                node = tl != kMiss ? left : right;
                continue;
            }
        }
        do {  // the next waiting node still in front of the nearest hit
            if (top == 0) return;
            --top;
        } while (stack[top].t > tmax);
        node = stack[top].node;
    }
}

Hit Tracer::nearest(const Ray& ray, double tmin, TraceCounts& c) const {
    RaySpace rs(ray);
    Hit best;
    double tmax = std::numeric_limits<double>::infinity();
    std::uint64_t tests = 0;  // in a register; added to c once
    auto visit = [&](std::uint32_t i) {
        double t;
        if (hit_polygon(rs, i, tmin, t, tests)) {
            const double tol = 1e-9 * best.t;
            if (best.polygon < 0 || t < best.t - tol || (t <= best.t + tol && i < best.polygon)) {
                best.t = t;
                best.polygon = i;
                tmax = t * (1 + 1e-9);  // still admits ties within the tolerance
            }
        }
        return true;
    };
    if (accel_ == Accel::Spheres) walk_spheres(rs, tmin, tmax, visit, c);
    else walk_bvh(rs, tmax, visit, c);
    c.polygon_tests += tests;
    return best;
}

bool Tracer::blocked(const Ray& ray, double tmin, double tmax, std::int64_t skip, TraceCounts& c) const {
    RaySpace rs(ray);
    bool found = false;
    std::uint64_t tests = 0;
    auto visit = [&](std::uint32_t i) {
        double t;
        if (static_cast<std::int64_t>(i) != skip && hit_polygon(rs, i, tmin, t, tests) && t < tmax) found = true;
        return !found;
    };
    if (accel_ == Accel::Spheres) walk_spheres(rs, tmin, tmax, visit, c);
    else walk_bvh(rs, tmax, visit, c);
    c.polygon_tests += tests;
    return found;
}

void Tracer::build_bvh() {
    // Built top-down over the polygons' bounding boxes (binned SAH, see build_node).
    const std::size_t n = scene_.polygons.size();
    order_.clear();
    for (std::uint32_t i = 0; i < n; ++i)
        if (!scene_.polygons[i].degenerate()) order_.push_back(i);
    if (order_.empty()) return;
    box_lo_.assign(n, glm::dvec3(0.0));
    box_hi_.assign(n, glm::dvec3(0.0));
    for (std::uint32_t i : order_) {
        const Polygon& p = scene_.polygons[i];
        box_lo_[i] = box_hi_[i] = scene_.corner_position(p, 0);
        for (std::uint32_t k = 1; k < p.count; ++k) {
            box_lo_[i] = glm::min(box_lo_[i], scene_.corner_position(p, k));
            box_hi_[i] = glm::max(box_hi_[i], scene_.corner_position(p, k));
        }
    }
    bvh_.reserve(order_.size());
    build_node(0, static_cast<std::uint32_t>(order_.size()), 0);
    box_lo_.clear();
    box_lo_.shrink_to_fit();
    box_hi_.clear();
    box_hi_.shrink_to_fit();
}

std::uint32_t Tracer::build_node(std::uint32_t begin, std::uint32_t end, int depth) {
    const std::uint32_t index = static_cast<std::uint32_t>(bvh_.size());
    bvh_.push_back({});
    glm::dvec3 blo(std::numeric_limits<double>::max()), bhi(-std::numeric_limits<double>::max());
    glm::dvec3 clo = blo, chi = bhi;
    for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t i = order_[k];
        blo = glm::min(blo, box_lo_[i]);
        bhi = glm::max(bhi, box_hi_[i]);
        const glm::dvec3 c = box_lo_[i] + box_hi_[i];
        clo = glm::min(clo, c);
        chi = glm::max(chi, c);
    }
    bvh_[index].lo = blo;
    bvh_[index].hi = bhi;
    const std::uint32_t count = end - begin;
    auto make_leaf = [&] {
        bvh_[index].first = begin;
        bvh_[index].count = static_cast<std::uint16_t>(count);
        return index;
    };
    if (count <= 2) return make_leaf();

    // Binned surface-area heuristic: 16 bins along each axis of the centres' box; the
    // cheapest plane wins, or a leaf when splitting does not pay (leaves hold at most 8).
    constexpr int kBins = 16;
    auto area = [](const glm::dvec3& lo, const glm::dvec3& hi) {
        const glm::dvec3 e = glm::max(hi - lo, glm::dvec3(0.0));
        return e.x * e.y + e.y * e.z + e.z * e.x;
    };
    double best_cost = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_split = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const double extent = chi[axis] - clo[axis];
        if (!(extent > 0)) continue;
        struct Bin {
            glm::dvec3 lo{std::numeric_limits<double>::max()}, hi{-std::numeric_limits<double>::max()};
            std::uint32_t n = 0;
        } bins[kBins];
        const double k = kBins / extent;
        for (std::uint32_t j = begin; j < end; ++j) {
            const std::uint32_t i = order_[j];
            const int b = std::min(kBins - 1, static_cast<int>((box_lo_[i][axis] + box_hi_[i][axis] - clo[axis]) * k));
            bins[b].lo = glm::min(bins[b].lo, box_lo_[i]);
            bins[b].hi = glm::max(bins[b].hi, box_hi_[i]);
            ++bins[b].n;
        }
        double right_area[kBins];
        std::uint32_t right_n[kBins];
        glm::dvec3 rlo(std::numeric_limits<double>::max()), rhi(-std::numeric_limits<double>::max());
        std::uint32_t rn = 0;
        for (int b = kBins - 1; b > 0; --b) {
            rlo = glm::min(rlo, bins[b].lo);
            rhi = glm::max(rhi, bins[b].hi);
            rn += bins[b].n;
            right_area[b] = rn ? area(rlo, rhi) : 0;
            right_n[b] = rn;
        }
        glm::dvec3 llo(std::numeric_limits<double>::max()), lhi(-std::numeric_limits<double>::max());
        std::uint32_t ln = 0;
        for (int b = 0; b < kBins - 1; ++b) {
            llo = glm::min(llo, bins[b].lo);
            lhi = glm::max(lhi, bins[b].hi);
            ln += bins[b].n;
            if (ln == 0 || right_n[b + 1] == 0) continue;
            const double cost = ln * area(llo, lhi) + right_n[b + 1] * right_area[b + 1];
            if (cost < best_cost) {
                best_cost = cost;
                best_axis = axis;
                best_split = b + 1;
            }
        }
    }
    // A leaf costs about one polygon test per polygon; a split one box test more. Past
    // depth 48 (or when the centres coincide) split at the middle instead, which keeps the
    // depth, and so the traversal stack, bounded.
    const double leaf_cost = count * area(blo, bhi);
    if (count <= 8 && (best_axis < 0 || best_cost + 0.5 * area(blo, bhi) >= leaf_cost)) return make_leaf();
    std::uint32_t mid = begin + count / 2;
    int axis = best_axis < 0 ? 0 : best_axis;
    if (best_axis >= 0 && depth < 48) {
        const double k = kBins / (chi[axis] - clo[axis]);
        auto left_side = [&](std::uint32_t i) {
            return std::min(kBins - 1, static_cast<int>((box_lo_[i][axis] + box_hi_[i][axis] - clo[axis]) * k)) <
                   best_split;
        };
        mid = static_cast<std::uint32_t>(std::stable_partition(order_.data() + begin, order_.data() + end, left_side) -
                                         order_.data());
    } else if (best_axis >= 0) {
        std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) {
                             const double ca = box_lo_[a][axis] + box_hi_[a][axis];
                             const double cb = box_lo_[b][axis] + box_hi_[b][axis];
                             return ca != cb ? ca < cb : a < b;
                         });
    }
    build_node(begin, mid, depth + 1);  // the left child follows its parent directly
    const std::uint32_t right = build_node(mid, end, depth + 1);
    bvh_[index].first = right;
    bvh_[index].count = 0;
    return index;
}

}  // namespace sr::raca
