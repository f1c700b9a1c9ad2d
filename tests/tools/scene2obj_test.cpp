// scene2obj: a scene flattened into one OBJ mesh, read back by our own OBJ reader — the
// flattened vertices to the bit, each polygon fanned into triangles facing its way, a unit
// normal per vertex; bad input is a located error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <glm/geometric.hpp>

#include "sr/file/input.h"
#include "sr/file/mesh_import.h"
#include "sr/geometry/flatten.h"
#include "support/test_support.h"

namespace {

// A quad and a triangle sharing an edge, placed twice: moved, and mirrored and turned.
const char* const kScene =
    "define piece\n"
    "  V1 0 0 0; V2 1 0 0; V3 1 1 0; V4 0 1 0; V5 0.5 1.7 0.3;\n"
    "  P #FF0000 V1 V2 V3 V4;\n"
    "  P #00FF00 V4 V3 V5;\n"
    "defend;\n"
    "define scene\n"
    "  call piece translate 0.25 0 -1;\n"
    "  call piece mirror x rotate y 30 scale 1 2 1;\n"
    "defend;\n";

TEST(ToolSceneToObj, TheFlattenedSceneAsTriangles) {
    srtest::TempDir dir;
    const std::string scene = dir.write("scene.obj", kScene), user = dir.write("user.txt", "eye 0 0 5\nlook 0 0 0\n");
    const std::string out = dir.file("mesh.obj");
    const srtest::RunResult r = srtest::run_program("scene2obj", scene + " " + user + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const sr::InputFile in = sr::read_text_input(out, sr::Limits{}.max_file_bytes);
    const sr::MeshData mesh = sr::read_obj(in, sr::Limits{}.max_file_bytes);
    const sr::Scene flat = sr::flatten(srtest::placed_from_text(kScene));
    EXPECT_TRUE(std::equal(mesh.positions.begin(), mesh.positions.end(), flat.positions.begin(), flat.positions.end()));  // 17 significant digits read back to the same doubles
    std::size_t triangle = 0;
    for (const sr::Polygon& p : flat.polygons) {
        for (std::uint32_t c = 1; c + 1 < p.count; ++c, ++triangle) {
            ASSERT_LT(triangle, mesh.polygon_count());
            ASSERT_EQ(mesh.starts[triangle + 1] - mesh.starts[triangle], 3u);
            const std::uint32_t* t = mesh.corners.data() + mesh.starts[triangle];
            EXPECT_EQ(t[0], flat.corners[p.first]);
            EXPECT_EQ(t[1], flat.corners[p.first + c]);
            EXPECT_EQ(t[2], flat.corners[p.first + c + 1]);
            const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
            EXPECT_GT(glm::dot(n, p.normal), 0) << "triangle " << triangle << " faces the other way";
        }
    }
    EXPECT_EQ(triangle, mesh.polygon_count());
    EXPECT_EQ(triangle, 6u);  // (2 + 1) per copy
    // One unit normal per vertex.
    std::size_t normals = 0;
    const std::string text(in.bytes);
    for (std::size_t at = text.find("\nvn "); at != std::string::npos; at = text.find("\nvn ", at + 1)) {
        double x, y, z;
        ASSERT_EQ(std::sscanf(text.c_str() + at + 4, "%lf %lf %lf", &x, &y, &z), 3);
        EXPECT_NEAR(glm::length(glm::dvec3(x, y, z)), 1.0, 1e-12);
        ++normals;
    }
    EXPECT_EQ(normals, flat.positions.size());
}

TEST(ToolSceneToObj, BadInputIsALocatedErrorAndWritesNothing) {
    srtest::TempDir dir;
    const std::string scene = dir.write("scene.obj", "define a\n  V1 0 0 0;\n  P #FFFFFF V1 V2 V3;\ndefend;\n");
    const std::string user = dir.write("user.txt", "eye 0 0 5\nlook 0 0 0\n");
    const srtest::RunResult r = srtest::run_program("scene2obj", scene + " " + user + " -o " + dir.file("mesh.obj"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind(scene + ":3:", 0), 0u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("mesh.obj")));
}

}  // namespace
