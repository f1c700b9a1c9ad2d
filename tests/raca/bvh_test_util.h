#pragma once
// What raca's hierarchy tests share: random boxes, a build over all of them, the
// long-double reference of whether a ray enters a box, and the items a walk visits.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sr/raca/bvh.h"

namespace bvh_test {

using glm::dvec3;
using sr::raca::Bvh;
using sr::raca::BvhBoxes;
using sr::raca::Lanes4;
using sr::raca::SlabRay;

struct Boxes {
    sr::BigArray<dvec3> lo, hi;
};

/// n small boxes scattered in [-10, 10]^3 (times `scale`, plus `offset`); some flat (zero
/// thickness along one axis).
inline Boxes random_boxes(int n, std::mt19937& rng, double scale = 1, const dvec3& offset = dvec3(0)) {
    std::uniform_real_distribution<double> pos(-10, 10), size(0, 1.5);
    Boxes b;
    for (int i = 0; i < n; ++i) {
        const dvec3 c(pos(rng), pos(rng), pos(rng));
        dvec3 e(size(rng), size(rng), size(rng));
        if (i % 7 == 0) e[i % 3] = 0;
        b.lo.push_back((c - e) * scale + offset);
        b.hi.push_back((c + e) * scale + offset);
    }
    return b;
}

/// The hierarchy over all of `b`.
inline Bvh build(const Boxes& b, BvhBoxes kind = BvhBoxes::Auto, int threads = 1, std::uint32_t leaf_items = 8) {
    sr::BigArray<sr::raca::BvhItem> items;
    for (std::uint32_t i = 0; i < b.lo.size(); ++i) items.emplace_back(b.lo[i], b.hi[i], i);
    return sr::raca::build_bvh(std::move(items), threads, kind, leaf_items);
}

/// Whether the ray o + t d, t in [0, tmax], meets box [lo, hi]: in long double, by slabs.
inline bool enters(const dvec3& o, const dvec3& d, double tmax, const dvec3& lo, const dvec3& hi) {
    long double t0 = 0, t1 = tmax;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return false;
            continue;
        }
        long double ta = (static_cast<long double>(lo[a]) - o[a]) / d[a];
        long double tb = (static_cast<long double>(hi[a]) - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    return t0 <= t1;
}

/// The items a walk visits, in order, every box widened by `pad`.
inline std::vector<std::uint32_t> visits(const Bvh& bvh, const dvec3& o, const dvec3& d, double tmax, Lanes4 lanes,
                                         std::uint64_t& boxes, double pad = 0) {
    std::vector<std::uint32_t> seen;
    const double bound = tmax;
    sr::raca::walk_bvh(bvh, SlabRay(o, d), bound, pad, boxes, [&](std::uint32_t i) {
        seen.push_back(i);
        return true;
    }, lanes);
    return seen;
}

inline std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v) {
    std::sort(v.begin(), v.end());
    return v;
}

}  // namespace bvh_test
