// The shared library of the generators: number formatting, the object writer, the shapes.
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "mesh_writer.h"
#include "shapes.h"
#include "sr/file/lexer.h"
#include "support/test_support.h"

using sr::tools::format_number;

TEST(ToolMeshWriter, NumbersRoundTrip) {
    EXPECT_EQ(format_number(0.0), "0");
    EXPECT_EQ(format_number(-0.0), "0");
    EXPECT_EQ(format_number(1.0), "1");
    EXPECT_EQ(format_number(0.1), "0.1");
    EXPECT_EQ(format_number(-2.5), "-2.5");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> mant(-1, 1);
    std::uniform_int_distribution<int> exp(-300, 300);
    for (int i = 0; i < 20000; ++i) {
        const double x = std::ldexp(mant(rng), exp(rng) / 4) * (i % 7 == 0 ? 1e-250 : 1);
        double back = 0;
        ASSERT_TRUE(sr::parse_decimal(format_number(x), back)) << format_number(x);  // the object files' reader
        ASSERT_EQ(back, x) << format_number(x);
    }
}

TEST(ToolMeshWriter, WritesOneDefineWithSharedVertices) {
    sr::tools::Mesh m;
    m.name = "tri";
    m.comments = {"a comment"};
    const std::uint32_t red = m.add_color("red");
    m.add_vertex("V1", {0, 0, 0});
    m.add_vertex("V2", {1.0 / 3.0, 0, 0});
    m.add_vertex("V3", {0, 1e-7, 0});
    m.add_vertex("V4", {0, 0, -1});
    m.faces.push_back({red, {0, 1, 2}});
    m.faces.push_back({red, {0, 2, 3}});
    std::ostringstream out;
    sr::tools::write_object(out, m);
    EXPECT_EQ(out.str(),
              "// a comment\n"
              "define tri\n"
              "  V1 0 0 0;\n"
              "  V2 0.3333333333333333 0 0;\n"
              "  V3 0 1e-07 0;\n"
              "  V4 0 0 -1;\n"
              "  P red V1 V2 V3;\n"
              "  P red V1 V3 V4;\n"
              "defend;\n");
    sr::Scene s = srtest::scene_from_text(out.str());
    ASSERT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.positions[1].x, 1.0 / 3.0);
    EXPECT_EQ(s.corners[0], s.corners[3]);  // V1 shared, not copied
}

TEST(ToolMeshWriter, GeneratorOutputIsTheMeshExactly) {
    // What the program writes reads back as the library's coordinates, bit for bit.
    const sr::tools::Mesh m = sr::tools::sphere(1.7, 7, 11, "white");
    srtest::RunResult r = srtest::run_program("sphere", "1.7 7 11");
    ASSERT_EQ(r.status, 0) << r.err;
    sr::Scene s = srtest::scene_from_text(r.out);
    ASSERT_EQ(s.positions.size(), m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i) EXPECT_EQ(s.positions[i], m.vertices[i].position) << i;
}

TEST(ToolMeshWriter, UnitCircleExactAndSymmetric) {
    for (long long n : {3, 4, 5, 8, 12, 24, 25, 96, 1000}) {
        for (long long k = 0; k < n; ++k) {
            const glm::dvec2 a = sr::tools::unit_circle(k, n), b = sr::tools::unit_circle(n - k, n);
            EXPECT_EQ(a.x, b.x) << k << "/" << n;  // reflection in the x axis
            EXPECT_EQ(a.y, -b.y) << k << "/" << n;
            EXPECT_NEAR(a.x, std::cos(2 * M_PI * k / n), 1e-15);
            EXPECT_NEAR(a.y, std::sin(2 * M_PI * k / n), 1e-15);
            if (4 * k % n == 0) {
                EXPECT_TRUE(a.x == 0 || a.y == 0) << k << "/" << n;
            }
        }
    }
    EXPECT_EQ(sr::tools::unit_circle(1, 4), glm::dvec2(0, 1));
    EXPECT_EQ(sr::tools::unit_circle(-1, 4), glm::dvec2(0, -1));
    EXPECT_EQ(sr::tools::unit_circle(1, 8).x, sr::tools::unit_circle(1, 8).y);
}

TEST(ToolMeshWriter, RevolveSkipsDegenerateSegments) {
    // Repeats and runs along the axis give no polygon; one ring between two axis points.
    const sr::tools::Mesh m = sr::tools::revolve({{0, 0}, {0, 1}, {0, 1}, {2, 1}, {2, 1}, {0, 2}}, {5, false, false, "red"});
    EXPECT_EQ(m.faces.size(), 10u);
    for (const sr::tools::Mesh::Face& f : m.faces) EXPECT_EQ(f.vertices.size(), 3u);
}
