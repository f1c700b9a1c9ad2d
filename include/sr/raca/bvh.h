#pragma once
/// A bounding-volume hierarchy over boxes, for raca's tracers: built by the binned surface-
/// area heuristic as a binary tree, then collapsed to nodes of up to four children whose
/// four boxes a ray tests at once — in one AVX2 register of 4 doubles where the processor
/// has AVX2, else in SSE2 pairs (the same arithmetic, the same results). The boxes are
/// doubles taken from the exact corners, so a box test never culls what the exact polygon
/// test would hit.
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/util/big_array.h"
#include "sr/util/numerics.h"

namespace sr::raca {

/// Four children's boxes, one lane each, laid out for loading a lane group at once.
struct alignas(32) BvhNode {
    double lo[3][4], hi[3][4];  ///< child k's box along axis a: [lo[a][k], hi[a][k]]; unused: [+inf, -inf]
    std::uint32_t first[4];     ///< child k: an inner node's index, or a leaf's first index in Bvh::order
    std::uint16_t count[4];     ///< child k: a leaf's item count; 0 for an inner node
    std::uint32_t children;     ///< lanes in use, 1 to 4 (fewer than 2 only at a root)
};

/// Its arrays are BigArrays: at a million items they are tens of MiB, touched once.
struct Bvh {
    BigArray<BvhNode> nodes;        ///< nodes[0] is the root (none: empty)
    BigArray<std::uint32_t> order;  ///< the items in leaf order
    glm::dvec3 lo{0.0}, hi{0.0};       ///< the box of every item (when not empty)
};

/// The hierarchy over `items`, item i bounded by [lo[i], hi[i]], built on `threads` (the
/// same hierarchy at any count).
Bvh build_bvh(BigArray<std::uint32_t> items, const BigArray<glm::dvec3>& lo, const BigArray<glm::dvec3>& hi,
              int threads = 1);

/// A ray as the box tests see it: its origin, the inverses of its direction's components
/// (zero where a component is zero: that slab is tested by position), and which of them
/// are negative (the ray then enters a slab through its high face).
struct SlabRay {
    glm::dvec3 origin, inv;
    bool flat[3], negative[3];
    SlabRay(const glm::dvec3& o, const glm::dvec3& d) : origin(o) {
        for (int a = 0; a < 3; ++a) {
            flat[a] = d[a] == 0;
            negative[a] = d[a] < 0;
            inv[a] = flat[a] ? 0.0 : 1.0 / d[a];
        }
    }
};

namespace bvh_detail {

using Lanes = double __attribute__((vector_size(32)));
using LaneMask = std::int64_t __attribute__((vector_size(32)));

/// Which children of `n` the ray enters with t in [0, tmax] through their boxes widened by
/// `pad`, as bits (child k: bit k), each one's entry t in `enter`. The far slab bound is
/// widened by a few ulps so that rounding never culls a hit.
[[gnu::always_inline]] inline unsigned enter_children(const BvhNode& n, const SlabRay& r, double tmax, double pad,
                                                      double (&enter)[4]) {
    constexpr double kWiden = 1 + numerics::kBoxUlps * numerics::kEpsilon;
    Lanes t0 = Lanes{} + 0.0, t1 = Lanes{} + tmax;
    LaneMask inside = LaneMask{} - 1;
    for (int a = 0; a < 3; ++a) {
        Lanes lo, hi;  // loaded by memcpy: no vector crosses a call
        std::memcpy(&lo, n.lo[a], sizeof lo);
        std::memcpy(&hi, n.hi[a], sizeof hi);
        lo -= pad;
        hi += pad;
        if (r.flat[a]) {  // parallel to the slabs: inside them or a miss
            inside &= (lo <= r.origin[a]) & (hi >= r.origin[a]);
            continue;
        }
        const Lanes tn = ((r.negative[a] ? hi : lo) - r.origin[a]) * r.inv[a];
        const Lanes tf = ((r.negative[a] ? lo : hi) - r.origin[a]) * r.inv[a] * kWiden;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
    }
    inside &= t0 <= t1;
    std::memcpy(enter, &t0, sizeof enter);
    unsigned bits = 0;
    for (unsigned k = 0; k < 4; ++k) bits |= static_cast<unsigned>(inside[k] & 1) << k;
    return bits & ((1u << n.children) - 1);
}

/// walk_bvh's body (see there), compiled into each instruction set's entry point.
template <class Visit>
[[gnu::always_inline]] inline void walk(const Bvh& bvh, const SlabRay& r, const double& tmax, double pad,
                                        std::uint64_t& boxes, Visit& visit) {
    if (bvh.nodes.empty()) return;
    // A child the ray enters waits on the stack with its entry t (the nearest is taken at
    // once), dropped if a hit has come nearer since. A node pushes at most 3 and the binary
    // tree the nodes came from is at most 80 deep.
    struct Pending {
        std::uint32_t first, count;  ///< count 0: inner node `first`; else a leaf's items
        double t;
    } stack[256];
    int top = 0;
    std::uint32_t first = 0, count = 0;
    for (;;) {
        if (count > 0) {
            for (std::uint32_t i = first; i < first + count; ++i)
                if (!visit(bvh.order[i])) return;
        } else {
            const BvhNode& n = bvh.nodes[first];
            boxes += n.children;
            double t[4];
            unsigned hits = enter_children(n, r, tmax, pad, t);
            if (hits != 0) {
                unsigned k = static_cast<unsigned>(__builtin_ctz(hits));
                hits &= hits - 1;
                if (hits == 0) {  // one child entered: straight on
                    first = n.first[k];
                    count = n.count[k];
                    continue;
                }
                // Several: pushed in order of entry, nearest on top (ties: the lower lane
                // nearer), then the nearest taken.
                const int base = top;
                for (;;) {
                    int j = top++;
                    while (j > base && stack[j - 1].t < t[k]) {
                        stack[j] = stack[j - 1];
                        --j;
                    }
                    stack[j] = {n.first[k], n.count[k], t[k]};
                    if (hits == 0) break;
                    k = static_cast<unsigned>(__builtin_ctz(hits));
                    hits &= hits - 1;
                }
                --top;
                first = stack[top].first;
                count = stack[top].count;
                continue;
            }
        }
        do {  // the next waiting child still in front of the nearest hit
            if (top == 0) return;
            --top;
        } while (stack[top].t > tmax);
        first = stack[top].first;
        count = stack[top].count;
    }
}

template <class Visit>
[[gnu::target("avx2")]] void walk_avx2(const Bvh& bvh, const SlabRay& r, const double& tmax, double pad,
                                       std::uint64_t& boxes, Visit& visit) {
    walk(bvh, r, tmax, pad, boxes, visit);
}

template <class Visit>
void walk_sse2(const Bvh& bvh, const SlabRay& r, const double& tmax, double pad, std::uint64_t& boxes,
               Visit& visit) {
    walk(bvh, r, tmax, pad, boxes, visit);
}

}  // namespace bvh_detail

/// The box tests' instruction sets: AVX2 where the processor has it (decided once).
enum class Lanes4 { Sse2, Avx2 };
Lanes4 native_lanes();

/// Visits the items of every leaf whose box the ray enters before `tmax` (read again at each
/// step: a visit may lower it), nearer boxes first; stops when `visit(item)` returns false.
/// Every box is widened by `pad`. Counts the box tests into `boxes`.
template <class Visit>
void walk_bvh(const Bvh& bvh, const SlabRay& r, const double& tmax, double pad, std::uint64_t& boxes, Visit&& visit,
              Lanes4 lanes = native_lanes()) {
    if (lanes == Lanes4::Avx2) bvh_detail::walk_avx2(bvh, r, tmax, pad, boxes, visit);
    else bvh_detail::walk_sse2(bvh, r, tmax, pad, boxes, visit);
}

}  // namespace sr::raca
