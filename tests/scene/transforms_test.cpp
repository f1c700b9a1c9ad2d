// The transforms of `call` (docs/scene-format.md): rotation sense, the order they are applied in,
// scale and mirror, nesting, and that reflections keep polygons facing outward.
#include <cmath>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "scene_test_util.h"

namespace {

// A triangle whose first vertex is `p`, placed once by the root with `transforms`;
// returns where `p` lands.
glm::dvec3 place(const std::string& transforms, glm::dvec3 p) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "define a V1 %.17g %.17g %.17g; V2 7 0 0; V3 0 7 0; P white V1 V2 V3; defend;\n",
                  p.x, p.y, p.z);
    sr::Scene s = srtest::scene_from_text(std::string(buf) + "define scene call a " + transforms + "; defend;\n");
    return s.positions[0];
}

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double tol = 1e-12) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

// --- rotation sense: right-handed, counter-clockwise looking down the axis at the origin ---

TEST(Transforms, RotateZ90MapsXToY) { EXPECT_EQ(place("rotate z 90", {1, 0, 0}), glm::dvec3(0, 1, 0)); }
TEST(Transforms, RotateX90MapsYToZ) { EXPECT_EQ(place("rotate x 90", {0, 1, 0}), glm::dvec3(0, 0, 1)); }
TEST(Transforms, RotateY90MapsZToX) { EXPECT_EQ(place("rotate y 90", {0, 0, 1}), glm::dvec3(1, 0, 0)); }

TEST(Transforms, RotateFullCycles) {
    // The rest of each cycle: z turns y to -x, x turns z to -y, y turns x to -z.
    EXPECT_EQ(place("rotate z 90", {0, 1, 0}), glm::dvec3(-1, 0, 0));
    EXPECT_EQ(place("rotate x 90", {0, 0, 1}), glm::dvec3(0, -1, 0));
    EXPECT_EQ(place("rotate y 90", {1, 0, 0}), glm::dvec3(0, 0, -1));
    // The axis itself stays.
    EXPECT_EQ(place("rotate z 90", {0, 0, 2}), glm::dvec3(0, 0, 2));
}

TEST(Transforms, RotateNegativeAndLargeAngles) {
    EXPECT_EQ(place("rotate z -90", {1, 0, 0}), glm::dvec3(0, -1, 0));
    EXPECT_EQ(place("rotate z 180", {1, 2, 0}), glm::dvec3(-1, -2, 0));
    EXPECT_EQ(place("rotate z 450", {1, 0, 0}), glm::dvec3(0, 1, 0));
    EXPECT_EQ(place("rotate z -270", {1, 0, 0}), glm::dvec3(0, 1, 0));
    EXPECT_EQ(place("rotate z 360", {1, 2, 3}), glm::dvec3(1, 2, 3));
    expect_near(place("rotate z 720.5", {1, 0, 0}), {std::cos(0.5 * M_PI / 180), std::sin(0.5 * M_PI / 180), 0});
}

TEST(Transforms, RotateArbitraryAngle) {
    expect_near(place("rotate z 30", {1, 0, 0}), {std::sqrt(3.0) / 2, 0.5, 0});
    expect_near(place("rotate x 30", {0, 1, 0}), {0, std::sqrt(3.0) / 2, 0.5});
    expect_near(place("rotate y 30", {0, 0, 1}), {0.5, 0, std::sqrt(3.0) / 2});
    expect_near(place("rotate y -45", {1, 0, 0}), {std::sqrt(0.5), 0, std::sqrt(0.5)});
}

// --- order: the transforms apply to the called object's coordinates in the order written ---

TEST(Transforms, TranslateThenRotateDiffersFromRotateThenTranslate) {
    EXPECT_EQ(place("translate 1 0 0 rotate z 90", {0, 0, 0}), glm::dvec3(0, 1, 0));
    EXPECT_EQ(place("rotate z 90 translate 1 0 0", {0, 0, 0}), glm::dvec3(1, 0, 0));
}

TEST(Transforms, ScaleThenTranslateDiffersFromTranslateThenScale) {
    EXPECT_EQ(place("scale 2 translate 1 0 0", {1, 0, 0}), glm::dvec3(3, 0, 0));
    EXPECT_EQ(place("translate 1 0 0 scale 2", {1, 0, 0}), glm::dvec3(4, 0, 0));
}

TEST(Transforms, TwoRotationsInOrder) {
    // x --rotate z 90--> y --rotate x 90--> z; the other order: x stays x, then goes to y.
    EXPECT_EQ(place("rotate z 90 rotate x 90", {1, 0, 0}), glm::dvec3(0, 0, 1));
    EXPECT_EQ(place("rotate x 90 rotate z 90", {1, 0, 0}), glm::dvec3(0, 1, 0));
}

TEST(Transforms, NoTransformIsIdentity) { EXPECT_EQ(place("", {1.5, -2, 3}), glm::dvec3(1.5, -2, 3)); }

TEST(Transforms, TranslateAddsOffset) {
    EXPECT_EQ(place("translate 1 -2 0.5", {1, 1, 1}), glm::dvec3(2, -1, 1.5));
    EXPECT_EQ(place("translate 1 0 0 translate 0 2 0", {0, 0, 0}), glm::dvec3(1, 2, 0));
}

TEST(Transforms, ScaleUniformAndPerAxis) {
    EXPECT_EQ(place("scale 2", {1, -2, 3}), glm::dvec3(2, -4, 6));
    EXPECT_EQ(place("scale 2 3 4", {1, 1, 1}), glm::dvec3(2, 3, 4));
    EXPECT_EQ(place("scale 0.5 translate 1 1 1", {2, 2, 2}), glm::dvec3(2, 2, 2));
}

TEST(Transforms, ScaleWithNegativeFactorsReflects) {
    EXPECT_EQ(place("scale -1 1 1", {1, 2, 3}), glm::dvec3(-1, 2, 3));
    EXPECT_EQ(place("scale -2", {1, 2, 3}), glm::dvec3(-2, -4, -6));
    EXPECT_EQ(place("scale 1 -3 1", {1, 2, 3}), glm::dvec3(1, -6, 3));
}

TEST(Transforms, MirrorNegatesOneCoordinate) {
    EXPECT_EQ(place("mirror x", {1, 2, 3}), glm::dvec3(-1, 2, 3));
    EXPECT_EQ(place("mirror y", {1, 2, 3}), glm::dvec3(1, -2, 3));
    EXPECT_EQ(place("mirror z", {1, 2, 3}), glm::dvec3(1, 2, -3));
    // Mirroring after a translation mirrors the translated point.
    EXPECT_EQ(place("translate 3 0 0 mirror x", {1, 0, 0}), glm::dvec3(-4, 0, 0));
    EXPECT_EQ(place("mirror x translate 3 0 0", {1, 0, 0}), glm::dvec3(2, 0, 0));
}

TEST(Transforms, ComposeMatchesTheStatement) {
    // The library's compose() on its own: world = matrix * local.
    std::vector<sr::Transform> ts{{sr::Transform::Kind::Translate, {1, 0, 0}, 0, {}},
                                  {sr::Transform::Kind::Rotate, {90, 0, 0}, 2, {}},
                                  {sr::Transform::Kind::Scale, {2, 2, 2}, 0, {}}};
    glm::dvec4 p = sr::compose(ts) * glm::dvec4(0, 0, 0, 1);
    EXPECT_EQ(glm::dvec3(p), glm::dvec3(0, 2, 0));
    EXPECT_EQ(sr::compose({}), glm::dmat4(1.0));
}

TEST(Transforms, NestedCallsComposeParentTimesChild) {
    // scene places b rotated; b places a translated: the translation happens first.
    sr::Scene s = srtest::scene_from_text(
        "define a V1 1 0 0; V2 1 1 0; V3 1 0 1; P white V1 V2 V3; defend;\n"
        "define b call a translate 1 0 0; defend;\n"
        "define scene call b rotate z 90; defend;\n");
    EXPECT_EQ(s.positions[0], glm::dvec3(0, 2, 0));  // child-first would give (1, 1, 0)
    EXPECT_EQ(s.positions[1], glm::dvec3(-1, 2, 0));
}

TEST(Transforms, NestedThreeLevels) {
    sr::Scene s = srtest::scene_from_text(
        "define a V1 1 0 0; V2 1 1 0; V3 1 0 1; P white V1 V2 V3; defend;\n"
        "define b call a scale 2; defend;\n"
        "define c call b translate 0 0 5; defend;\n"
        "define scene call c mirror z; defend;\n");
    EXPECT_EQ(s.positions[0], glm::dvec3(2, 0, -5));
}

// --- reflections keep the front outward ---

// A unit cube [0,1]^3, every face counter-clockwise seen from outside.
const char* const kCube =
    "define cube\n"
    "  V000 0 0 0; V100 1 0 0; V110 1 1 0; V010 0 1 0;\n"
    "  V001 0 0 1; V101 1 0 1; V111 1 1 1; V011 0 1 1;\n"
    "  P red V000 V010 V110 V100;\n"   // z = 0
    "  P red V001 V101 V111 V011;\n"   // z = 1
    "  P red V000 V100 V101 V001;\n"   // y = 0
    "  P red V010 V011 V111 V110;\n"   // y = 1
    "  P red V000 V001 V011 V010;\n"   // x = 0
    "  P red V100 V110 V111 V101;\n"   // x = 1
    "defend;\n";

// Every face normal of every copy is a unit vector that points away from its copy's centre.
void expect_outward(const sr::Scene& s) {
    for (const sr::Node& n : s.nodes) {
        if (n.polygon_count == 0) continue;
        glm::dvec3 centre(0.0);
        int count = 0;
        for (std::uint32_t i = 0; i < n.polygon_count; ++i) {
            const sr::Polygon& p = s.polygons[n.first_polygon + i];
            for (std::uint32_t c = 0; c < p.count; ++c, ++count) centre += s.corner_position(p, c);
        }
        centre /= count;
        for (std::uint32_t i = 0; i < n.polygon_count; ++i) {
            const sr::Polygon& p = s.polygons[n.first_polygon + i];
            glm::dvec3 mean(0.0);
            for (std::uint32_t c = 0; c < p.count; ++c) mean += s.corner_position(p, c) / double(p.count);
            EXPECT_NEAR(glm::length(p.normal), 1.0, 1e-12);
            EXPECT_GT(glm::dot(p.normal, mean - centre), 0.1) << "face " << i << " faces inward";
            EXPECT_NEAR(glm::dot(p.normal, mean), p.offset, 1e-9);
        }
    }
}

TEST(Transforms, CubeFacesOutward) {
    sr::Scene s = srtest::scene_from_text(kCube);
    expect_outward(s);
    EXPECT_EQ(s.polygons[5].normal, glm::dvec3(1, 0, 0));
}

TEST(Transforms, MirroredCubeStillFacesOutward) {
    for (const char* t : {"mirror x", "mirror y translate 5 0 0", "mirror z rotate x 30", "scale -1 1 1",
                          "scale -1 -1 -1", "scale -2 3 0.5 rotate y 30", "mirror x mirror y", "scale 1 -1 -1",
                          "rotate z 45 scale 2 2 -7 translate 1 2 3"}) {
        SCOPED_TRACE(t);
        sr::Scene s = srtest::scene_from_text(std::string(kCube) + "define scene call cube " + t + "; defend;\n");
        expect_outward(s);
    }
}

TEST(Transforms, MirrorReversesCornerOrder) {
    sr::Scene s = srtest::scene_from_text(std::string(kCube) + "define scene call cube mirror x; defend;\n");
    // The x = 1 face (V100 V110 V111 V101) now lies at x = -1, faces -x, corners reversed.
    const sr::Polygon& p = s.polygons[5];
    EXPECT_EQ(p.normal, glm::dvec3(-1, 0, 0));
    EXPECT_EQ(s.corner_position(p, 0), glm::dvec3(-1, 0, 1));  // V101
    EXPECT_EQ(s.corner_position(p, 3), glm::dvec3(-1, 0, 0));  // V100
}

TEST(Transforms, MirrorInsideMirrorCancels) {
    // Two reflections along the call chain are a rotation: corners keep their order.
    sr::Scene s = srtest::scene_from_text(std::string(kCube) + "define half call cube mirror x; defend;\n"
                                                                "define scene call half mirror y; defend;\n");
    expect_outward(s);
    const sr::Polygon& p = s.polygons[5];
    EXPECT_EQ(p.normal, glm::dvec3(-1, 0, 0));
    EXPECT_EQ(s.corner_position(p, 0), glm::dvec3(-1, 0, 0));  // V100, first as written
}

}  // namespace
