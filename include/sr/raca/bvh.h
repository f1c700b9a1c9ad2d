#pragma once
/// A bounding-volume hierarchy over boxes, for raca's tracers: built once by the binned
/// surface-area heuristic, walked nearest child first. The boxes are doubles taken from the
/// exact corners, so a box test never culls what the exact polygon test would hit.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/util/numerics.h"

namespace sr::raca {

struct BvhNode {
    glm::dvec3 lo, hi;
    std::uint32_t first;  ///< leaf: first index in Bvh::order; inner: right child (left is next)
    std::uint16_t count;  ///< leaf: item count; inner: 0
};

struct Bvh {
    std::vector<BvhNode> nodes;        ///< nodes[0] is the root (none: empty)
    std::vector<std::uint32_t> order;  ///< the items in leaf order
};

/// The hierarchy over `items`, item i bounded by [lo[i], hi[i]].
Bvh build_bvh(std::vector<std::uint32_t> items, const std::vector<glm::dvec3>& lo, const std::vector<glm::dvec3>& hi);

/// A ray as the box tests see it: its origin, the inverses of its direction's components
/// (zero where a component is zero: that slab is tested by position).
struct SlabRay {
    glm::dvec3 origin, inv;
    bool flat[3];
    SlabRay(const glm::dvec3& o, const glm::dvec3& d) : origin(o) {
        for (int a = 0; a < 3; ++a) {
            flat[a] = d[a] == 0;
            inv[a] = flat[a] ? 0.0 : 1.0 / d[a];
        }
    }
};

inline constexpr double kMissed = std::numeric_limits<double>::infinity();

/// Where the ray enters box [lo - pad, hi + pad] with t in [0, tmax], or kMissed. The far
/// slab bound is widened by a few ulps so that rounding never culls a hit.
inline double enter_box(const SlabRay& r, const BvhNode& n, double tmax, double pad) {
    double t0 = 0, t1 = tmax;
    for (int a = 0; a < 3; ++a) {
        if (r.flat[a]) {  // parallel to the slabs: inside them or a miss
            if (r.origin[a] < n.lo[a] - pad || r.origin[a] > n.hi[a] + pad) return kMissed;
            continue;
        }
        double lo = (n.lo[a] - pad - r.origin[a]) * r.inv[a], hi = (n.hi[a] + pad - r.origin[a]) * r.inv[a];
        if (lo > hi) std::swap(lo, hi);
        t0 = std::max(t0, lo);
        t1 = std::min(t1, hi * (1 + numerics::kBoxUlps * numerics::kEpsilon));
    }
    return t0 <= t1 ? t0 : kMissed;
}

/// Visits the items of every leaf whose box the ray enters before `tmax` (read again at each
/// step: a visit may lower it), nearer child first; stops when `visit(item)` returns false.
/// Counts the box tests into `boxes`.
template <class Visit>
void walk_bvh(const Bvh& bvh, const SlabRay& r, const double& tmax, double pad, std::uint64_t& boxes, Visit&& visit) {
    if (bvh.nodes.empty()) return;
    // Both children's boxes are tested at their parent: the nearer is entered at once, the
    // farther waits on the stack with its entry t, dropped if a hit has come nearer since.
    struct Pending {
        std::uint32_t node;
        double t;
    } stack[128];
    int top = 0;
    ++boxes;
    if (enter_box(r, bvh.nodes[0], tmax, pad) == kMissed) return;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode& n = bvh.nodes[node];
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
                if (!visit(bvh.order[i])) return;
        } else {
            const std::uint32_t left = node + 1, right = n.first;
            boxes += 2;
            const double tl = enter_box(r, bvh.nodes[left], tmax, pad), tr = enter_box(r, bvh.nodes[right], tmax, pad);
            if (tl != kMissed && tr != kMissed) {
                const bool left_first = tl <= tr;
                stack[top++] = {left_first ? right : left, left_first ? tr : tl};
                node = left_first ? left : right;
                continue;
            }
            if (tl != kMissed || tr != kMissed) {
                node = tl != kMissed ? left : right;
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

}  // namespace sr::raca
