#pragma once
/// raca's box tests in double precision: the four-wide BvhNode's (scenes that floats
/// cannot hold), and the same arithmetic on a WideNode's float boxes, child by child, for
/// the rare ray whose origin or direction floats cannot hold.
#include <algorithm>
#include <cstdint>
#include <cstring>

#include "sr/raca/bvh_types.h"
#include "sr/util/numerics.h"

namespace sr::raca::bvh_detail {

/// The far slab bound is widened by a few ulps so that rounding never culls a hit.
constexpr double kDoubleWiden = 1 + numerics::kBoxUlps * numerics::kEpsilon;

/// A box test, as walk() takes it: `enter` gives the children of a node the ray enters with
/// t in [0, tmax] (boxes widened by the pad) as bits, child k bit k, and each one's entry t;
/// `beyond` says whether a child entered at t can be dropped once the bound is `tmax`.
struct DoubleBoxes {
    using Node = BvhNode;
    using Dist = double;
    static constexpr unsigned kWidth = 4;
    const SlabRay& r;
    double pad;

    [[gnu::always_inline]] unsigned enter(const BvhNode& n, double tmax, double (&t)[4]) const {
        using Lanes = double __attribute__((vector_size(32)));
        using LaneMask = std::int64_t __attribute__((vector_size(32)));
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
            const Lanes tf = ((r.negative[a] ? lo : hi) - r.origin[a]) * r.inv[a] * kDoubleWiden;
            t0 = tn > t0 ? tn : t0;
            t1 = tf < t1 ? tf : t1;
        }
        inside &= t0 <= t1;
        std::memcpy(t, &t0, sizeof t);
        unsigned bits = 0;
        for (unsigned k = 0; k < 4; ++k) bits |= static_cast<unsigned>(inside[k] & 1) << k;
        return bits & ((1u << n.children) - 1);
    }
    static bool beyond(double t, double tmax) { return t > tmax; }
};

/// DoubleBoxes on a WideNode, four children at a time (a rare path). The float boxes
/// enclose the exact ones, so this is as conservative as DoubleBoxes.
struct WideDoubleBoxes {
    using Node = WideNode;
    using Dist = double;
    static constexpr unsigned kWidth = 8;
    const SlabRay& r;
    double pad;

    unsigned enter(const WideNode& n, double tmax, double (&t)[8]) const {
        unsigned bits = 0;
        for (unsigned half = 0; half < 2; ++half) {
            BvhNode h;
            for (int a = 0; a < 3; ++a)
                for (unsigned k = 0; k < 4; ++k) {
                    h.lo[a][k] = n.lo[a][4 * half + k];
                    h.hi[a][k] = n.hi[a][4 * half + k];
                }
            h.children = n.children > 4 * half ? std::min(n.children - 4 * half, 4u) : 0;
            double th[4];
            bits |= DoubleBoxes{r, pad}.enter(h, tmax, th) << 4 * half;
            std::copy(th, th + 4, t + 4 * half);
        }
        return bits;
    }
    static bool beyond(double t, double tmax) { return t > tmax; }
};

}  // namespace sr::raca::bvh_detail
