// The check generator: a checkerboard floor (docs/tools.md).
#include <cmath>

#include "mesh_checks.h"

using toolstest::generate;

namespace {

const glm::vec3 white(1.0f), black(0.0f);

// The polygon whose centroid is nearest (x, z).
const sr::Polygon& square_at(const sr::Scene& s, double x, double z) {
    const sr::Polygon* best = &s.polygons.front();
    double best_d = 1e300;
    for (const sr::Polygon& p : s.polygons) {
        glm::dvec3 c = toolstest::centroid(s, p);
        double d = std::hypot(c.x - x, c.z - z);
        if (d < best_d) best_d = d, best = &p;
    }
    return *best;
}

}  // namespace

TEST(ToolCheck, CountsAndSharedVertices) {
    toolstest::Generated g = generate("check", "5 3");
    EXPECT_EQ(g.scene.polygons.size(), 15u);                // NX·NZ
    EXPECT_EQ(g.scene.positions.size(), 6u * 4u);           // (NX+1)(NZ+1)
    EXPECT_EQ(toolstest::count_with(g.scene, 4), 15);
    toolstest::expect_no_degenerate(g.scene);
    toolstest::expect_distinct_positions(g.scene);
    EXPECT_EQ(g.name, "check");
}

TEST(ToolCheck, FacesUpInThePlaneYZeroCentred) {
    toolstest::Generated g = generate("check", "4 6 0.5");
    for (const sr::Polygon& p : g.scene.polygons) {
        EXPECT_NEAR(p.normal.y, 1.0, 1e-12);  // front side +y (counter-clockwise from above)
        EXPECT_NEAR(std::abs(glm::dot(p.normal, toolstest::centroid(g.scene, p))), 0.0, 1e-12);
    }
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::dvec3& v : g.scene.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
    EXPECT_EQ(lo, glm::dvec3(-1.0, 0.0, -1.5));  // NX·SIZE = 2 wide, NZ·SIZE = 3 deep, centred
    EXPECT_EQ(hi, glm::dvec3(1.0, 0.0, 1.5));
    // Interior edges are shared by two squares running opposite ways.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const sr::Polygon& p : g.scene.polygons)
        for (std::uint32_t i = 0; i < p.count; ++i)
            ++directed[{g.scene.corners[p.first + i], g.scene.corners[p.first + (i + 1) % p.count]}];
    int shared = 0;
    for (const auto& [e, n] : directed) {
        EXPECT_EQ(n, 1);
        shared += directed.count({e.second, e.first});
    }
    EXPECT_EQ(shared, 2 * (3 * 6 + 4 * 5));  // (NX−1)·NZ + NX·(NZ−1) interior edges, both ways
}

TEST(ToolCheck, SmallestCornerWhiteThenAlternating) {
    toolstest::Generated g = generate("check", "3 4 2");
    // Squares of side 2 centred: x centres −2, 0, 2; z centres −3, −1, 1, 3.
    EXPECT_EQ(square_at(g.scene, -2, -3).color, white);
    EXPECT_EQ(square_at(g.scene, 0, -3).color, black);
    EXPECT_EQ(square_at(g.scene, -2, -1).color, black);
    EXPECT_EQ(square_at(g.scene, 0, -1).color, white);
    EXPECT_EQ(square_at(g.scene, 2, 3).color, black);  // i + k = 2 + 3 odd
    int whites = 0;
    for (const sr::Polygon& p : g.scene.polygons) whites += p.color == white;
    EXPECT_EQ(whites, 6);
}

TEST(ToolCheck, Colours) {
    toolstest::Generated g = generate("check", "2 2 1 red '#00FF80'");
    EXPECT_EQ(square_at(g.scene, -0.5, -0.5).color, glm::vec3(1, 0, 0));
    EXPECT_EQ(square_at(g.scene, 0.5, -0.5).color, glm::vec3(0, 1, 128 / 255.0f));
}

TEST(ToolCheck, NameAnywhere) {
    EXPECT_EQ(generate("check", "--name floor 2 2").name, "floor");
    EXPECT_EQ(generate("check", "2 --name floor 2").name, "floor");
    EXPECT_EQ(generate("check", "2 2 1 red blue --name floor").name, "floor");
    EXPECT_EQ(generate("check", "2 2 --name=floor").name, "floor");
}

TEST(ToolCheck, RefusesBadArguments) {
    for (const char* a : {"", "3", "0 2", "2 0", "-1 2", "1.5 2", "a 2", "2 2 0", "2 2 -1", "2 2 nan", "2 2 inf",
                          "2 2 1e400", "2 2 1e151" /* beyond the renderers' 1e150 */, "2 2 x", "2 2 1 red", "2 2 1 red puce", "2 2 1 puce red",
                          "2 2 1 red blue extra", "2 2 --bogus", "2 2 --name", "2 2 --name 1abc",
                          "2 2 --name 'a;b'", "100000 100000", "99999999999 2"})
        toolstest::expect_refused("check", a);
}

TEST(ToolCheck, Help) {
    srtest::RunResult r = srtest::run_program("check", "--help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("NX"), std::string::npos);
    EXPECT_NE(r.out.find("--name"), std::string::npos);
}
