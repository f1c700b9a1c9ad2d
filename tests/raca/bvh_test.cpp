// raca's box hierarchy alone: every box a ray enters is visited (never culled by rounding
// or by a ray parallel to a slab), nearer first, and the AVX2 and SSE2 box tests visit
// exactly the same items in the same order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sr/raca/bvh.h"

namespace {

using glm::dvec3;
using sr::raca::Bvh;
using sr::raca::Lanes4;
using sr::raca::SlabRay;

struct Boxes {
    sr::BigArray<dvec3> lo, hi;
};

/// n small boxes scattered in [-10, 10]^3; some flat (zero thickness along one axis).
Boxes random_boxes(int n, std::mt19937& rng) {
    std::uniform_real_distribution<double> pos(-10, 10), size(0, 1.5);
    Boxes b;
    for (int i = 0; i < n; ++i) {
        const dvec3 c(pos(rng), pos(rng), pos(rng));
        dvec3 e(size(rng), size(rng), size(rng));
        if (i % 7 == 0) e[i % 3] = 0;
        b.lo.push_back(c - e);
        b.hi.push_back(c + e);
    }
    return b;
}

/// The hierarchy over all of `b`.
Bvh build(const Boxes& b) {
    sr::BigArray<std::uint32_t> items(b.lo.size());
    for (std::uint32_t i = 0; i < items.size(); ++i) items[i] = i;
    return sr::raca::build_bvh(std::move(items), b.lo, b.hi);
}

/// Whether the ray o + t d, t in [0, tmax], meets box [lo, hi]: in long double, by slabs.
bool enters(const dvec3& o, const dvec3& d, double tmax, const dvec3& lo, const dvec3& hi) {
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

std::vector<std::uint32_t> visits(const Bvh& bvh, const dvec3& o, const dvec3& d, double tmax, Lanes4 lanes,
                                  std::uint64_t& boxes) {
    std::vector<std::uint32_t> seen;
    const double bound = tmax;
    sr::raca::walk_bvh(bvh, SlabRay(o, d), bound, 0.0, boxes, [&](std::uint32_t i) {
        seen.push_back(i);
        return true;
    }, lanes);
    return seen;
}

TEST(RacaBvh, EveryEnteredBoxIsVisitedAndBothLaneWidthsAgree) {
    std::mt19937 rng(7);
    const Boxes b = random_boxes(3000, rng);
    const Bvh bvh = build(b);
    ASSERT_FALSE(bvh.nodes.empty());
    for (const sr::raca::BvhNode& n : bvh.nodes) {
        ASSERT_GE(n.children, 1u);
        ASSERT_LE(n.children, 4u);
    }
    std::uniform_real_distribution<double> pos(-14, 14), dir(-1, 1);
    int entered = 0;
    for (int r = 0; r < 2000; ++r) {
        dvec3 o(pos(rng), pos(rng), pos(rng)), d(dir(rng), dir(rng), dir(rng));
        if (r % 5 == 1) d[r % 3] = 0;            // parallel to one pair of slabs
        if (r % 5 == 2) d = dvec3(0, 0, 0), d[r % 3] = 1;  // along an axis
        if (r % 11 == 3) o = b.lo[r] * 0.5 + b.hi[r] * 0.5, o[r % 3] = b.lo[r][r % 3];  // on a face
        const double tmax = r % 3 == 0 ? 5.0 : std::numeric_limits<double>::infinity();
        std::uint64_t boxes_avx2 = 0, boxes_sse2 = 0;
        const auto a = visits(bvh, o, d, tmax, Lanes4::Sse2, boxes_sse2);
        if (sr::raca::native_lanes() == Lanes4::Avx2) {
            const auto v = visits(bvh, o, d, tmax, Lanes4::Avx2, boxes_avx2);
            ASSERT_EQ(a, v) << "ray " << r;
            ASSERT_EQ(boxes_sse2, boxes_avx2);
        }
        std::vector<std::uint32_t> sorted = a;
        std::sort(sorted.begin(), sorted.end());
        ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "an item visited twice";
        for (std::uint32_t i = 0; i < b.lo.size(); ++i)
            if (enters(o, d, tmax, b.lo[i], b.hi[i])) {
                ++entered;
                ASSERT_TRUE(std::binary_search(sorted.begin(), sorted.end(), i)) << "ray " << r << " box " << i;
            }
    }
    EXPECT_GT(entered, 2000);  // the rays do meet boxes
}

TEST(RacaBvh, NearerBoxesFirstAndALoweredBoundStopsTheWalk) {
    // A row of unit boxes along x; a ray along x meets them in order.
    Boxes b;
    for (int i = 0; i < 64; ++i) {
        const int k = (i * 37) % 64;  // stored out of order
        b.lo.push_back(dvec3(2 * k, -0.5, -0.5));
        b.hi.push_back(dvec3(2 * k + 1, 0.5, 0.5));
    }
    const Bvh bvh = build(b);
    std::uint64_t boxes = 0;
    const auto seen = visits(bvh, dvec3(-1, 0.1, 0.2), dvec3(1, 0, 0), std::numeric_limits<double>::infinity(),
                             sr::raca::native_lanes(), boxes);
    ASSERT_EQ(seen.size(), 64u);
    // A leaf's items come in their stored order; the leaves come nearest first: each leaf's
    // nearest box is no nearer than the previous leaf's.
    std::vector<double> leaf_entry(64);
    for (const sr::raca::BvhNode& n : bvh.nodes)
        for (std::uint32_t k = 0; k < n.children; ++k)
            for (std::uint32_t j = n.first[k]; n.count[k] > 0 && j < n.first[k] + n.count[k]; ++j)
                leaf_entry[bvh.order[j]] = n.lo[0][k];
    for (std::size_t j = 1; j < seen.size(); ++j) EXPECT_LE(leaf_entry[seen[j - 1]], leaf_entry[seen[j]]);
    // A visit that lowers the bound to the gap after the third box: nothing beyond it is
    // visited but the rest of that box's own leaf.
    double tmax = std::numeric_limits<double>::infinity();
    std::vector<std::uint32_t> cut;
    sr::raca::walk_bvh(bvh, SlabRay(dvec3(-1, 0.1, 0.2), dvec3(1, 0, 0)), tmax, 0.0, boxes, [&](std::uint32_t i) {
        cut.push_back(i);
        if (cut.size() == 3) tmax = b.hi[i].x + 1.5;  // in the gap before the fourth box
        return true;
    });
    ASSERT_GE(cut.size(), 3u);
    EXPECT_LT(cut.size(), 12u);
    for (std::size_t j = 3; j < cut.size(); ++j) EXPECT_EQ(leaf_entry[cut[j]], leaf_entry[cut[2]]);
}

TEST(RacaBvh, PaddingWidensEveryBox) {
    std::mt19937 rng(11);
    const Boxes b = random_boxes(500, rng);
    const Bvh bvh = build(b);
    const double pad = 0.25;
    std::uniform_real_distribution<double> pos(-12, 12), dir(-1, 1);
    for (int r = 0; r < 500; ++r) {
        const dvec3 o(pos(rng), pos(rng), pos(rng)), d(dir(rng), dir(rng), dir(rng));
        std::vector<std::uint32_t> seen;
        std::uint64_t boxes = 0;
        const double tmax = std::numeric_limits<double>::infinity();
        sr::raca::walk_bvh(bvh, SlabRay(o, d), tmax, pad, boxes, [&](std::uint32_t i) {
            seen.push_back(i);
            return true;
        });
        std::sort(seen.begin(), seen.end());
        for (std::uint32_t i = 0; i < b.lo.size(); ++i) {
            if (enters(o, d, tmax, b.lo[i] - pad, b.hi[i] + pad)) {
                ASSERT_TRUE(std::binary_search(seen.begin(), seen.end(), i)) << "ray " << r << " box " << i;
            }
        }
    }
}

}  // namespace

namespace {

TEST(RacaBvh, TheSameHierarchyOnAnyThreadCount) {
    // Enough boxes for the top levels to be split first and the subtrees built at once.
    std::mt19937 rng(3);
    const Boxes b = random_boxes(70000, rng);
    auto build_on = [&](int threads) {
        sr::BigArray<std::uint32_t> items(b.lo.size());
        for (std::uint32_t i = 0; i < items.size(); ++i) items[i] = i;
        return sr::raca::build_bvh(std::move(items), b.lo, b.hi, threads);
    };
    const Bvh one = build_on(1);
    for (int threads : {2, 3, 8}) {
        const Bvh many = build_on(threads);
        ASSERT_EQ(one.nodes.size(), many.nodes.size()) << threads;
        ASSERT_TRUE(std::equal(one.order.begin(), one.order.end(), many.order.begin())) << threads;
        for (std::size_t k = 0; k < one.nodes.size(); ++k) {
            const sr::raca::BvhNode &x = one.nodes[k], &y = many.nodes[k];
            const bool same = std::memcmp(x.lo, y.lo, sizeof x.lo) == 0 && std::memcmp(x.hi, y.hi, sizeof x.hi) == 0 &&
                              std::memcmp(x.first, y.first, sizeof x.first) == 0 &&
                              std::memcmp(x.count, y.count, sizeof x.count) == 0 && x.children == y.children;
            ASSERT_TRUE(same) << threads << " threads, node " << k;
        }
    }
    EXPECT_GT(one.nodes.size(), 70000u / 16);  // a tree, not a few big leaves
}

}  // namespace
