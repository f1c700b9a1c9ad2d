// The lathe generator: surfaces of revolution from a profile file (docs/tools.md).
#include <cmath>
#include <numbers>

#include "mesh_checks.h"

using toolstest::generate;
using toolstest::inward_count;

namespace {

// A thick-walled cup, listed counter-clockwise in the (r, y) half plane: along the base
// outward, up the outer wall, over the rim, down the inner wall, in to the axis.
const char* const cup = R"(// a cup
0   0      // on the axis: one shared vertex
1   0
1   1.5
0.9 1.5
0.9 0.1
0   0.1
)";

// Volume of the solid of revolution of a closed polygon in the (r, y) half plane turned
// through N steps: the sum over its edges of the N-sided prismatoid wedges.
double cup_volume(int n) {
    // Outer prism minus inner prism (N-gon areas N/2 r² sin(2π/N)).
    const double k = n / 2.0 * std::sin(2 * std::numbers::pi / n);
    return k * (1.0 * 1.0 * 1.5 - 0.9 * 0.9 * 1.4);
}

}  // namespace

TEST(ToolLathe, CupFromFileCountsAndWatertight) {
    srtest::TempDir dir;
    const std::string path = dir.write("cup.txt", cup);
    toolstest::Generated g = generate("lathe", srtest::shell_quote(path) + " 16");
    // 5 segments, none along the axis: 5·N facets; 2·N of them triangles at the two axis points.
    EXPECT_EQ(g.scene.polygons.size(), 5u * 16u);
    EXPECT_EQ(toolstest::count_with(g.scene, 3), 2 * 16);
    EXPECT_EQ(toolstest::count_with(g.scene, 4), 3 * 16);
    EXPECT_EQ(g.scene.positions.size(), 4u * 16u + 2u);  // 4 rings + 2 axis vertices
    int on_axis = 0;
    for (const glm::dvec3& p : g.scene.positions) on_axis += p.x == 0 && p.z == 0;
    EXPECT_EQ(on_axis, 2);
    EXPECT_EQ(g.name, "lathe");
    toolstest::expect_clean_solid(g.scene);
}

TEST(ToolLathe, CounterClockwiseProfileFacesOutOfTheMaterial) {
    toolstest::Generated g = generate("lathe", "- 32", cup);
    EXPECT_NEAR(toolstest::signed_volume(g.scene), cup_volume(32), 1e-9);
    // Outer wall faces away from the axis, inner wall toward it, base down, inner floor up.
    for (const sr::Polygon& p : g.scene.polygons) {
        glm::dvec3 c = toolstest::centroid(g.scene, p);
        double rad = std::hypot(c.x, c.z);
        glm::dvec3 radial = glm::dvec3(c.x, 0, c.z) / rad;
        if (std::abs(p.normal.y) < 1e-9) {
            if (rad > 0.95) EXPECT_GT(glm::dot(p.normal, radial), 0.99);
            else EXPECT_LT(glm::dot(p.normal, radial), -0.99);
        } else if (c.y == 0) {
            EXPECT_NEAR(p.normal.y, -1, 1e-12);
        } else if (c.y > 0.05 && c.y < 0.15) {
            EXPECT_NEAR(p.normal.y, 1, 1e-12);  // the inside floor
        } else {
            EXPECT_NEAR(p.normal.y, 1, 1e-12) << c.y;  // the rim
        }
    }
}

TEST(ToolLathe, ReversedProfileFacesInward) {
    // Listing the same outline the other way turns every polygon around: the order decides.
    toolstest::Generated g = generate("lathe", "- 16", "0 0.1\n0.9 0.1\n0.9 1.5\n1 1.5\n1 0\n0 0\n");
    EXPECT_NEAR(toolstest::signed_volume(g.scene), -cup_volume(16), 1e-9);
}

TEST(ToolLathe, ClosedAddsCapsAndMatchesCylinder) {
    toolstest::Generated tube = generate("lathe", "- 12", "0.5 0\n0.5 2\n");
    EXPECT_EQ(tube.scene.polygons.size(), 12u);
    toolstest::Generated g = generate("lathe", "- 12 --closed", "0.5 0\n0.5 2\n");
    EXPECT_EQ(g.scene.polygons.size(), 14u);
    toolstest::expect_watertight(g.scene);
    toolstest::Generated cyl = generate("cylinder", "0.5 2 12");
    EXPECT_EQ(g.scene.positions, cyl.scene.positions);  // the very same object
    EXPECT_EQ(g.scene.corners, cyl.scene.corners);
    EXPECT_GT(toolstest::signed_volume(g.scene), 0);
    // A vase: open profile, --closed caps only the end that is off the axis.
    toolstest::Generated vase = generate("lathe", "- 10 --closed", "0 0\n1 0\n1.2 1\n0.8 2\n");
    EXPECT_EQ(vase.scene.polygons.size(), 3u * 10u + 1u);
    toolstest::expect_watertight(vase.scene);
    EXPECT_GT(toolstest::signed_volume(vase.scene), 0);
}

TEST(ToolLathe, LoopMakesARing) {
    // A square tube cross-section, counter-clockwise: a closed square ring.
    toolstest::Generated g = generate("lathe", "- 8 --loop", "1 -0.25\n1.5 -0.25\n1.5 0.25\n1 0.25\n");
    EXPECT_EQ(g.scene.polygons.size(), 4u * 8u);
    EXPECT_EQ(g.scene.positions.size(), 4u * 8u);
    toolstest::expect_watertight(g.scene);
    const double k = 8 / 2.0 * std::sin(2 * std::numbers::pi / 8);
    EXPECT_NEAR(toolstest::signed_volume(g.scene), k * (1.5 * 1.5 - 1) * 0.5, 1e-12);
}

TEST(ToolLathe, AxisSegmentsRepeatsAndTouchingPoints) {
    // Two cones tip to tip on the axis, a repeated point, and a run along the axis.
    toolstest::Generated g = generate("lathe", "- 6", "0 -1\n0 -0.5\n1 0\n1 0\n0 0.5\n1 1\n0 1.5\n");
    // Segments: axis-axis (none), (0,-.5)-(1,0), repeat dropped, (1,0)-(0,.5), (0,.5)-(1,1), (1,1)-(0,1.5).
    EXPECT_EQ(g.scene.polygons.size(), 4u * 6u);
    EXPECT_EQ(toolstest::count_with(g.scene, 3), 24);
    toolstest::expect_no_degenerate(g.scene);
    toolstest::expect_distinct_positions(g.scene);
    toolstest::expect_watertight(g.scene);  // the run along the axis adds no edge
    // Two convex double cones, centred at y = 0 and y = 1: every facet faces away from its centre.
    EXPECT_EQ(inward_count(g.scene, [](const glm::dvec3& c) { return c - glm::dvec3(0, c.y < 0.5 ? 0 : 1, 0); }), 0);
}

TEST(ToolLathe, ColourNameAndStdinComments) {
    toolstest::Generated g = generate("lathe", "--name goblet - 5 '#C0FFEE'", "// c\n\n 0 0 // axis\r\n1 1\r\n");
    EXPECT_EQ(g.name, "goblet");
    EXPECT_EQ(g.scene.polygons.size(), 5u);
    for (const sr::Polygon& p : g.scene.polygons) EXPECT_EQ(p.color, glm::vec3(0xC0, 0xFF, 0xEE) / 255.0f);
    EXPECT_EQ(generate("lathe", "- --name goblet", "0 0\n1 1\n").name, "goblet");
    EXPECT_EQ(generate("lathe", "- 5 red --name goblet", "0 0\n1 1\n").name, "goblet");
}

TEST(ToolLathe, RefusesBadArguments) {
    const std::string ok = "0 0\n1 1\n";
    for (const char* a : {"", "- 2", "- x", "- 24 puce", "- 24 red extra", "- --closed --loop", "- 24 --name 3d"})
        toolstest::expect_refused("lathe", a, ok);
    toolstest::expect_refused("lathe", "-", "0 0\n0 1\n");  // sweeps nothing
}

TEST(ToolLathe, RefusesBadProfilesWithTheirPlace) {
    srtest::TempDir dir;
    struct Case {
        const char* text;
        const char* where;
    };
    for (const Case& c : {Case{"", "p.txt:1:1: error:"}, Case{"1 0\n", "p.txt:1:1: error:"},
                          Case{"1 0\n1 0\n", "p.txt:1:1: error:"}, Case{"0 0\n-1 1\n", "p.txt:2:1: error:"},
                          Case{"0 0\n1\n", "p.txt:2:2: error:"}, Case{"0 0\n1 1 1\n", "p.txt:2:5: error:"},
                          Case{"0 0\n1 x\n", "p.txt:2:3: error:"}, Case{"0 0\n1 nan\n", "p.txt:2:3: error:"},
                          Case{"0 0;\n1 1\n", "p.txt:1:4: error:"}}) {
        const std::string path = dir.write("p.txt", c.text);
        srtest::RunResult r = srtest::run_program("lathe", srtest::shell_quote(path));
        EXPECT_EQ(r.status, 2) << c.text;
        EXPECT_EQ(r.out, "") << c.text;
        EXPECT_EQ(r.err.rfind(path.substr(0, path.size() - 5) + c.where, 0), 0u) << c.text << " -> " << r.err;
    }
    srtest::RunResult r = srtest::run_program("lathe", srtest::shell_quote(dir.file("missing.txt")));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("missing.txt:1:1: error:"), std::string::npos);
}
