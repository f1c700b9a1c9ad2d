// raca's float boxes against rays chosen to graze them: aimed from far at a box's corner,
// along its edges, in its faces, out of its corners, nearly parallel to its slabs, over
// scenes tiny and huge and far from the origin. None may miss a box the long-double
// reference says the ray enters, nor one the double boxes visit (so the exact test sees
// every polygon it saw before). Rays and scenes that floats cannot hold go on in doubles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "bvh_test_util.h"

namespace {

using namespace bvh_test;

struct TestRay {
    dvec3 o, d;
    double tmax;
};

/// Rays that graze the boxes of `b`, a scene of size about `scale`; `far` scales how far
/// the distant origins lie.
std::vector<TestRay> grazing_rays(const Boxes& b, std::mt19937& rng, double scale, double far, int n) {
    std::uniform_real_distribution<double> unit(-1, 1);
    std::uniform_int_distribution<std::size_t> pick(0, b.lo.size() - 1);
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<TestRay> rays;
    for (int r = 0; r < n; ++r) {
        const std::size_t i = pick(rng);
        dvec3 c;  // a corner
        for (int a = 0; a < 3; ++a) c[a] = unit(rng) < 0 ? b.lo[i][a] : b.hi[i][a];
        const dvec3 u(unit(rng), unit(rng), unit(rng));
        const int a = r % 3;
        switch (r % 6) {
            case 0: rays.push_back({c + far * scale * u, -far * scale * u, inf}); break;  // at the corner
            case 1: rays.push_back({c + far * scale * u, c - (c + far * scale * u), 1.0}); break;  // ends there
            case 2: {  // along an edge
                dvec3 d(0.0);
                d[a] = 1;
                rays.push_back({c - far * scale * d, d, inf});
                break;
            }
            case 3: {  // in a face, toward the box
                dvec3 d = (b.lo[i] + b.hi[i]) * 0.5 - (c + scale * u);
                d[a] = 0;
                dvec3 o = c + scale * u;
                o[a] = c[a];
                rays.push_back({o, d, inf});
                break;
            }
            case 4: rays.push_back({c, u, inf}); break;  // out of a corner
            default: {  // nearly parallel to a face it starts in
                dvec3 d = u;
                d[a] = (r % 2 ? 1e-20 : -1e-20) * (std::abs(u.x) + 1);
                dvec3 o = c - scale * u;
                o[a] = c[a];
                rays.push_back({o, d, inf});
            }
        }
    }
    return rays;
}

/// Every box the reference says a ray enters is visited by the float boxes, and every item
/// the double boxes visit (both lane widths agreeing).
void expect_conservative(const Boxes& b, const std::vector<TestRay>& rays, const char* what) {
    // The double hierarchy with one item a leaf: it visits the items whose own box the double
    // test keeps (the two builds may group the items into leaves differently).
    const Bvh floats = build(b, BvhBoxes::Float), doubles = build(b, BvhBoxes::Double, 1, 1);
    ASSERT_FALSE(floats.wide.empty());
    ASSERT_FALSE(doubles.nodes.empty());
    int entered = 0;
    for (std::size_t r = 0; r < rays.size(); ++r) {
        const TestRay& ray = rays[r];
        std::uint64_t boxes = 0;
        const auto f = visits(floats, ray.o, ray.d, ray.tmax, Lanes4::Sse2, boxes);
        if (sr::raca::native_lanes() == Lanes4::Avx2) {
            ASSERT_EQ(f, visits(floats, ray.o, ray.d, ray.tmax, Lanes4::Avx2, boxes)) << what << " ray " << r;
        }
        const auto seen = sorted(f);
        for (std::uint32_t i : visits(doubles, ray.o, ray.d, ray.tmax, sr::raca::native_lanes(), boxes))
            ASSERT_TRUE(std::binary_search(seen.begin(), seen.end(), i)) << what << " ray " << r << " double's " << i;
        for (std::uint32_t i = 0; i < b.lo.size(); ++i)
            if (enters(ray.o, ray.d, ray.tmax, b.lo[i], b.hi[i])) {
                ++entered;
                ASSERT_TRUE(std::binary_search(seen.begin(), seen.end(), i)) << what << " ray " << r << " box " << i;
            }
    }
    EXPECT_GT(entered, static_cast<int>(rays.size()) / 2) << what;  // the rays do meet boxes
}

TEST(RacaBvhFloat, GrazingRaysNeverMissABox) {
    struct Scene {
        double scale;
        dvec3 offset;
        double far;
        double speed = 1;  ///< scales the directions: a fast ray meets boxes at tiny t
    } scenes[] = {
        {1, dvec3(0), 10},          {1, dvec3(0), 1e4},        {1, dvec3(0), 1e8},  // origins ever further
        {1e-30, dvec3(0), 1e3},     {1e-12, dvec3(0), 1e3},                         // tiny scenes
        {1e12, dvec3(0), 1e3},      {1e27, dvec3(0), 1e3},                          // huge ones
        {1, dvec3(3e4, -2e4, 1e4), 1e2},                                           // far from the origin
        {1e-3, dvec3(1e3, 0, 0), 1e2},  // extents near the float resolution of their place
        {1e-20, dvec3(0), 10, 1e42},    // t deep in float's subnormals
        {1e-30, dvec3(0), 1e3, 1e29},
    };
    for (const Scene& s : scenes) {
        std::mt19937 rng(static_cast<unsigned>(std::ilogb(s.scale * s.far) + 200));
        const Boxes b = random_boxes(400, rng, s.scale, s.offset);
        char what[96];
        std::snprintf(what, sizeof what, "scale %g offset %g far %g speed %g", s.scale, s.offset.x, s.far, s.speed);
        std::vector<TestRay> rays = grazing_rays(b, rng, s.scale * 10, s.far, 1200);
        for (TestRay& r : rays) {
            r.d *= s.speed;
            r.tmax /= s.speed;
        }
        expect_conservative(b, rays, what);
    }
}

TEST(RacaBvhFloat, EveryNodeBoxIsItsItemsExactBoxRoundedOutward) {
    // The float build takes the items' boxes rounded outward; each child box of every wide
    // node must still be the outward rounding of the exact box of the items below it, bit
    // for bit (a box rounded the wrong way, or one item left out, would differ), on scenes
    // where rounding moves nearly every face: far from the origin, and near the float
    // resolution of their place. Built on 1 and 2 threads (the top levels binned in chunks).
    using sr::raca::bvh_detail::float_down;
    using sr::raca::bvh_detail::float_up;
    struct Case {
        int n;
        double scale;
        dvec3 offset;
    } cases[] = {{3000, 1, dvec3(3e4, -2e4, 1e4)}, {3000, 0.05, dvec3(1e3, 0, 0)}, {300000, 1, dvec3(0, 0, 25)}};
    for (const Case& c : cases) {
        std::mt19937 rng(31);
        const Boxes b = random_boxes(c.n, rng, c.scale, c.offset);
        for (int threads : {1, 2}) {
            const Bvh bvh = build(b, BvhBoxes::Auto, threads);
            ASSERT_FALSE(bvh.wide.empty());
            ASSERT_EQ(bvh.order.size(), b.lo.size());
            std::vector<char> seen(b.lo.size(), 0);
            // The exact box of the subtree under child k of node `at`.
            auto exact = [&](auto&& self, std::uint32_t at, std::uint32_t k, dvec3& lo, dvec3& hi) -> void {
                const sr::raca::WideNode& n = bvh.wide[at];
                if (n.count[k] > 0) {
                    for (std::uint32_t j = n.first[k]; j < n.first[k] + n.count[k]; ++j) {
                        const std::uint32_t i = bvh.order[j];
                        lo = glm::min(lo, b.lo[i]);
                        hi = glm::max(hi, b.hi[i]);
                        ++seen[i];
                    }
                    return;
                }
                const sr::raca::WideNode& inner = bvh.wide[n.first[k]];
                for (std::uint32_t m = 0; m < inner.children; ++m) self(self, n.first[k], m, lo, hi);
            };
            std::size_t checked = 0;
            for (std::uint32_t at = 0; at < bvh.wide.size(); ++at)
                for (std::uint32_t k = 0; k < bvh.wide[at].children; ++k) {
                    const double inf = std::numeric_limits<double>::infinity();
                    dvec3 lo(inf), hi(-inf);
                    exact(exact, at, k, lo, hi);
                    for (int a = 0; a < 3; ++a) {
                        ASSERT_EQ(bvh.wide[at].lo[a][k], float_down(lo[a])) << c.offset.x << " node " << at << " child " << k;
                        ASSERT_EQ(bvh.wide[at].hi[a][k], float_up(hi[a])) << c.offset.x << " node " << at << " child " << k;
                    }
                    ++checked;
                }
            EXPECT_GT(checked, b.lo.size() / 8);
            // Every item lies in exactly one leaf, counted once per level above it: the root's
            // children alone count each exactly once.
            std::fill(seen.begin(), seen.end(), 0);
            for (std::uint32_t k = 0; k < bvh.wide[0].children; ++k) {
                dvec3 lo(0), hi(0);
                exact(exact, 0, k, lo, hi);
            }
            EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](char s) { return s == 1; }));
        }
    }
}

TEST(RacaBvhFloat, CornersSeenFromTheOriginOfBoxesFloatsHoldExactly) {
    // Boxes whose corners are floats lose nothing to the outward rounding, and an origin at
    // zero nothing to its margin: only the widening of the slab interval keeps the rays
    // that end at, or graze, a corner.
    std::mt19937 rng(13);
    Boxes b = random_boxes(300, rng, 1, dvec3(0, 0, 25));
    for (std::size_t i = 0; i < b.lo.size(); ++i)
        for (int a = 0; a < 3; ++a) {
            b.lo[i][a] = static_cast<float>(b.lo[i][a]);
            b.hi[i][a] = static_cast<float>(b.hi[i][a]);
        }
    std::vector<TestRay> rays;
    for (std::size_t i = 0; i < b.lo.size(); ++i)
        for (int c = 0; c < 8; ++c) {
            const dvec3 corner(c & 1 ? b.hi[i].x : b.lo[i].x, c & 2 ? b.hi[i].y : b.lo[i].y,
                               c & 4 ? b.hi[i].z : b.lo[i].z);
            rays.push_back({dvec3(0), corner, c % 2 ? 1.0 : std::numeric_limits<double>::infinity()});
        }
    expect_conservative(b, rays, "float corners from the origin");
}

TEST(RacaBvhFloat, RaysFloatsCannotHoldGoOnInDoubles) {
    std::mt19937 rng(5);
    const Boxes b = random_boxes(400, rng);
    std::uniform_real_distribution<double> unit(-1, 1);
    std::vector<TestRay> rays;
    for (int r = 0; r < 600; ++r) {
        const std::size_t i = static_cast<std::size_t>(r) % b.lo.size();
        const dvec3 target = (b.lo[i] + b.hi[i]) * 0.5, u(unit(rng), unit(rng), unit(rng));
        switch (r % 3) {
            case 0: rays.push_back({target + 1e35 * u, -u, std::numeric_limits<double>::infinity()}); break;
            case 1: {  // a component whose inverse is beyond float
                dvec3 d = u;
                d[r % 3] = 1e-35;
                rays.push_back({target - 10.0 * d, d, std::numeric_limits<double>::infinity()});
                break;
            }
            default: rays.push_back({target - 1e-36 * u, 1e-36 * u, 2.0});  // 1/d beyond float
        }
        sr::raca::bvh_detail::FloatRay fr;
        ASSERT_FALSE(fr.set(SlabRay(rays.back().o, rays.back().d), 0.0, 20.0)) << r;
    }
    expect_conservative(b, rays, "beyond float");
}

TEST(RacaBvhFloat, ScenesFloatsCannotHoldGetDoubleNodes) {
    std::mt19937 rng(9);
    struct Case {
        double scale;
        dvec3 offset;
        bool floats;
    } cases[] = {
        {1, dvec3(0), true},        {1e20, dvec3(0), true},   {1e-20, dvec3(0), true},
        {1, dvec3(1e4, 0, 0), true},                                                // 40 across at 1e4
        {1e35, dvec3(0), false},    {1e-35, dvec3(0), false},                       // out of float range
        {1, dvec3(0, 1e6, 0), false},                                               // lost in rounding
    };
    for (const Case& c : cases) {
        const Boxes b = random_boxes(300, rng, c.scale, c.offset);
        const Bvh bvh = build(b);
        EXPECT_EQ(!bvh.wide.empty(), c.floats) << c.scale << " " << c.offset.y;
        EXPECT_EQ(!bvh.nodes.empty(), !c.floats) << c.scale << " " << c.offset.y;
        // Either kind, every box a ray enters is visited.
        std::uniform_real_distribution<double> unit(-1, 1);
        const double inf = std::numeric_limits<double>::infinity();
        for (int r = 0; r < 200; ++r) {
            const dvec3 u(unit(rng), unit(rng), unit(rng)), v(unit(rng), unit(rng), unit(rng));
            const dvec3 o = c.offset + u * (30.0 * c.scale), d = c.offset + v * (10.0 * c.scale) - o;
            std::uint64_t boxes = 0;
            const auto seen = sorted(visits(bvh, o, d, inf, sr::raca::native_lanes(), boxes));
            for (std::uint32_t k = 0; k < b.lo.size(); ++k)
                if (enters(o, d, inf, b.lo[k], b.hi[k])) {
                    ASSERT_TRUE(std::binary_search(seen.begin(), seen.end(), k)) << c.scale << " ray " << r;
                }
        }
    }
}

TEST(RacaBvhFloat, RaysWithNoFlatAxisTakeTheirFacesAsTheGenericTestDoes) {
    // The test for rays with no flat axis loads each face from where FloatRay says; every
    // sign combination must give the generic test's walk, item by item and box by box, and
    // miss no box the reference says the ray enters (swapped faces would miss most).
    std::mt19937 rng(21);
    const Boxes b = random_boxes(500, rng);
    const Bvh bvh = build(b, BvhBoxes::Float);
    std::uniform_real_distribution<double> unit(-1, 1), size(1e-3, 1);
    const double inf = std::numeric_limits<double>::infinity();
    using sr::raca::WalkOrder;
    using sr::raca::bvh_detail::walk_floats;
    for (int signs = 0; signs < 8; ++signs) {
        int entered = 0;
        for (int r = 0; r < 150; ++r) {
            dvec3 d;
            for (int a = 0; a < 3; ++a) d[a] = (signs >> a & 1 ? -1 : 1) * size(rng) * (r % 5 == 0 ? 1e-4 : 1);
            const dvec3 o = dvec3(unit(rng), unit(rng), unit(rng)) * (r % 2 ? 4.0 : 15.0) - d * (r % 2 ? 0.0 : 12.0 / glm::length(d));
            const double tmax = r % 3 ? inf : 20.0 / glm::length(d);
            sr::raca::bvh_detail::FloatRay fr;
            ASSERT_TRUE(fr.set(SlabRay(o, d), 0.0, bvh.bound));
            ASSERT_FALSE(fr.any_flat);
            for (Lanes4 lanes : {Lanes4::Sse2, Lanes4::Avx2}) {
                if (lanes == Lanes4::Avx2 && sr::raca::native_lanes() != Lanes4::Avx2) continue;
                std::uint64_t boxes[2] = {0, 0}, any_boxes[2] = {0, 0};
                std::vector<std::uint32_t> seen[2], any_seen[2];
                for (int g = 0; g < 2; ++g) {
                    auto near = [&](std::uint32_t i) { seen[g].push_back(i); return true; };
                    auto any = [&](std::uint32_t i) { any_seen[g].push_back(i); return true; };
                    walk_floats<WalkOrder::NearestFirst>(bvh, fr, tmax, boxes[g], near, lanes, g == 1);
                    walk_floats<WalkOrder::Any>(bvh, fr, tmax, any_boxes[g], any, lanes, g == 1);
                }
                ASSERT_EQ(seen[0], seen[1]) << signs << " ray " << r;
                ASSERT_EQ(boxes[0], boxes[1]) << signs << " ray " << r;
                ASSERT_EQ(any_seen[0], any_seen[1]) << signs << " ray " << r;
                ASSERT_EQ(any_boxes[0], any_boxes[1]) << signs << " ray " << r;
                const auto visited = sorted(seen[0]);
                for (std::uint32_t k = 0; k < b.lo.size(); ++k)
                    if (enters(o, d, tmax, b.lo[k], b.hi[k])) {
                        ++entered;
                        ASSERT_TRUE(std::binary_search(visited.begin(), visited.end(), k)) << signs << " ray " << r;
                    }
            }
        }
        EXPECT_GT(entered, 150) << signs;  // the rays do meet boxes
    }
    // A ray with a flat axis says so, and takes the generic test.
    sr::raca::bvh_detail::FloatRay fr;
    ASSERT_TRUE(fr.set(SlabRay(dvec3(0, 0, -30), dvec3(0.5, 0, 1)), 0.0, bvh.bound));
    EXPECT_TRUE(fr.any_flat);
}

}  // namespace
