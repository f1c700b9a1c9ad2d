// The donut, cylinder and sphere generators (docs/tools.md).
#include <cmath>
#include <filesystem>
#include <numbers>

#include "mesh_checks.h"
#include "shapes.h"

using toolstest::generate;
using toolstest::inward_count;

TEST(ToolDonut, DefaultsCountsWatertight) {
    toolstest::Generated g = generate("donut", "2 0.5");
    EXPECT_EQ(g.scene.polygons.size(), 24u * 12u);  // NU·NV quads
    EXPECT_EQ(toolstest::count_with(g.scene, 4), 24 * 12);
    EXPECT_EQ(g.scene.positions.size(), 24u * 12u);  // NU·NV shared vertices
    EXPECT_EQ(g.name, "donut");
    toolstest::expect_clean_solid(g.scene);
}

TEST(ToolDonut, OnTheTorusFacingOutward) {
    const double R = 1.5, r = 0.4;
    toolstest::Generated g = generate("donut", "1.5 0.4 7 5 red");
    EXPECT_EQ(g.scene.polygons.size(), 35u);
    for (const glm::dvec3& p : g.scene.positions)
        EXPECT_NEAR(std::hypot(std::hypot(p.x, p.z) - R, p.y), r, 1e-12);
    // Away from the nearest point of the tube's centre circle.
    EXPECT_EQ(inward_count(g.scene, [&](const glm::dvec3& c) {
                  return c - R * glm::normalize(glm::dvec3(c.x, 0, c.z));
              }),
              0);
    EXPECT_GT(toolstest::signed_volume(g.scene), 0);
    for (const sr::Polygon& p : g.scene.polygons) EXPECT_EQ(p.color, glm::vec3(1, 0, 0));
    toolstest::expect_watertight(g.scene);
}

TEST(ToolDonut, VolumeApproachesTheTorus) {
    toolstest::Generated g = generate("donut", "1 0.25 96 48");
    const double exact = 2 * std::numbers::pi * std::numbers::pi * 1 * 0.25 * 0.25;
    EXPECT_NEAR(toolstest::signed_volume(g.scene), exact, 0.01 * exact);
}

TEST(ToolDonut, NameAnywhere) {
    EXPECT_EQ(generate("donut", "--name ring 1 0.3").name, "ring");
    EXPECT_EQ(generate("donut", "1 --name ring 0.3 6 6").name, "ring");
    EXPECT_EQ(generate("donut", "1 0.3 6 6 blue --name ring").name, "ring");
}

TEST(ToolDonut, RefusesBadArguments) {
    for (const char* a : {"", "1", "1 0", "1 -0.5", "0 0.5", "1 1", "1 2", "x 0.3", "1 0.3 2 12", "1 0.3 24 2", "1 0.3 24",
                          "1 0.3 24.5 12", "1 0.3 24 12 puce", "1 0.3 24 12 red extra", "1 0.3 1e400 12",
                          "1 nan", "1e400 1", "1e151 1" /* beyond the renderers' 1e150 */, "1 0.3 10000 10000", "1 0.3 --name ''"})
        toolstest::expect_refused("donut", a);
}

TEST(ToolCylinder, CappedCountsWatertight) {
    toolstest::Generated g = generate("cylinder", "0.5 2");
    EXPECT_EQ(g.scene.polygons.size(), 24u + 2u);  // N sides + 2 caps
    EXPECT_EQ(toolstest::count_with(g.scene, 4), 24);
    EXPECT_EQ(toolstest::count_with(g.scene, 24), 2);
    EXPECT_EQ(g.scene.positions.size(), 48u);  // 2N, shared by sides and caps
    toolstest::expect_clean_solid(g.scene);
    EXPECT_EQ(inward_count(g.scene, [](const glm::dvec3& c) { return c - glm::dvec3(0, 1, 0); }), 0);
    const double exact = 24 * 0.5 * 0.5 * std::sin(2 * std::numbers::pi / 24) / 2 * 2;  // the prism's volume
    EXPECT_NEAR(toolstest::signed_volume(g.scene), exact, 1e-12);
}

TEST(ToolCylinder, GeometryAndCaps) {
    toolstest::Generated g = generate("cylinder", "1.25 3 8 '#336699'");
    for (const glm::dvec3& p : g.scene.positions) {
        EXPECT_NEAR(std::hypot(p.x, p.z), 1.25, 1e-12);
        EXPECT_TRUE(p.y == 0 || p.y == 3) << p.y;
    }
    int up = 0, down = 0;
    for (const sr::Polygon& p : g.scene.polygons) {
        if (p.count == 8 && p.normal.y > 0.999999) ++up;
        if (p.count == 8 && p.normal.y < -0.999999) ++down;
        EXPECT_EQ(p.color, glm::vec3(0x33, 0x66, 0x99) / 255.0f);
    }
    EXPECT_EQ(up, 1);
    EXPECT_EQ(down, 1);
}

TEST(ToolCylinder, OpenHasNoCaps) {
    for (const char* a : {"1 2 10 --open", "--open 1 2 10", "1 --open 2 10 red"}) {
        toolstest::Generated g = generate("cylinder", a);
        EXPECT_EQ(g.scene.polygons.size(), 10u) << a;
        EXPECT_EQ(toolstest::count_with(g.scene, 4), 10) << a;
        EXPECT_EQ(inward_count(g.scene, [](const glm::dvec3& c) { return glm::dvec3(c.x, 0, c.z); }), 0) << a;
    }
}

TEST(ToolCylinder, QuarterTurnsExact) {
    toolstest::Generated g = generate("cylinder", "0.3 1 12");
    // Vertex i is rotate-y(30·i°) of (r, 0, 0): i = 0, 3, 6, 9 are exact.
    EXPECT_EQ(g.scene.positions[0], glm::dvec3(0.3, 0, 0));
    EXPECT_EQ(g.scene.positions[3], glm::dvec3(0, 0, -0.3));
    EXPECT_EQ(g.scene.positions[6], glm::dvec3(-0.3, 0, 0));
    EXPECT_EQ(g.scene.positions[9], glm::dvec3(0, 0, 0.3));
}

TEST(ToolCylinder, NameAnywhere) {
    EXPECT_EQ(generate("cylinder", "--name post 1 2").name, "post");
    EXPECT_EQ(generate("cylinder", "1 2 --open --name post").name, "post");
    EXPECT_EQ(generate("cylinder", "1 --name post 2").name, "post");
}

TEST(ToolCylinder, RefusesBadArguments) {
    for (const char* a : {"", "1", "0 1", "1 0", "-1 1", "1 -1", "1 1 2", "1 1 3.5", "1 1 x", "1 1 24 puce",
                          "1 1 24 red extra", "1 1 --open=maybe", "nan 1", "1 inf", "1 1e151", "1 1 --name 'a b'"})
        toolstest::expect_refused("cylinder", a);
}

TEST(ToolSphere, DefaultsCountsTrianglesAtThePoles) {
    toolstest::Generated g = generate("sphere", "1");
    EXPECT_EQ(g.scene.polygons.size(), 12u * 24u);               // NLAT·NLON
    EXPECT_EQ(toolstest::count_with(g.scene, 3), 2 * 24);        // two polar fans
    EXPECT_EQ(toolstest::count_with(g.scene, 4), (12 - 2) * 24);  // quads between
    EXPECT_EQ(g.scene.positions.size(), 11u * 24u + 2u);         // (NLAT−1)·NLON + 2 poles
    EXPECT_EQ(g.name, "sphere");
    toolstest::expect_clean_solid(g.scene);
}

TEST(ToolSphere, OnTheSphereFacingOutward) {
    toolstest::Generated g = generate("sphere", "2.5 5 7 green");
    EXPECT_EQ(g.scene.polygons.size(), 35u);
    for (const glm::dvec3& p : g.scene.positions) EXPECT_NEAR(glm::length(p), 2.5, 1e-12);
    EXPECT_EQ(inward_count(g.scene, [](const glm::dvec3& c) { return c; }), 0);
    toolstest::expect_watertight(g.scene);
    int poles = 0;
    for (const glm::dvec3& p : g.scene.positions) poles += p == glm::dvec3(0, 2.5, 0) || p == glm::dvec3(0, -2.5, 0);
    EXPECT_EQ(poles, 2);  // one shared vertex per pole
}

TEST(ToolSphere, TwoBandsIsADoublePyramid) {
    toolstest::Generated g = generate("sphere", "1 2 4");
    EXPECT_EQ(g.scene.polygons.size(), 8u);
    EXPECT_EQ(toolstest::count_with(g.scene, 3), 8);
    EXPECT_NEAR(toolstest::signed_volume(g.scene), 4.0 / 3.0, 1e-12);  // octahedron of radius 1
    toolstest::expect_watertight(g.scene);
}

TEST(ToolSphere, MirrorSymmetric) {
    toolstest::Generated g = generate("sphere", "1 9 14");
    std::set<std::tuple<double, double, double>> at;
    for (const glm::dvec3& p : g.scene.positions) at.insert({p.x, p.y, p.z});
    for (const glm::dvec3& p : g.scene.positions) EXPECT_TRUE(at.count({p.x, p.y, -p.z})) << p.x << " " << p.z;
    const double exact = 4.0 / 3.0 * std::numbers::pi;
    toolstest::Generated fine = generate("sphere", "1 48 96");
    EXPECT_NEAR(toolstest::signed_volume(fine.scene), exact, 0.01 * exact);
}

TEST(ToolSphere, NameAnywhere) {
    EXPECT_EQ(generate("sphere", "--name ball 1").name, "ball");
    EXPECT_EQ(generate("sphere", "1 4 --name ball 6").name, "ball");
    EXPECT_EQ(generate("sphere", "1 4 6 red --name ball").name, "ball");
}

TEST(ToolSphere, RefusesBadArguments) {
    for (const char* a : {"", "0", "-1", "x", "1 1 24", "1 12 2", "1 0 24", "1 12.5 24", "1 12 24 puce",
                          "1 12 24 red extra", "1 12", "1e400", "1e151", "1 --name", "1 20000 20000"})
        toolstest::expect_refused("sphere", a);
}

TEST(ToolSphere, ASizeBeyondADoubleIsSaidSo) {
    const srtest::RunResult r = srtest::run_program("sphere", "1e400");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "sphere: error: r: '1e400' is beyond what a double holds\n");  // not "is not a number"
}

TEST(ToolSphere, AMisspeltColourGetsAHint) {
    const srtest::RunResult r = srtest::run_program("sphere", "1 12 24 redd");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "sphere: error: COLOR must be a colour name (white, black, red, ...) or #RRGGBB, found 'redd' "
                     "(did you mean 'red'?)\n");
}

// `-o -` is stdout, as for the scene converters: the same text, no file named '-'.
TEST(ToolSphere, DashOutputIsStdout) {
    const srtest::TempDir dir;
    const srtest::RunResult plain = srtest::run_program("sphere", "1 6 8");
    const srtest::RunResult dash = srtest::run_command(
        "cd " + srtest::shell_quote(dir.path()) + " && " + srtest::shell_quote(srtest::program_path("sphere")) + " 1 6 8 -o -");
    EXPECT_EQ(dash.status, 0) << dash.err;
    EXPECT_EQ(dash.out, plain.out);
    EXPECT_FALSE(std::filesystem::exists(dir.file("-")));
    // An empty name is not a way to say stdout (it wrote stdout).
    const srtest::RunResult empty = srtest::run_program("sphere", "1 6 8 -o ''");
    EXPECT_EQ(empty.status, 2);
    EXPECT_TRUE(empty.out.empty());
    EXPECT_EQ(empty.err, "sphere: error: -o needs a file name ('-' for stdout) (see sphere --help)\n");
}

TEST(ToolSphere, HelpAndVersion) {
    for (const char* tool : {"donut", "cylinder", "sphere"}) {
        srtest::RunResult r = srtest::run_program(tool, "--help");
        EXPECT_EQ(r.status, 0) << tool;
        EXPECT_NE(r.out.find("--name"), std::string::npos) << tool;
        EXPECT_EQ(srtest::run_program(tool, "--version").status, 0) << tool;
    }
}
