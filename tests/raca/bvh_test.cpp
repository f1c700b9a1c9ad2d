// raca's box hierarchy alone, for both node kinds (float eight-wide, double four-wide):
// every box a ray enters is visited (never culled by rounding or by a ray parallel to a
// slab), nearer first, and the AVX2 and SSE2 box tests visit exactly the same items in the
// same order. bvh_float_test.cpp tries the float boxes on adversarial rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include "bvh_test_util.h"
#include "sr/raca/bvh_packet.h"

namespace {

using namespace bvh_test;

constexpr BvhBoxes kKinds[] = {BvhBoxes::Double, BvhBoxes::Float};

/// Node k's children's boxes' lower x, its counts and firsts, whichever kind it is.
struct Child {
    double lo_x;
    std::uint32_t first, count;
};
std::vector<std::vector<Child>> children(const Bvh& bvh) {
    std::vector<std::vector<Child>> out;
    auto add = [&](const auto& nodes) {
        for (const auto& n : nodes) {
            out.emplace_back();
            for (std::uint32_t k = 0; k < n.children; ++k) out.back().push_back({n.lo[0][k], n.first[k], n.count[k]});
        }
    };
    add(bvh.nodes);
    add(bvh.wide);
    return out;
}

TEST(RacaBvh, EveryEnteredBoxIsVisitedAndBothLaneWidthsAgree) {
    // Leaves of up to 8 items (polygons), and of one (placed copies, raca's top level).
    for (std::uint32_t leaf_items : {8u, 1u})
    for (BvhBoxes kind : kKinds) {
        std::mt19937 rng(7);
        const Boxes b = random_boxes(3000, rng);
        const Bvh bvh = build(b, kind, 1, leaf_items);
        ASSERT_EQ(bvh.wide.empty(), kind == BvhBoxes::Double);
        ASSERT_EQ(bvh.nodes.empty(), kind == BvhBoxes::Float);
        std::uint32_t widest = 0;
        for (const auto& n : children(bvh)) {
            ASSERT_GE(n.size(), 1u);
            ASSERT_LE(n.size(), kind == BvhBoxes::Float ? 8u : 4u);
            for (const Child& c : n) widest = std::max(widest, c.count);
        }
        ASSERT_LE(widest, leaf_items);
        if (leaf_items > 1) {
            EXPECT_GT(widest, 1u) << "leaves of several items where it pays";
        }
        std::uniform_real_distribution<double> pos(-14, 14), dir(-1, 1);
        int entered = 0;
        for (int r = 0; r < 2000; ++r) {
            dvec3 o(pos(rng), pos(rng), pos(rng)), d(dir(rng), dir(rng), dir(rng));
            if (r % 5 == 1) d[r % 3] = 0;                      // parallel to one pair of slabs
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
            const std::vector<std::uint32_t> seen = sorted(a);
            ASSERT_TRUE(std::adjacent_find(seen.begin(), seen.end()) == seen.end()) << "an item visited twice";
            for (std::uint32_t i = 0; i < b.lo.size(); ++i)
                if (enters(o, d, tmax, b.lo[i], b.hi[i])) {
                    ++entered;
                    ASSERT_TRUE(std::binary_search(seen.begin(), seen.end(), i)) << "ray " << r << " box " << i;
                }
        }
        EXPECT_GT(entered, 2000);  // the rays do meet boxes
    }
}

TEST(RacaBvh, NearerBoxesFirstAndALoweredBoundStopsTheWalk) {
    for (BvhBoxes kind : kKinds) {
        // A row of unit boxes along x; a ray along x meets them in order.
        Boxes b;
        for (int i = 0; i < 64; ++i) {
            const int k = (i * 37) % 64;  // stored out of order
            b.lo.push_back(dvec3(2 * k, -0.5, -0.5));
            b.hi.push_back(dvec3(2 * k + 1, 0.5, 0.5));
        }
        const Bvh bvh = build(b, kind);
        std::uint64_t boxes = 0;
        const auto seen = visits(bvh, dvec3(-1, 0.1, 0.2), dvec3(1, 0, 0), std::numeric_limits<double>::infinity(),
                                 sr::raca::native_lanes(), boxes);
        ASSERT_EQ(seen.size(), 64u);
        // A leaf's items come in their stored order; the leaves come nearest first: each
        // leaf's nearest box is no nearer than the previous leaf's.
        std::vector<double> leaf_entry(64);
        for (const auto& n : children(bvh))
            for (const Child& c : n)
                for (std::uint32_t j = c.first; c.count > 0 && j < c.first + c.count; ++j)
                    leaf_entry[bvh.order[j]] = c.lo_x;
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
}

TEST(RacaBvh, PaddingWidensEveryBox) {
    for (BvhBoxes kind : kKinds) {
        std::mt19937 rng(11);
        const Boxes b = random_boxes(500, rng);
        const Bvh bvh = build(b, kind);
        const double pad = 0.25;
        std::uniform_real_distribution<double> pos(-12, 12), dir(-1, 1);
        for (int r = 0; r < 500; ++r) {
            dvec3 o(pos(rng), pos(rng), pos(rng)), d(dir(rng), dir(rng), dir(rng));
            if (r % 4 == 1) d[r % 3] = 0;  // a flat axis: the pad widens it too
            if (r % 8 == 2) o[r % 3] = b.lo[r][r % 3] - pad;  // on a padded face
            std::uint64_t boxes = 0;
            const double tmax = std::numeric_limits<double>::infinity();
            const auto seen = sorted(visits(bvh, o, d, tmax, sr::raca::native_lanes(), boxes, pad));
            for (std::uint32_t i = 0; i < b.lo.size(); ++i)
                if (enters(o, d, tmax, b.lo[i] - pad, b.hi[i] + pad)) {
                    ASSERT_TRUE(std::binary_search(seen.begin(), seen.end(), i)) << "ray " << r << " box " << i;
                }
        }
    }
}

TEST(RacaBvh, AnyOrderVisitsTheSameItems) {
    for (BvhBoxes kind : kKinds) {
        std::mt19937 rng(17);
        const Boxes b = random_boxes(2000, rng);
        const Bvh bvh = build(b, kind);
        std::uniform_real_distribution<double> pos(-14, 14), dir(-1, 1);
        int differ = 0;
        for (int r = 0; r < 500; ++r) {
            const dvec3 o(pos(rng), pos(rng), pos(rng)), d(dir(rng), dir(rng), dir(rng));
            const double tmax = r % 2 ? 8.0 : std::numeric_limits<double>::infinity();
            std::uint64_t boxes = 0;
            const auto nearest = visits(bvh, o, d, tmax, sr::raca::native_lanes(), boxes);
            std::vector<std::uint32_t> any;
            sr::raca::walk_bvh<sr::raca::WalkOrder::Any>(bvh, SlabRay(o, d), tmax, 0.0, boxes, [&](std::uint32_t i) {
                any.push_back(i);
                return true;
            });
            ASSERT_EQ(sorted(nearest), sorted(any)) << "ray " << r;
            differ += nearest != any;
        }
        // The float walk does take them in another order (the double walks, rarely taken,
        // always sort).
        if (kind == BvhBoxes::Float) {
            EXPECT_GT(differ, 0);
        }
    }
}

/// Whether every item lies in the box of each lane above it and in no other leaf: the
/// order holds each item once, and a child's box holds the boxes of all its items.
template <class Nodes>
bool holds_its_items(const Nodes& nodes, const Bvh& bvh, const Boxes& b) {
    std::vector<int> seen(b.lo.size(), 0);
    // The items under lane k of node i, checked against that lane's box and those above.
    std::vector<std::pair<dvec3, dvec3>> above;
    bool ok = true;
    auto visit = [&](auto&& self, std::uint32_t i) -> void {
        const auto& n = nodes[i];
        for (std::uint32_t k = 0; k < n.children; ++k) {
            above.push_back({dvec3(n.lo[0][k], n.lo[1][k], n.lo[2][k]), dvec3(n.hi[0][k], n.hi[1][k], n.hi[2][k])});
            if (n.count[k] == 0) {
                self(self, n.first[k]);
            } else {
                for (std::uint32_t j = n.first[k]; j < n.first[k] + n.count[k]; ++j) {
                    const std::uint32_t item = bvh.order[j];
                    ++seen[item];
                    for (const auto& [lo, hi] : above)
                        ok = ok && glm::all(glm::lessThanEqual(lo, b.lo[item])) && glm::all(glm::lessThanEqual(b.hi[item], hi));
                }
            }
            above.pop_back();
        }
    };
    visit(visit, 0);
    return ok && std::all_of(seen.begin(), seen.end(), [](int v) { return v == 1; });
}

/// A visit that asks ahead (AsksAhead): the leaves it is told of, and the items it visits,
/// each item with the number of leaves told before it.
struct AheadLog {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> leaves;  ///< (first, count) as told
    std::vector<std::uint32_t> items;                             ///< as visited
    std::vector<std::size_t> told_before;                         ///< leaves.size() at each visit
    void ahead(std::uint32_t first, std::uint32_t count) { leaves.emplace_back(first, count); }
    bool operator()(std::uint32_t i) {
        items.push_back(i);
        told_before.push_back(leaves.size());
        return true;
    }
    sr::raca::PacketMask operator()(std::uint32_t i, sr::raca::PacketMask m) {
        return (*this)(i) ? m : 0;
    }
    /// Whether the items visited are the leaves told of, each whole, in the order told.
    bool told_first() const {
        std::vector<std::uint32_t> expect;
        for (const auto& [first, count] : leaves)
            for (std::uint32_t i = first; i < first + count; ++i) expect.push_back(i);
        return expect == items;
    }
    /// Whether each item visited lies in a leaf told of before it (the packet walk also
    /// tells of the leaf waiting next), and none is visited twice.
    bool told_before_each() const {
        for (std::size_t v = 0; v < items.size(); ++v) {
            bool told = false;
            for (std::size_t l = 0; l < told_before[v] && !told; ++l)
                told = items[v] >= leaves[l].first && items[v] < leaves[l].first + leaves[l].second;
            if (!told) return false;
        }
        std::vector<std::uint32_t> seen = items;
        std::sort(seen.begin(), seen.end());
        return std::adjacent_find(seen.begin(), seen.end()) == seen.end();
    }
};

TEST(RacaBvh, AVisitThatAsksAheadIsToldOfEachLeafBeforeItsItems) {
    static_assert(sr::raca::bvh_detail::AsksAhead<AheadLog>);
    std::mt19937 rng(23);
    const Boxes b = random_boxes(3000, rng);
    const Bvh numbered = build(b, BvhBoxes::Float);
    Bvh placed = numbered;  // its items then named by place in leaf order
    const std::vector<char> records(b.lo.size() * 16);
    const sr::BigArray<std::uint32_t> order = placed.take_order(records.data(), 16);
    std::uniform_real_distribution<double> pos(-14, 14), dir(-1, 1);
    std::uint64_t boxes = 0;
    int told = 0;
    std::size_t told_twice = 0;
    for (int r = 0; r < 200; ++r) {
        const dvec3 o(pos(rng), pos(rng), pos(rng)), d(dir(rng), dir(rng), dir(rng));
        const double tmax = r % 2 ? 8.0 : std::numeric_limits<double>::infinity();
        const auto plain = visits(numbered, o, d, tmax, sr::raca::native_lanes(), boxes);
        AheadLog one, any;
        sr::raca::walk_bvh(placed, SlabRay(o, d), tmax, 0.0, boxes, one);
        sr::raca::walk_bvh<sr::raca::WalkOrder::Any>(placed, SlabRay(o, d), tmax, 0.0, boxes, any);
        ASSERT_TRUE(one.told_first()) << "ray " << r;
        ASSERT_TRUE(any.told_first()) << "ray " << r;
        // The places are those of the items a walk of the numbered hierarchy visits.
        std::vector<std::uint32_t> named;
        for (std::uint32_t i : one.items) named.push_back(order[i]);
        ASSERT_EQ(plain, named) << "ray " << r;
        told += static_cast<int>(one.leaves.size());

        // A packet of eight rays from one origin, fanned about d.
        sr::raca::PacketRays rays;
        const double pads[sr::raca::kPacketRays] = {};
        for (unsigned k = 0; k < sr::raca::kPacketRays; ++k) rays.set(k, o, d + dvec3(0.01 * k, 0.005 * k, 0));
        sr::raca::bvh_detail::FloatPacket p;
        if (!sr::raca::set_packet(placed, rays, pads, p)) continue;  // a sign differs across the fan
        const double limits[sr::raca::kPacketRays] = {tmax, tmax, tmax, tmax, tmax, tmax, tmax, tmax};
        AheadLog packet;
        sr::raca::walk_packet(placed, p, limits, 0xff, boxes, packet);
        ASSERT_TRUE(packet.told_before_each()) << "packet " << r;
        // A leaf told of while it waited next is told of again as the walk enters it.
        told_twice += packet.leaves.size() - std::set(packet.leaves.begin(), packet.leaves.end()).size();
        told += static_cast<int>(packet.leaves.size());
    }
    EXPECT_GT(told, 200);      // the walks did enter leaves
    EXPECT_GT(told_twice, 0u);  // and the packet walk told of the next one ahead
}

TEST(RacaBvh, APacketIsSetUpAsEachOfItsRaysAloneOnTwoLanesAndOnFour) {
    // set_packet's SSE2 body (two doubles to a vector) and its AVX2 body (four) take the
    // same operations lane by lane: the same verdict, and the same floats, bit for bit; a
    // packet set up holds in each lane the floats FloatRay::set gives its ray alone.
    std::mt19937 rng(41);
    const Bvh bvh = build(random_boxes(500, rng), BvhBoxes::Float);
    const bool avx2 = sr::raca::native_lanes() == Lanes4::Avx2;
    std::uniform_real_distribution<double> pos(-30, 30), dir(0.05, 1), pad(0, 1e-3), coin(0, 1);
    const double inf = std::numeric_limits<double>::infinity();
    int set = 0, refused = 0, tight = 0;
    for (int r = 0; r < 4000; ++r) {
        sr::raca::PacketRays rays;
        double pads[sr::raca::kPacketRays];
        const dvec3 sign(coin(rng) < 0.5 ? -1 : 1, coin(rng) < 0.5 ? -1 : 1, coin(rng) < 0.5 ? -1 : 1);
        const bool one_origin = r % 5 == 0;  // rays from one point, one pad: not a spread packet
        const dvec3 eye(pos(rng), pos(rng), pos(rng));
        const double eye_pad = pad(rng);
        for (unsigned k = 0; k < sr::raca::kPacketRays; ++k) {
            dvec3 o = one_origin ? eye : dvec3(pos(rng), pos(rng), pos(rng));
            dvec3 d = sign * dvec3(dir(rng), dir(rng), dir(rng));
            // Now and then a lane at or past a limit: a sign turned, a flat axis, a zero of
            // the other sign, |d| at the least and beyond, an origin far out that the range
            // check or only the reach of the boxes refuses, an infinity, a NaN.
            const double odd = coin(rng);
            if (odd < 0.01) d.y = -d.y;
            else if (odd < 0.02) d.z = 0;
            else if (odd < 0.03) d.z = -0.0;
            else if (odd < 0.04) d.x = std::copysign(0x1p-100, d.x);
            else if (odd < 0.05) d.x *= 0x1p-110;
            else if (odd < 0.06) o.y = 0x1p101;
            else if (odd < 0.07) {
                o.x = std::copysign(0x1p99, -d.x);
                d.x = std::copysign(0x1p-99, d.x);
            } else if (odd < 0.08) o.z = -inf;
            else if (odd < 0.09) d.x = std::numeric_limits<double>::quiet_NaN();
            rays.set(k, o, d);
            pads[k] = one_origin ? eye_pad : pad(rng);
        }
        sr::raca::bvh_detail::FloatPacket two{}, four{};
        const bool a = sr::raca::set_packet(bvh, rays, pads, two, Lanes4::Sse2);
        (a ? set : refused) += 1;
        if (avx2) {
            const bool b = sr::raca::set_packet(bvh, rays, pads, four, Lanes4::Avx2);
            ASSERT_EQ(a, b) << "packet " << r;
        }
        if (!a) continue;
        tight += !two.spread;
        auto same = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
        if (avx2) {
            EXPECT_TRUE(same(two.near_origin, four.near_origin)) << "packet " << r;
            EXPECT_TRUE(same(two.far_origin, four.far_origin)) << "packet " << r;
            EXPECT_TRUE(same(two.inv, four.inv)) << "packet " << r;
            EXPECT_TRUE(same(two.near_face, four.near_face)) << "packet " << r;
            EXPECT_TRUE(same(two.far_face, four.far_face)) << "packet " << r;
            EXPECT_TRUE(same(two.lower_origin, four.lower_origin)) << "packet " << r;
            EXPECT_TRUE(same(two.upper_origin, four.upper_origin)) << "packet " << r;
            EXPECT_TRUE(same(two.inv_lo, four.inv_lo)) << "packet " << r;
            EXPECT_TRUE(same(two.inv_hi, four.inv_hi)) << "packet " << r;
            EXPECT_EQ(two.spread, four.spread) << "packet " << r;
        }
        for (unsigned k = 0; k < sr::raca::kPacketRays; ++k) {  // each lane as its ray alone
            const dvec3 o(rays.origin[0][k], rays.origin[1][k], rays.origin[2][k]);
            const dvec3 d(rays.direction[0][k], rays.direction[1][k], rays.direction[2][k]);
            sr::raca::bvh_detail::FloatRay alone;
            ASSERT_TRUE(alone.set(SlabRay(o, d), pads[k], bvh.bound)) << "packet " << r << ", ray " << k;
            const float* near = reinterpret_cast<const float*>(two.near_origin);
            const float* far = reinterpret_cast<const float*>(two.far_origin);
            const float* inv = reinterpret_cast<const float*>(two.inv);
            for (int ax = 0; ax < 3; ++ax) {
                ASSERT_TRUE(same(near[ax * 8 + k], alone.near_origin[ax])) << "packet " << r << ", ray " << k;
                ASSERT_TRUE(same(far[ax * 8 + k], alone.far_origin[ax])) << "packet " << r << ", ray " << k;
                ASSERT_TRUE(same(inv[ax * 8 + k], alone.inv[ax])) << "packet " << r << ", ray " << k;
                ASSERT_EQ(two.near_face[ax], alone.near_face[ax]) << "packet " << r << ", ray " << k;
            }
        }
    }
    EXPECT_GT(set, 500);  // every kind was met
    EXPECT_GT(refused, 500);
    EXPECT_GT(tight, 100);
}

TEST(RacaBvh, TheSameHierarchyOnAnyThreadCount) {
    // Enough boxes for the top levels to be split first (the two largest ranges binned on
    // every thread, in chunks) and the subtrees built at once.
    // The first 10,000 (all in the first chunk) lie apart, far along x: a chunk's bins
    // lost or counted twice would move the root's split.
    std::mt19937 rng(3);
    Boxes b = random_boxes(300000, rng);
    for (int i = 0; i < 10000; ++i) {
        b.lo[i].x += 1000;
        b.hi[i].x += 1000;
    }
    auto same = [](const auto& x, const auto& y) {
        return std::memcmp(x.lo, y.lo, sizeof x.lo) == 0 && std::memcmp(x.hi, y.hi, sizeof x.hi) == 0 &&
               std::memcmp(x.first, y.first, sizeof x.first) == 0 &&
               std::memcmp(x.count, y.count, sizeof x.count) == 0 && x.children == y.children;
    };
    for (BvhBoxes kind : kKinds) {
        const Bvh one = build(b, kind, 1);
        // The top ranges are partitioned in chunks, then their misplaced items swapped.
        EXPECT_TRUE(one.wide.empty() ? holds_its_items(one.nodes, one, b) : holds_its_items(one.wide, one, b));
        for (int threads : {2, 3, 8}) {
            const Bvh many = build(b, kind, threads);
            ASSERT_EQ(one.nodes.size(), many.nodes.size()) << threads;
            ASSERT_EQ(one.wide.size(), many.wide.size()) << threads;
            ASSERT_TRUE(std::equal(one.order.begin(), one.order.end(), many.order.begin())) << threads;
            for (std::size_t k = 0; k < one.nodes.size(); ++k)
                ASSERT_TRUE(same(one.nodes[k], many.nodes[k])) << threads << " threads, node " << k;
            for (std::size_t k = 0; k < one.wide.size(); ++k)
                ASSERT_TRUE(same(one.wide[k], many.wide[k])) << threads << " threads, wide node " << k;
        }
        EXPECT_GT(one.nodes.size() + one.wide.size(), 300000u / 64);  // a tree, not a few big leaves
    }
}

}  // namespace
