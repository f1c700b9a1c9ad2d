// raca's exact ray-polygon test: the crossing number, computed without a branch per edge,
// decides as the rule states it edge by edge, on rays through corners and along edges too,
// and makes no infinity or NaN at the largest coordinates a scene may hold.
#include <gtest/gtest.h>

#include <cfenv>
#include <cstdint>
#include <random>
#include <vector>

#include "sr/raca/exact_test.h"
#include "sr/util/numerics.h"

namespace {

using glm::dvec3;

/// The rule as the paper's crossing number states it: an edge counts where its ends lie on
/// either side of v = 0 (half-open) and it crosses at u > 0.
bool rule(const sr::raca::RaySpace& rs, const std::vector<dvec3>& c) {
    bool inside = false;
    const dvec3 last = c.back() - rs.ray.origin;
    double au = glm::dot(last, rs.u), av = glm::dot(last, rs.v);
    for (const dvec3& p : c) {
        const dvec3 q = p - rs.ray.origin;
        const double bu = glm::dot(q, rs.u), bv = glm::dot(q, rs.v);
        if ((av > 0) != (bv > 0)) {
            const double cross = au * bv - bu * av;
            if ((cross > 0) == (bv > av) && cross != 0) inside = !inside;
        }
        au = bu;
        av = bv;
    }
    return inside;
}

bool passes(const sr::raca::RaySpace& rs, const std::vector<dvec3>& c) {
    return sr::raca::passes_inside(rs, static_cast<std::uint32_t>(c.size()),
                                   [&](std::uint32_t k) -> const dvec3& { return c[k]; });
}

TEST(RacaExactTest, TheCrossingNumberDecidesAsTheRuleDoes) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1, 1);
    std::uniform_int_distribution<int> corners(3, 12), small(-2, 2);
    int inside = 0, outside = 0;
    for (int r = 0; r < 20000; ++r) {
        std::vector<dvec3> c(static_cast<std::size_t>(corners(rng)));
        // Half on a small integer grid: corners on the ray, edges through it, v exactly 0.
        for (dvec3& p : c) p = r % 2 ? dvec3(small(rng), small(rng), 3) : dvec3(unit(rng), unit(rng), unit(rng) + 3);
        const dvec3 o = r % 2 ? dvec3(small(rng) * 0.5, small(rng) * 0.5, 0) : dvec3(unit(rng), unit(rng), 0) * 0.5;
        const dvec3 d = r % 3 ? dvec3(0, 0, 1) : dvec3(unit(rng) * 0.3, unit(rng) * 0.3, 1);
        const sr::raca::RaySpace rs(sr::Ray{o, d});
        const bool want = rule(rs, c);
        ASSERT_EQ(passes(rs, c), want) << "polygon " << r;
        (want ? inside : outside)++;
    }
    EXPECT_GT(inside, 3000);  // both answers are common
    EXPECT_GT(outside, 3000);
}

TEST(RacaExactTest, APacketAnswersEveryRayOfItsMaskAsTheRayAlone) {
    // The packet test takes the lane pairs that hold a ray of the mask: for every mask of
    // eight rays, each ray's bit is the one-ray test's, and no bit outside the mask is set.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(-1, 1);
    std::uniform_int_distribution<int> corners(3, 9), small(-2, 2);
    int inside = 0;
    for (int r = 0; r < 300; ++r) {
        std::vector<dvec3> c(static_cast<std::size_t>(corners(rng)));
        for (dvec3& p : c) p = r % 2 ? dvec3(small(rng), small(rng), 3) : dvec3(unit(rng), unit(rng), unit(rng) + 3);
        sr::raca::RayFrame frames[sr::raca::kPacketRays];
        sr::raca::PacketMask alone = 0;
        for (unsigned k = 0; k < sr::raca::kPacketRays; ++k) {
            const dvec3 o = r % 2 ? dvec3(small(rng) * 0.5, small(rng) * 0.5, 0) : dvec3(unit(rng), unit(rng), 0) * 0.5;
            const dvec3 d = r % 3 ? dvec3(0, 0, 1) : dvec3(unit(rng) * 0.3, unit(rng) * 0.3, 1);
            frames[k] = sr::raca::RayFrame(sr::Ray{o, d});
            if (sr::raca::passes_inside(frames[k], static_cast<std::uint32_t>(c.size()),
                                        [&](std::uint32_t j) -> const dvec3& { return c[j]; }))
                alone |= 1u << k;
        }
        sr::raca::FramePacket packet;
        packet.set(frames, sr::raca::kPacketRays);
        for (sr::raca::PacketMask m = 0; m < 256; ++m) {
            const sr::raca::PacketMask got = sr::raca::passes_inside(
                packet, m, static_cast<std::uint32_t>(c.size()), [&](std::uint32_t j) -> const dvec3& { return c[j]; });
            ASSERT_EQ(got, alone & m) << "polygon " << r << ", mask " << m;
        }
        inside += __builtin_popcount(alone);
    }
    EXPECT_GT(inside, 300);  // the rays pass inside often enough for the bits to matter
}

TEST(RacaExactTest, TheLargestCoordinatesMakeNoInfinityOrNaN) {
    // Every edge's cross product is made, those that do not cross v = 0 too: at the
    // coordinate limit, seen from an origin at the opposite corner, none overflows.
    const double m = sr::numerics::kMaxCoordinate;
    const std::vector<dvec3> quad = {{m, m, m}, {-m, m, m}, {-m, -m, m}, {m, -m, m}};
    const std::vector<dvec3> far = {{m, m, m}, {m, 0.5 * m, m}, {0.5 * m, m, m}};
    std::feclearexcept(FE_ALL_EXCEPT);
    const sr::raca::RaySpace down(sr::Ray{dvec3(0, 0, -m), dvec3(0, 0, 1)});
    const sr::raca::RaySpace slant(sr::Ray{dvec3(-m, -m, -m), dvec3(1, 0.5, 0.25)});
    EXPECT_TRUE(passes(down, quad));
    EXPECT_FALSE(passes(down, far));
    EXPECT_EQ(passes(slant, quad), rule(slant, quad));
    EXPECT_EQ(passes(slant, far), rule(slant, far));
    EXPECT_EQ(std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO), 0);
}

}  // namespace
