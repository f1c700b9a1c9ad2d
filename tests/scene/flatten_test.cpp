// Flattening (paper §4): world-space polygons with Newell normals, zero-area and
// repeated-vertex rules, vertex normals per placed copy, and bounding spheres that
// enclose every polygon and every node.
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "scene_test_util.h"
#include "sr/geometry/polygon_shape.h"
#include "support/scenes.h"

namespace {

using srtest::scene_from_text;

const char* const kCube =
    "define cube\n"
    "  V000 0 0 0; V100 1 0 0; V110 1 1 0; V010 0 1 0;\n"
    "  V001 0 0 1; V101 1 0 1; V111 1 1 1; V011 0 1 1;\n"
    "  P red V000 V010 V110 V100;\n"
    "  P red V001 V101 V111 V011;\n"
    "  P red V000 V100 V101 V001;\n"
    "  P red V010 V011 V111 V110;\n"
    "  P red V000 V001 V011 V010;\n"
    "  P red V100 V110 V111 V101;\n"
    "defend;\n";

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double tol = 1e-12) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

// --- Newell normals ---

TEST(Flatten, NewellNormalLengthIsTwiceTheArea) {
    const glm::dvec3 square[] = {{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}};
    EXPECT_EQ(sr::newell_normal(square, 4), glm::dvec3(0, 0, 12));
    const glm::dvec3 far[] = {{1e8, 1e8, 1e8}, {1e8 + 1, 1e8, 1e8}, {1e8 + 1, 1e8 + 1, 1e8}};
    expect_near(sr::newell_normal(far, 3), {0, 0, 1}, 1e-6);  // no precision lost far from the origin
}

TEST(Flatten, ConcaveLShapeNormal) {
    // An L in the z = 0 plane, counter-clockwise seen from +z; the reflex corner is at (1, 1).
    sr::Scene s = scene_from_text("define L V1 0 0 0; V2 2 0 0; V3 2 1 0; V4 1 1 0; V5 1 2 0; V6 0 2 0;\n"
                                  "  P white V1 V2 V3 V4 V5 V6; defend;\n");
    ASSERT_EQ(s.polygons.size(), 1u);
    EXPECT_EQ(s.polygons[0].normal, glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.polygons[0].offset, 0.0);
    EXPECT_EQ(s.polygons[0].count, 6u);
    // The same L listed clockwise faces -z.
    sr::Scene r = scene_from_text("define L V1 0 0 0; V2 2 0 0; V3 2 1 0; V4 1 1 0; V5 1 2 0; V6 0 2 0;\n"
                                  "  P white V6 V5 V4 V3 V2 V1; defend;\n");
    EXPECT_EQ(r.polygons[0].normal, glm::dvec3(0, 0, -1));
}

TEST(Flatten, ConcaveLShapeOffPlaneAxis) {
    // The L in the plane x = 3, counter-clockwise seen from +x.
    sr::Scene s = scene_from_text("define L V1 3 0 0; V2 3 2 0; V3 3 2 1; V4 3 1 1; V5 3 1 2; V6 3 0 2;\n"
                                  "  P white V1 V2 V3 V4 V5 V6; defend;\n");
    EXPECT_EQ(s.polygons[0].normal, glm::dvec3(1, 0, 0));
    EXPECT_DOUBLE_EQ(s.polygons[0].offset, 3.0);
}

TEST(Flatten, NonPlanarPolygonGetsTheAverageNormal) {
    // A saddle: alternate corners raised and lowered; by symmetry Newell's normal is +z.
    sr::Scene s = scene_from_text("define saddle V1 1 0 0.3; V2 0 1 -0.3; V3 -1 0 0.3; V4 0 -1 -0.3;\n"
                                  "  P white V1 V2 V3 V4; defend;\n");
    ASSERT_FALSE(s.polygons[0].degenerate());
    expect_near(s.polygons[0].normal, {0, 0, 1});
    EXPECT_NEAR(s.polygons[0].offset, 0.0, 1e-12);
    EXPECT_EQ(s.degenerate_polygons, 0u);
}

TEST(Flatten, TiltedPolygonNormal) {
    sr::Scene s = scene_from_text("define t V1 0 0 0; V2 1 0 1; V3 0 1 0; P white V1 V2 V3; defend;\n");
    expect_near(s.polygons[0].normal, glm::normalize(glm::dvec3(-1, 0, 1)));
}

// --- zero area, repeats, collinear corners ---

TEST(Flatten, CollinearTriangleIsDegenerate) {
    sr::Scene s = scene_from_text("define a V1 0 0 0; V2 1 0 0; V3 2 0 0; V4 0 1 0;\n"
                                  "  P white V1 V2 V3; P white V1 V2 V4; defend;\n");
    ASSERT_EQ(s.polygons.size(), 2u);
    EXPECT_TRUE(s.polygons[0].degenerate());
    EXPECT_EQ(s.polygons[0].normal, glm::dvec3(0.0));
    EXPECT_FALSE(s.polygons[1].degenerate());
    EXPECT_EQ(s.degenerate_polygons, 1u);
}

TEST(Flatten, CollinearUpToRoundingIsDegenerate) {
    // On one line in exact arithmetic, but the decimal coordinates round: Newell's normal
    // is ~1e-15, not 0. Zero area is judged relative to the polygon's size.
    sr::Scene s = scene_from_text("define a V1 0.1 0.2 0.3; V2 0.7 1.4 2.1; V3 1.3 2.6 3.9; V4 0.4 0.8 1.2;\n"
                                  "  P white V1 V2 V3; P white V1 V2 V3 V4; defend;\n"
                                  "define scene call a; call a rotate x 30 scale 1e5; defend;\n");
    for (const sr::Polygon& p : s.polygons) EXPECT_TRUE(p.degenerate());
    EXPECT_EQ(s.degenerate_polygons, 4u);
}

TEST(Flatten, ZeroAreaFromRepeatedVertices) {
    sr::Scene s = scene_from_text("define a V1 0 0 0; V2 1 0 0; V3 0 1 0;\n"
                                  "  P white V1 V1 V1;\n"      // one corner left
                                  "  P white V1 V2 V1;\n"      // V1 V2 (the closing repeat dropped)
                                  "  P white V1 V2 V1 V2;\n"   // a figure of zero area
                                  "  P white V1 V2 V3;\n"
                                  "defend;\n");
    ASSERT_EQ(s.polygons.size(), 4u);
    EXPECT_EQ(s.polygons[0].count, 1u);
    EXPECT_EQ(s.polygons[1].count, 2u);
    EXPECT_EQ(s.polygons[2].count, 4u);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(s.polygons[i].degenerate()) << i;
    EXPECT_FALSE(s.polygons[3].degenerate());
    EXPECT_EQ(s.degenerate_polygons, 3u);
}

TEST(Flatten, ConsecutiveRepeatsAreDropped) {
    sr::Scene s = scene_from_text("define a V1 0 0 0; V2 1 0 0; V3 0 1 0;\n"
                                  "  P white V1 V2 V2 V2 V3 V3 V1; defend;\n");
    const sr::Polygon& p = s.polygons[0];
    ASSERT_EQ(p.count, 3u);
    EXPECT_EQ(s.corner_position(p, 0), glm::dvec3(0, 0, 0));
    EXPECT_EQ(s.corner_position(p, 1), glm::dvec3(1, 0, 0));
    EXPECT_EQ(s.corner_position(p, 2), glm::dvec3(0, 1, 0));
    EXPECT_EQ(p.normal, glm::dvec3(0, 0, 1));
}

TEST(Flatten, CollinearCornersAreKept) {
    // A square with an extra corner in the middle of its bottom edge.
    sr::Scene s = scene_from_text("define a V1 0 0 0; Vm 0.5 0 0; V2 1 0 0; V3 1 1 0; V4 0 1 0;\n"
                                  "  P white V1 Vm V2 V3 V4; defend;\n");
    EXPECT_EQ(s.polygons[0].count, 5u);
    EXPECT_EQ(s.polygons[0].normal, glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.degenerate_polygons, 0u);
}

TEST(Flatten, TinyPolygonIsNotDegenerate) {
    // Zero area is judged relative to the polygon's own size.
    sr::Scene s = scene_from_text("define a V1 0 0 0; V2 1e-7 0 0; V3 0 1e-7 0; P white V1 V2 V3; defend;\n"
                                  "define scene call a scale 1e-3; defend;\n");
    EXPECT_FALSE(s.polygons[0].degenerate());
    EXPECT_EQ(s.polygons[0].normal, glm::dvec3(0, 0, 1));
}

TEST(Flatten, TheZeroAreaRuleIsTheSameWithOrWithoutTheSphere) {
    // Without a sphere, polygon_shape decides most polygons on a bound of the perimeter
    // instead of the perimeter itself; every answer must be the one the perimeter gives
    // (with a sphere it is always taken), bit for bit. Slivers are made ever thinner
    // through the rule's threshold (|n| = 1e-12 · perimeter²), at scales that are and are
    // not rescaled, as triangles, quads and 7-gons.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(-1, 1);
    int degenerate = 0, kept = 0;
    for (double scale : {1.0, 1e-70, 1e70, 3e5})
        for (std::size_t n : {3u, 4u, 7u})
            for (int k = 0; k < 400; ++k) {
                // Corners along a segment, pushed off it by `thick` (near the threshold for
                // k past 200: thickness ~ 1e-12 of the length, times a factor about 1).
                const double thick = k < 200 ? std::pow(10.0, -k / 20.0) : 1e-12 * std::pow(2.0, unit(rng) * 3);
                const glm::dvec3 a(unit(rng), unit(rng), unit(rng)), b(unit(rng), unit(rng), unit(rng)),
                    off(unit(rng), unit(rng), unit(rng));
                std::vector<glm::dvec3> pts(n);
                for (std::size_t i = 0; i < n; ++i) {
                    const double u = static_cast<double>(i) / static_cast<double>(n - 1);
                    const double bump = (i % 2 ? 1 : -1) * thick * (1 + 0.25 * unit(rng));
                    pts[i] = scale * (a + u * (b - a) + bump * off) + glm::dvec3(scale * 10);
                }
                std::vector<glm::dvec3> p1 = pts, p2 = pts;
                const sr::PolygonShape without = sr::polygon_shape(p1.data(), n, false);
                const sr::PolygonShape with = sr::polygon_shape(p2.data(), n, true);
                ASSERT_EQ(without.degenerate(), with.degenerate()) << scale << " " << n << " " << k;
                ASSERT_EQ(without.normal, with.normal) << scale << " " << n << " " << k;
                ASSERT_EQ(without.offset, with.offset) << scale << " " << n << " " << k;
                ASSERT_EQ(without.sphere.center, with.sphere.center) << scale << " " << n << " " << k;
                (with.degenerate() ? degenerate : kept) += 1;
            }
    // Both sides of the threshold are met.
    EXPECT_GT(degenerate, 200);
    EXPECT_GT(kept, 2000);
}

TEST(Flatten, DegenerateCountCoversEveryCopy) {
    sr::Scene s = scene_from_text("define a V1 0 0 0; V2 1 0 0; V3 2 0 0; V4 0 1 0;\n"
                                  "  P white V1 V2 V3; P white V1 V2 V4; defend;\n"
                                  "define scene call a; call a translate 0 0 1; call a mirror x; defend;\n");
    EXPECT_EQ(s.polygons.size(), 6u);
    EXPECT_EQ(s.degenerate_polygons, 3u);
}

// --- vertex normals ---

TEST(Flatten, CubeCornerVertexNormal) {
    sr::Scene s = scene_from_text(kCube);
    ASSERT_EQ(s.positions.size(), 8u);
    for (std::size_t v = 0; v < 8; ++v) {
        glm::dvec3 outward = glm::normalize(s.positions[v] - glm::dvec3(0.5));
        expect_near(s.normals[v], outward);
    }
    expect_near(s.normals[6], glm::normalize(glm::dvec3(1, 1, 1)));  // V111
}

TEST(Flatten, TwoCopiesDoNotMixVertexNormals) {
    // The copies touch: copy 1's V111 and copy 2's V011 are both at (1, 1, 1).
    sr::Scene s = scene_from_text(std::string(kCube) + "define scene call cube; call cube translate 1 0 0; defend;\n");
    ASSERT_EQ(s.positions.size(), 16u);
    EXPECT_EQ(s.positions[6], glm::dvec3(1, 1, 1));
    EXPECT_EQ(s.positions[8 + 7], glm::dvec3(1, 1, 1));
    expect_near(s.normals[6], glm::normalize(glm::dvec3(1, 1, 1)));
    expect_near(s.normals[8 + 7], glm::normalize(glm::dvec3(-1, 1, 1)));
}

TEST(Flatten, VertexNormalsOfAMirroredCopyPointOutward) {
    sr::Scene s = scene_from_text(std::string(kCube) + "define scene call cube mirror x translate 4 0 0; defend;\n");
    for (std::size_t v = 0; v < 8; ++v)
        expect_near(s.normals[v], glm::normalize(s.positions[v] - glm::dvec3(3.5, 0.5, 0.5)));
}

TEST(Flatten, VertexNormalsShareByNameNotByPosition) {
    // Two triangles share V2 by name; Vb sits where V2 is but belongs to the second only.
    sr::Scene s = scene_from_text("define a V1 0 0 0; V2 1 0 0; V3 0 1 0; V4 1 0 -1; Vb 1 0 0;\n"
                                  "  P white V1 V2 V3;\n"   // normal +z
                                  "  P white V3 V2 V4;\n"   // shares V2
                                  "  P white V3 Vb V4;\n"   // the same plane again, through Vb
                                  "defend;\n");
    glm::dvec3 n0 = s.polygons[0].normal, n1 = s.polygons[1].normal;
    EXPECT_EQ(n0, glm::dvec3(0, 0, 1));
    expect_near(s.normals[1], glm::normalize(n0 + n1));  // V2
    expect_near(s.normals[4], n1);                       // Vb: only the third polygon
    expect_near(s.normals[0], n0);                       // V1: only the first
}

TEST(Flatten, VertexNormalsComeFromWorldGeometry) {
    // A roof ridge stretched along y: the world-space plane normals change, and so does
    // their average at the ridge.
    sr::Scene s = scene_from_text("define roof V1 -1 0 0; V2 0 1 0; V3 1 0 0; V4 -1 0 -1; V5 0 1 -1; V6 1 0 -1;\n"
                                  "  P white V1 V2 V5 V4; P white V2 V3 V6 V5; defend;\n"
                                  "define scene call roof scale 1 3 1; defend;\n");
    glm::dvec3 left = glm::normalize(glm::cross(s.positions[1] - s.positions[0], s.positions[4] - s.positions[1]));
    glm::dvec3 right = glm::normalize(glm::cross(s.positions[2] - s.positions[1], s.positions[5] - s.positions[2]));
    expect_near(s.polygons[0].normal, left);
    expect_near(s.polygons[1].normal, right);
    expect_near(s.normals[1], glm::normalize(left + right));
    expect_near(s.normals[1], {0, 1, 0});
    expect_near(s.normals[0], left);
}

TEST(Flatten, DegeneratePolygonsDoNotTiltVertexNormals) {
    sr::Scene s = scene_from_text("define a V1 0 0 0; V2 1 0 0; V3 0 1 0; V4 2 0 0;\n"
                                  "  P white V1 V2 V3; P white V1 V2 V4; defend;\n");
    expect_near(s.normals[0], {0, 0, 1});
    EXPECT_EQ(s.normals[3], glm::dvec3(0.0));  // V4 touches only the degenerate polygon
}

TEST(Flatten, CancellingNormalsFallBackToThePlaneNormal) {
    // A two-sided sheet: the same triangle both ways round; its vertex normals cancel.
    sr::Scene s = scene_from_text("define a V1 0 0 0; V2 1 0 0; V3 0 1 0; P white V1 V2 V3; P white V3 V2 V1; defend;\n");
    EXPECT_EQ(s.normals[0], glm::dvec3(0.0));
    EXPECT_EQ(s.corner_normal(s.polygons[0], 0), glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.corner_normal(s.polygons[1], 0), glm::dvec3(0, 0, -1));
}

// --- crease angle ---

// Three triangles around vertex O (the first corner of each), their normals n1 = +z, n2
// 60 degrees from it and n3 90 degrees from it (30 from n2). At each corner a polygon
// averages only those within the angle of its own, so the normal is per corner.
TEST(Flatten, ACreaseAngleAveragesOnlyTheNormalsWithinIt) {
    const double c = 0.5, s = std::sqrt(3.0) / 2;  // cos and sin of 60 degrees
    char vp[64];
    std::snprintf(vp, sizeof vp, "VP %.17g 0 %.17g;", -c, s);
    const std::string fan = "define fan VO 0 0 0; VA 1 0 0; VB 0 1 0; " + std::string(vp) + " VQ 0 0 1; VR 0 -1 0;\n"
                            "  P white VO VA VB; P white VO VB VP; P white VO VQ VR; defend;\n";
    const glm::dvec3 n1(0, 0, 1), n2(s, 0, c), n3(1, 0, 0);
    auto corner = [](const sr::Scene& scene, int polygon, int k) {
        return scene.corner_normal(scene.polygons[polygon], k);
    };
    const sr::PlacedScene placed = srtest::placed_from_text(fan);
    const sr::Scene none = sr::flatten(placed);
    EXPECT_TRUE(none.corner_normals.empty());
    const glm::dvec3 all = glm::normalize(n1 + n2 + n3);
    for (int p = 0; p < 3; ++p) expect_near(corner(none, p, 0), all);

    const sr::Scene c70 = sr::flatten(placed, sr::Crease(70.0));
    ASSERT_EQ(c70.corner_normals.size(), c70.corners.size());
    expect_near(corner(c70, 0, 0), glm::normalize(n1 + n2));       // n3 is 90 degrees away
    expect_near(corner(c70, 1, 0), all);                           // both within 70 of n2
    expect_near(corner(c70, 2, 0), glm::normalize(n2 + n3));       // n1 is 90 degrees away
    expect_near(corner(c70, 0, 2), glm::normalize(n1 + n2));       // VB: the first two, 60 apart
    expect_near(corner(c70, 1, 1), glm::normalize(n1 + n2));
    expect_near(corner(c70, 0, 1), n1);                            // VA: the first alone

    const sr::Scene c20 = sr::flatten(placed, sr::Crease(20.0));
    expect_near(corner(c20, 0, 0), n1);
    expect_near(corner(c20, 1, 0), n2);
    expect_near(corner(c20, 2, 0), n3);
    expect_near(corner(c20, 0, 2), n1);

    const sr::Scene c100 = sr::flatten(placed, sr::Crease(100.0));
    for (std::size_t i = 0; i < c100.corners.size(); ++i)
        EXPECT_EQ(c100.corner_normals[i], none.normals[c100.corners[i]]) << "corner " << i;
}

// With an angle that every two polygons at a vertex are within, each corner's normal is
// its vertex's, to the bit: the same normals summed in the same order (a globe's vertices
// have 4 to 16 polygons, whose sums round differently in another order).
TEST(Flatten, AWideCreaseSumsTheNormalsAsThePapersRuleDoes) {
    const sr::PlacedScene placed = srtest::placed_from_text(ref::globe({0, 0, 0}, 1, 8, 16, ref::kWhite).shared_text());
    const sr::Scene paper = sr::flatten(placed), wide = sr::flatten(placed, sr::Crease(179.0));
    ASSERT_EQ(wide.corner_normals.size(), wide.corners.size());
    for (std::size_t i = 0; i < wide.corners.size(); ++i)
        ASSERT_EQ(wide.corner_normals[i], paper.normals[wide.corners[i]]) << "corner " << i;
}

// Two quads meeting at a right angle along their shared edge, and a mirrored copy of them:
// 30 degrees keeps the edge sharp, 100 rounds it.
TEST(Flatten, ACreaseAngleKeepsARightAngleSharp) {
    const sr::PlacedScene placed = srtest::placed_from_text(
        "define fold V1 -1 0 0; V2 0 0 0; V3 0 0 -1; V4 -1 0 -1; V5 0 -1 0; V6 0 -1 -1;\n"
        "  P white V1 V2 V3 V4; P white V2 V5 V6 V3; defend;\n"  // +y, then +x
        "define scene call fold; call fold mirror x translate 3 0 0; defend;\n");
    const sr::Scene sharp = sr::flatten(placed, sr::Crease(30.0)), round = sr::flatten(placed, sr::Crease(100.0));
    // Corner 1 of the first quad and corner 0 of the second are V2; in the mirrored copy
    // the corners are reversed (corners 2 and 3).
    EXPECT_EQ(sharp.corner_normal(sharp.polygons[0], 1), glm::dvec3(0, 1, 0));
    EXPECT_EQ(sharp.corner_normal(sharp.polygons[1], 0), glm::dvec3(1, 0, 0));
    expect_near(round.corner_normal(round.polygons[0], 1), glm::normalize(glm::dvec3(1, 1, 0)));
    expect_near(round.corner_normal(round.polygons[1], 0), glm::normalize(glm::dvec3(1, 1, 0)));
    EXPECT_EQ(sharp.corner_normal(sharp.polygons[2], 2), glm::dvec3(0, 1, 0));
    EXPECT_EQ(sharp.corner_normal(sharp.polygons[3], 3), glm::dvec3(-1, 0, 0));
    expect_near(round.corner_normal(round.polygons[3], 3), glm::normalize(glm::dvec3(-1, 1, 0)));
    // Away from the edge, one polygon: its own normal either way.
    EXPECT_EQ(round.corner_normal(round.polygons[0], 0), glm::dvec3(0, 1, 0));
    EXPECT_THROW(sr::Crease(-1.0), std::invalid_argument);
    EXPECT_THROW(sr::Crease(std::nan("")), std::invalid_argument);
    EXPECT_TRUE(sr::Crease(180.0).none());
}

// --- nodes and bounding spheres ---

TEST(Flatten, NodesMirrorTheCallTree) {
    sr::Scene s = scene_from_text(std::string(kCube) + "define pair call cube; call cube translate 2 0 0; defend;\n"
                                                       "define scene call pair; call cube scale 3; call pair mirror y; defend;\n");
    ASSERT_EQ(s.nodes.size(), 1u + 3u + 2u + 2u);
    const sr::Node& root = s.nodes[0];
    EXPECT_EQ(root.polygon_count, 0u);
    EXPECT_EQ(root.child_count, 3u);
    std::uint64_t polygons = 0;
    for (const sr::Node& n : s.nodes) polygons += n.polygon_count;
    EXPECT_EQ(polygons, 5u * 6u);
    EXPECT_EQ(s.polygons.size(), 30u);
    for (std::size_t i = 0; i < s.polygons.size(); ++i) {
        const sr::Node& n = s.nodes[s.polygons[i].node];
        EXPECT_GE(i, n.first_polygon);
        EXPECT_LT(i, n.first_polygon + n.polygon_count);
    }
}

// Checks that every polygon's sphere holds its corners and every node's sphere holds its
// polygons' spheres, its children's spheres and every corner below it.
void expect_spheres_enclose(const sr::Scene& s) {
    auto inside = [](const glm::dvec3& p, const sr::Sphere& sp) { return glm::length(p - sp.center) <= sp.radius; };
    auto holds = [](const sr::Sphere& outer, const sr::Sphere& inner) {
        return glm::length(inner.center - outer.center) + inner.radius <= outer.radius;
    };
    for (std::size_t i = 0; i < s.polygons.size(); ++i) {
        const sr::Polygon& p = s.polygons[i];
        EXPECT_TRUE(std::isfinite(p.sphere.radius));
        for (std::uint32_t c = 0; c < p.count; ++c) EXPECT_TRUE(inside(s.corner_position(p, c), p.sphere)) << i;
    }
    // Corners below each node, gathered recursively.
    std::function<void(std::uint32_t, const sr::Sphere&)> check_below = [&](std::uint32_t ni, const sr::Sphere& sp) {
        const sr::Node& n = s.nodes[ni];
        for (std::uint32_t i = 0; i < n.polygon_count; ++i) {
            const sr::Polygon& p = s.polygons[n.first_polygon + i];
            for (std::uint32_t c = 0; c < p.count; ++c) EXPECT_TRUE(inside(s.corner_position(p, c), sp)) << ni;
        }
        for (std::uint32_t i = 0; i < n.child_count; ++i) check_below(n.first_child + i, sp);
    };
    std::function<bool(std::uint32_t)> has_polygons = [&](std::uint32_t ni) {
        const sr::Node& n = s.nodes[ni];
        if (n.polygon_count) return true;
        for (std::uint32_t i = 0; i < n.child_count; ++i)
            if (has_polygons(n.first_child + i)) return true;
        return false;
    };
    for (std::uint32_t ni = 0; ni < s.nodes.size(); ++ni) {
        const sr::Node& n = s.nodes[ni];
        for (std::uint32_t i = 0; i < n.polygon_count; ++i)
            EXPECT_TRUE(holds(n.sphere, s.polygons[n.first_polygon + i].sphere)) << "node " << ni << " polygon " << i;
        for (std::uint32_t i = 0; i < n.child_count; ++i) {
            if (has_polygons(n.first_child + i)) {
                EXPECT_TRUE(holds(n.sphere, s.nodes[n.first_child + i].sphere)) << "node " << ni << " child " << i;
            }
        }
        check_below(ni, n.sphere);
    }
}

std::string sphere_scene(const std::string& outer_transform) {
    return std::string(kCube) +
           "define blade V1 0 0 0; V2 5 0.1 0; V3 5 0.4 0.2; V4 0.2 1 0; P white V1 V2 V3 V4; defend;\n"
           "define fan call blade; call blade rotate z 72; call blade rotate z 144 translate 0 0 1;\n"
           "  call blade rotate y 216 scale 0.5 2 1; call cube translate -0.5 -0.5 -0.5; defend;\n"
           "define group call fan; call fan translate 10 -3 2 rotate x 33; call cube scale 4 0.1 0.1; defend;\n"
           "define scene call group " + outer_transform + "; call fan mirror z translate 0 20 0; defend;\n";
}

TEST(Flatten, BoundingSpheresEncloseEverything) {
    sr::Scene s = scene_from_text(sphere_scene(""));
    EXPECT_GT(s.nodes.size(), 10u);
    expect_spheres_enclose(s);
}

TEST(Flatten, BoundingSpheresEncloseAfterSmallScale) {
    expect_spheres_enclose(scene_from_text(sphere_scene("scale 1e-4")));
}

TEST(Flatten, BoundingSpheresEncloseAfterLargeScale) {
    expect_spheres_enclose(scene_from_text(sphere_scene("scale 1e6")));
    expect_spheres_enclose(scene_from_text(sphere_scene("scale 1e6 translate 1e7 -3e6 5e5")));
}

TEST(Flatten, BoundingSpheresEncloseAfterMirroring) {
    expect_spheres_enclose(scene_from_text(sphere_scene("mirror x")));
    expect_spheres_enclose(scene_from_text(sphere_scene("scale -1e-4 2e-4 1e-4 mirror y rotate z 17")));
}

TEST(Flatten, PolygonSphereIsNotHuge) {
    // Enclosing need not be minimal, but a unit square's sphere should not be absurdly large.
    sr::Scene s = scene_from_text("define sq V1 0 0 0; V2 1 0 0; V3 1 1 0; V4 0 1 0; P white V1 V2 V3 V4; defend;\n");
    EXPECT_LE(s.polygons[0].sphere.radius, 1.5);
    EXPECT_LE(s.nodes[0].sphere.radius, 1.5);
}

}  // namespace
