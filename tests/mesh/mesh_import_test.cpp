// Meshes from other tools: recognised by content, rendered as one object, converted by
// `import`. Uses the Wuson model that Debian's assimp-testmodels ships as OBJ, PLY and STL.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "sr/raca/raycast.h"
#include "sr/app/image_compare.h"
#include "sr/app/load.h"
#include "sr/file/read_objects.h"
#include "sr/file/input.h"
#include "sr/file/mesh_import.h"
#include "sr/softgra/scanline.h"
#include "support/input_errors.h"
#include "support/test_support.h"

namespace {

const double kSame = 0.5 / 255;  // below half an 8-bit step: the same PNG
const std::string kModels = "/usr/share/assimp/models";
const std::string kUser = "eye 0.3 0.9 -2.2\nlook 0 0.3 0\nsize 96 72\nlight 2 3 -4 0.9\nlight -3 1 -1 0.3\n";

/// Polygon k's vertex indices, as a vector to compare.
std::vector<std::uint32_t> indices(const sr::Definition& d, std::size_t k) {
    const std::span<const std::uint32_t> v = d.vertices(k);
    return {v.begin(), v.end()};
}

#define REQUIRE_MESHES()                                                                          \
    if (!sr::mesh_import_available() || !std::filesystem::exists(kModels + "/PLY/Wuson.ply"))    \
    GTEST_SKIP() << "built without Assimp, or assimp-testmodels not installed"

sr::Image render_raca(const std::string& path, const std::string& user) {
    sr::SceneInput in = sr::load_scene(path, user, sr::Limits{});
    sr::raca::Options o;
    o.aa = sr::raca::Antialias::None;
    return sr::raca::render(in.scene, in.user, in.user.width, in.user.height, o);
}

sr::Image render_softgra(const std::string& path, const std::string& user) {
    sr::SceneInput in = sr::load_scene(path, user, sr::Limits{});
    sr::softgra::Options o;
    o.supersample = 1;
    return sr::softgra::render(in.scene, in.user, in.user.width, in.user.height, o);
}

std::size_t lit_pixels(const sr::Image& img) {
    std::size_t n = 0;
    for (const glm::vec3& p : img.pixels) n += p != glm::vec3(0.0f);
    return n;
}

TEST(MeshImport, WusonReadsTheSameFromObjPlyAndStl) {
    REQUIRE_MESHES();
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    const sr::Image obj = render_raca(kModels + "/OBJ/WusonOBJ.obj", user);
    ASSERT_GT(lit_pixels(obj), 500u) << "the model should cover a good part of the image";
    for (const char* other : {"/PLY/Wuson.ply", "/STL/Wuson.stl"}) {
        const sr::Image img = render_raca(kModels + other, user);
        // The formats store the same triangles, but STL lists some corners from another
        // starting vertex, which changes the last bits of a plane: the same 8-bit image.
        EXPECT_LT(sr::compare_images(obj, img).max_error, kSame) << other;
        const sr::Image sg = render_softgra(kModels + other, user);
        EXPECT_LT(sr::compare_images(render_softgra(kModels + "/OBJ/WusonOBJ.obj", user), sg).max_error, kSame) << other;
    }
}

TEST(MeshImport, StlVerticesAreSharedSoGouraudIsSmooth) {
    REQUIRE_MESHES();
    // STL stores three unshared corners per triangle; merging by position must make a
    // closed surface: on Wuson every vertex is used by several triangles.
    sr::ObjectLibrary lib = sr::read_objects(kModels + "/STL/Wuson.stl", sr::Limits{});
    const sr::Definition& d = lib.definitions().at(0);
    EXPECT_LT(d.positions.size() * 3, d.polygon_count() * 3);  // far fewer vertices than corners
    EXPECT_LT(d.positions.size(), d.polygon_count());
    EXPECT_EQ(d.name, "Wuson");
}

TEST(MeshImport, ImportToolOutputRendersLikeTheMesh) {
    REQUIRE_MESHES();
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    for (const char* mesh : {"/OBJ/WusonOBJ.obj", "/PLY/Wuson.ply", "/STL/Wuson.stl"}) {
        srtest::RunResult r = srtest::run_program("import", kModels + mesh + " --name wuson");
        ASSERT_EQ(r.status, 0) << r.err;
        ASSERT_NE(r.out.find("define wuson"), std::string::npos);
        const std::string converted = dir.write("wuson.obj", r.out);
        EXPECT_EQ(sr::compare_images(render_raca(converted, user), render_raca(kModels + mesh, user)).max_error, 0.0)
            << mesh;
        // The converted object can be called and placed like any other.
        const std::string placed =
            dir.write("placed.obj", "include \"wuson.obj\";\ndefine scene\n  call wuson translate 0 0 0;\ndefend;\n");
        EXPECT_EQ(sr::compare_images(render_raca(placed, user), render_raca(kModels + mesh, user)).max_error, 0.0);
    }
}

TEST(MeshImport, FileThatIsNeitherNamesTheFormatsTried) {
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    const std::string junk = dir.write("junk.obj", "hello world, this is no scene\n");
    srtest::RunResult r = srtest::run_program("softgra", junk + " " + user + " -o " + dir.file("out.png"));
    EXPECT_EQ(r.status, 2);
    const std::string first = r.err.substr(0, r.err.find('\n'));
    EXPECT_EQ(first.rfind(junk + ":1:1: error: ", 0), 0u) << first;
    if (sr::mesh_import_available()) {
        EXPECT_NE(first.find("Wavefront OBJ, PLY, STL"), std::string::npos) << first;
        EXPECT_NE(first.find("found 'hello'"), std::string::npos) << first;
    }
    EXPECT_FALSE(srtest::file_exists(dir.file("out.png")));
}

TEST(MeshImport, MalformedMeshesAreErrorsNotCrashes) {
    REQUIRE_MESHES();
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    // A PLY header that promises more than the file holds, and an STL cut short.
    const std::string ply = dir.write("cut.ply",
                                      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                      "end_header\n0 0 0\n1 0\n");
    const std::string stl = dir.write("cut.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n");
    for (const std::string& f : {ply, stl}) {
        srtest::RunResult r = srtest::run_program("raca", f + " " + user + " -o " + dir.file("o.png"));
        EXPECT_EQ(r.status, 2) << f << ": " << r.err;
        EXPECT_EQ(r.err.rfind(f + ":1:1: error: ", 0), 0u) << r.err;
        EXPECT_FALSE(srtest::file_exists(dir.file("o.png")));
    }
}

TEST(MeshImport, ImportRefusesBadNames) {
    REQUIRE_MESHES();
    srtest::RunResult r = srtest::run_program("import", kModels + "/PLY/Wuson.ply --name 9lives");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
}

// --- Wavefront OBJ, read by our own reader (with or without Assimp) ---

std::string obj_error(const std::string& text) {
    srtest::TempDir dir;
    const std::string path = dir.write("m.obj", text);
    const std::string headline = srtest::object_input_error(path);
    return headline.rfind(path, 0) == 0 ? headline.substr(path.size()) : headline;
}

TEST(ObjReader, FacesIndicesAndMaterials) {
    srtest::TempDir dir;
    dir.write("m.mtl", "newmtl red\nKd 1 0 0\nnewmtl half blue\nKd 0 0 0.5\n");
    const std::string path = dir.write("m.obj",
                                       "# a quad and a triangle\nmtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                       "vn 0 0 1\nusemtl red\nf 1/1/1 2/2/1 3//1 4\nusemtl half blue\nf -4 -2 -1\n"
                                       "l 1 2\nusemtl none\nf 1 3 4\n");
    const sr::ObjectLibrary lib = sr::read_objects(path, sr::Limits{});
    ASSERT_EQ(lib.definitions().size(), 1u);
    const sr::Definition& d = lib.definitions()[0];
    EXPECT_EQ(d.name, "m");
    EXPECT_EQ(d.positions.size(), 4u);
    ASSERT_EQ(d.polygon_count(), 3u);  // the line is no polygon
    EXPECT_EQ(indices(d, 0), (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(indices(d, 1), (std::vector<std::uint32_t>{0, 2, 3}));
    EXPECT_EQ(d.colors[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(d.colors[1], glm::vec3(0, 0, 0.5f));  // a material name may hold blanks
    EXPECT_EQ(d.colors[2], glm::vec3(1, 1, 1));     // an unknown material: white
    EXPECT_EQ(d.positions[2], glm::dvec3(1, 1, 0));
}

// The library takes a mesh whole, by index (no vertex names stored or looked up); what it
// stores is what the statement-by-statement path stores, repeats dropped the same way.
TEST(ObjReader, AMeshTakenWholeIsStoredAsItsStatementsWouldBe) {
    srtest::TempDir dir;
    const std::string path = dir.write("m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 0\n"
                                                "f 1 2 2 3 1\nf 4 3 5\nf 1 1 2 3 4 4 1\n");
    const sr::InputFile in = sr::read_text_input(path, sr::Limits{}.max_file_bytes);
    const sr::MeshData mesh = sr::read_mesh(in, sr::Limits{}.max_file_bytes);
    sr::ObjectLibrary whole, by_statement;
    whole.mesh("m", mesh, sr::FileLoc{path, 1, 1});
    by_statement.ObjectBuilder::mesh("m", mesh, sr::FileLoc{path, 1, 1});  // define, vertex, polygon, defend
    const sr::Definition& a = whole.definitions().at(0);
    const sr::Definition& b = by_statement.definitions().at(0);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.corners, b.corners);
    EXPECT_EQ(a.starts, b.starts);
    EXPECT_EQ(a.colors, b.colors);
    EXPECT_EQ(indices(a, 0), (std::vector<std::uint32_t>{0, 1, 2}));  // 2 repeated, 1 closing the loop
    EXPECT_EQ(indices(a, 2), (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(a.total_polygons, b.total_polygons);
    EXPECT_EQ(a.total_corners, b.total_corners);
    EXPECT_TRUE(a.vertex_names.empty());
    for (std::uint32_t v = 0; v < 5; ++v) EXPECT_EQ(a.vertex_name(v), b.vertex_name(v));
    EXPECT_EQ(a.vertex_name(4), "V5");
}

// Numbers that are not finite, and indices that name no vertex, are errors at their line
// and column (they used to be dropped in silence, or written as `nan` by import).
TEST(ObjReader, BadNumbersAndIndicesAreLocated) {
    EXPECT_EQ(obj_error("v 0 0 0\nv nan 0 0\n"), ":2:3: error: a coordinate 'nan' is not a finite number");
    EXPECT_EQ(obj_error("v 0 0 0\nv 1 -inf 0\n"), ":2:5: error: a coordinate '-inf' is not a finite number");
    EXPECT_EQ(obj_error("v 1e400 0 0\n"), ":1:3: error: a coordinate '1e400' is not a finite number");
    EXPECT_EQ(obj_error("v 0 0\n"), ":1:6: error: expected a coordinate, found the end of the line");
    EXPECT_EQ(obj_error("v 0 0 x\n"), ":1:7: error: expected a coordinate, found 'x'");
    EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
              ":4:7: error: vertex index 4 names no vertex (3 defined so far)");
    EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"),
              ":4:7: error: vertex index 0 names no vertex (3 defined so far)");
    EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 a\n"), ":4:7: error: expected a vertex index, found 'a'");
    EXPECT_EQ(obj_error("v 0 0 0\n"), ":1:1: error: mesh has no faces of 3 or more vertices");
    // 1e39 is beyond single precision but an ordinary double: read as it is.
    EXPECT_EQ(obj_error("v 1e39 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n"), "no error");
}

TEST(ObjReader, ImportWritesNoNaN) {
    srtest::TempDir dir;
    const std::string path = dir.write("m.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const srtest::RunResult r = srtest::run_program("import", path);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), path + ":1:3: error: a coordinate 'nan' is not a finite number");
}

TEST(ObjReader, ImportOfAnObjectFileSaysItNeedsNone) {
    srtest::TempDir dir;
    const std::string path = dir.write("s.obj", "define s V1 0 0 0; V2 1 0 0; V3 0 1 0; P red V1 V2 V3; defend;\n");
    const srtest::RunResult r = srtest::run_program("import", path);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
              path + ":1:1: error: already an object file of the paper's format (it starts with 'define'): it needs no import");
}

// Nothing to read, or bytes no reader takes from a pipe: said in the input's own name
// (an empty file was "OBJ-file is too small"; /dev/null and a pipe were named "stdin").
TEST(MeshImport, AnEmptyOrUnreadableInputIsSaidPlainly) {
    srtest::TempDir dir;
    const std::string empty = dir.write("m.stl", "");
    srtest::RunResult r = srtest::run_program("import", empty);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), empty + ":1:1: error: empty file: no mesh in it");
    // Through a pipe (run_program's stdin is a file: Assimp is then given its name).
    r = srtest::run_command("printf 'garbage that no reader takes\\n' | " + srtest::program_path("import") + " -");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.find("\"stdin\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'<stdin>'"), std::string::npos) << r.err;
}

// A binary STL with a NaN coordinate: an error naming the face (it used to render, the
// triangle dropped in silence).
TEST(MeshImport, BinaryStlReadsAsAssimpReadsIt) {
    // Our binary STL reader against Assimp's STL reader and the importer's merge by
    // position, on every binary STL Debian's test models have: the same vertices in the
    // same order, the same corners, the same (white) colours.
    REQUIRE_MESHES();
    int binary = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kModels + "/STL")) {
        const sr::InputFile in = sr::read_input(entry.path().string(), sr::Limits{}.max_file_bytes,
                                                [](std::string_view, bool) { return sr::Reading{sr::Content::Binary}; });
        if (!sr::looks_like_binary_stl(in.bytes)) continue;
        ++binary;
        const sr::MeshData ours = sr::read_binary_stl(in), theirs = sr::read_with_assimp(in);
        const std::string name = entry.path().filename().string();
        ASSERT_EQ(ours.positions.size(), theirs.positions.size()) << name;
        EXPECT_TRUE(std::equal(ours.positions.begin(), ours.positions.end(), theirs.positions.begin())) << name;
        EXPECT_TRUE(std::equal(ours.corners.begin(), ours.corners.end(), theirs.corners.begin(), theirs.corners.end()))
            << name;
        EXPECT_TRUE(std::equal(ours.starts.begin(), ours.starts.end(), theirs.starts.begin(), theirs.starts.end())) << name;
        EXPECT_TRUE(std::equal(ours.colors.begin(), ours.colors.end(), theirs.colors.begin(), theirs.colors.end())) << name;
    }
    EXPECT_GE(binary, 3);  // Wuson, Spider_binary, 3DSMaxExport at least
}

/// A binary STL of the given triangles (9 floats each; the normals left zero).
std::string binary_stl(const std::vector<std::array<float, 9>>& triangles) {
    std::string stl(80, ' ');
    const std::uint32_t count = static_cast<std::uint32_t>(triangles.size());
    stl.append(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : triangles) {
        stl.append(12, '\0');
        stl.append(reinterpret_cast<const char*>(t.data()), 36);
        stl.append(2, '\0');
    }
    return stl;
}

TEST(MeshImport, BinaryStlCornersAtOnePositionAreOneVertex) {
    // Read without Assimp: two triangles sharing an edge, one corner written as -0 in one
    // and as 0 in the other (one vertex, with the bits it first appeared with), in the
    // order the corners first appear; and a file one byte short is no binary STL.
    const float z = -0.0f;
    const std::string stl = binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, z, 1, 0}});
    ASSERT_TRUE(sr::looks_like_binary_stl(stl));
    EXPECT_FALSE(sr::looks_like_binary_stl(std::string_view(stl).substr(0, stl.size() - 1)));
    srtest::TempDir dir;
    const std::string path = dir.write("two.stl", stl);
    sr::ObjectLibrary lib = sr::read_objects(path, sr::Limits{});
    const sr::Definition& d = lib.definitions().at(0);
    ASSERT_EQ(d.positions.size(), 4u);
    EXPECT_EQ(d.positions[0], glm::dvec3(0, 0, 0));
    EXPECT_EQ(d.positions[1], glm::dvec3(1, 0, 0));
    EXPECT_EQ(d.positions[2], glm::dvec3(0, 1, 0));
    EXPECT_FALSE(std::signbit(d.positions[2].x));  // first written as 0
    EXPECT_EQ(d.positions[3], glm::dvec3(1, 1, 0));
    ASSERT_EQ(d.polygon_count(), 2u);
    EXPECT_EQ(indices(d, 0), (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(indices(d, 1), (std::vector<std::uint32_t>{1, 3, 2}));
    EXPECT_EQ(d.name, "two");
}

TEST(MeshImport, AnStlCountThatFitsOnlyIn32BitsIsAnError) {
    // 2^31 + 2 triangles of 50 bytes: 84 + 50 · count is the file's 184 bytes only modulo
    // 2^32 (Assimp's check, which then reads the count's facets past the end).
    std::string stl = binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}});
    const std::uint32_t count = 2147483650u;
    std::memcpy(stl.data() + 80, &count, 4);
    srtest::TempDir dir;
    const std::string path = dir.write("wrapped.stl", stl);
    EXPECT_EQ(srtest::object_input_error(path),
              path + ":1:1: error: binary STL header announces 2147483650 triangles, more than its 184 bytes hold");
}

TEST(MeshImport, NonFiniteStlCoordinateNamesTheFace) {
    std::string stl(80, ' ');
    const std::uint32_t count = 2;
    stl.append(reinterpret_cast<const char*>(&count), 4);
    auto facet = [&](float bad) {
        const float values[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, bad, 0};
        stl.append(reinterpret_cast<const char*>(values), sizeof values);
        stl.append(2, '\0');
    };
    facet(1.0f);
    facet(std::numeric_limits<float>::quiet_NaN());
    srtest::TempDir dir;
    const std::string path = dir.write("bad.stl", stl);
    EXPECT_EQ(srtest::object_input_error(path), path + ":1:1: error: face 2 has a vertex coordinate that is not a finite number");
}

}  // namespace
