// PLY files that Assimp 5.2 mishandles, found by fuzz/input_fuzzer (fuzz/README.md): each
// is an input error at a place in the file, found before Assimp reads past what it checks.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "sr/file/mesh_import.h"
#include "sr/file/read_objects.h"

namespace {

namespace fs = std::filesystem;

/// A PLY header for 3 vertices and `faces` faces, without its `end_header` line.
std::string head(const std::string& faces = "1", const std::string& format = "ascii") {
    return "ply\nformat " + format + " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" +
           "element face " + faces + "\nproperty list uchar int vertex_indices\n";
}
const std::string kBody = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

/// This test's own folder, removed at the end (death-test children leave by _Exit).
struct Folder {
    fs::path dir = fs::temp_directory_path() / ("ply_import_test." + std::to_string(::getpid()));
    Folder() { fs::create_directories(dir); }
    ~Folder() { fs::remove_all(dir); }
} folder;

/// Writes `text` to the file `name` in the test's folder; returns its path.
std::string write_file(const std::string& name, const std::string& text) {
    const fs::path path = folder.dir / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

/// Reading `text` as the mesh file `name` is the error `expected` (its headline, less the
/// path), within a minute: in a child process, so that a reader that never ends fails.
void expect_error(const std::string& name, const std::string& text, const std::string& expected) {
    const std::string path = write_file(name, text);
    EXPECT_EXIT(
        {
            ::alarm(60);
            std::string headline = "no error";
            try {
                sr::read_objects(path, sr::Limits{});
            } catch (const sr::InputError& e) {
                headline = e.headline();
            }
            std::fprintf(stderr, "%s\n", headline.c_str());
            std::_Exit(headline == path + expected ? 0 : 1);
        },
        ::testing::ExitedWithCode(0), "")
        << name << " should give " << path + expected;
}

#define REQUIRE_ASSIMP() \
    if (!sr::mesh_import_available()) GTEST_SKIP() << "built without Assimp: PLY is not read"

// Assimp's PLY reader looped for ever on a header without `end_header`.
TEST(PlyImport, HeaderWithoutEndIsAnError) {
    REQUIRE_ASSIMP();
    expect_error("no-end.ply", head() + "end_heade\n" + kBody,
                 ":14:1: error: PLY header does not end: no 'end_header' line before the end of the file");
}

// Assimp allocated what an `element` line announces before reading any of it: 4e9 vertices
// took 48 GB (an out-of-memory finding under the fuzzer's 2 GB limit).
TEST(PlyImport, ElementCountBeyondTheFileIsAnError) {
    REQUIRE_ASSIMP();
    expect_error("vertices.ply",
                 "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n" +
                     std::string(12, '\0'),
                 ":3:16: error: PLY element 'vertex' announces 4000000000 instances, more than the 12 bytes after "
                 "the header can hold");
    expect_error("faces.ply", head("99999999999999999999999") + "end_header\n" + kBody,
                 ":7:14: error: PLY element 'face' announces 99999999999999999999999 instances, more than the 26 "
                 "bytes after the header can hold");
    // The same header with its end and counts that fit reads.
    sr::ObjectLibrary lib = sr::read_objects(write_file("good.ply", head() + "end_header\n" + kBody), sr::Limits{});
    EXPECT_EQ(lib.definitions().at(0).polygon_count(), 1u);
}

// Assimp passes on a face index beyond the vertices, which the import then read past the
// end of Assimp's array (AddressSanitizer: heap-buffer-overflow in read_with_assimp).
TEST(PlyImport, FaceIndexBeyondTheVerticesIsAnError) {
    REQUIRE_ASSIMP();
    expect_error("ascii.ply", head("2") + "end_header\n" + kBody + "3 0 1 3\n",
                 ":1:1: error: face 2 names vertex 3, but the mesh has 3 vertices (numbered from 0)");
    std::string binary = head("2", "binary_little_endian") + "end_header\n";
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    binary.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    for (const std::int32_t last : {2, 1000000}) {  // a good face, then one past the vertices
        const std::int32_t indices[3] = {0, 1, last};
        binary.push_back('\3');
        binary.append(reinterpret_cast<const char*>(indices), sizeof indices);
    }
    expect_error("binary.ply", binary,
                 ":1:1: error: face 2 names vertex 1000000, but the mesh has 3 vertices (numbered from 0)");
}

}  // namespace

TEST(PlyImport, NonFiniteCoordinatesAreErrorsAtTheirFace) {
    // A PLY vertex of nan or inf (ascii) or a NaN float (binary) is an error naming the face
    // that uses it, not a polygon dropped in silence.
    REQUIRE_ASSIMP();
    for (const char* bad : {"nan", "inf", "-inf"})
        expect_error("nonfinite.ply", head() + "end_header\n0 0 0\n1 " + bad + " 0\n0 1 0\n3 0 1 2\n",
                     ":1:1: error: face 1 has a vertex coordinate that is not a finite number");
    std::string binary = head("1", "binary_little_endian") + "end_header\n";
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0};
    binary.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    const std::uint8_t n = 3;
    const std::int32_t indices[3] = {0, 1, 2};
    binary.append(reinterpret_cast<const char*>(&n), 1);
    binary.append(reinterpret_cast<const char*>(indices), sizeof indices);
    expect_error("nonfinite_binary.ply", binary, ":1:1: error: face 1 has a vertex coordinate that is not a finite number");
}
