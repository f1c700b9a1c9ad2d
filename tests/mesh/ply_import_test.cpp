// PLY files that Assimp 5.2 mishandles, found by fuzz/input_fuzzer (fuzz/README.md): each
// is an input error at a place in the file, found before Assimp reads past what it checks.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "sr/file/input.h"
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

// Found by fuzz/input_fuzzer: a first line "ply" with no line end ended the process
// (std::out_of_range from the header check); an empty line before "format" was not held to
// the header's end, and Assimp read it for ever.
TEST(PlyImport, HeadersThatWereACrashAndAHangAreErrors) {
    expect_error("one-line.ply", "ply#format bifary_\xF4 xb",
                 ":1:23: error: PLY header does not end: no 'end_header' line before the end of the file");
    expect_error("blank-line.ply",
                 "ply\n\nformat ascii \xD7\xD1\xCF\xEE" "comformat ascii \xD7\xD1\xCF\xEE" "comme3bina3ry ply\nfostkdlrm",
                 ":4:10: error: PLY header does not end: no 'end_header' line before the end of the file");
    // fuzz/input_fuzzer, later: Assimp read "end_header" followed by a vertical tab for ever
    // (the vertex data on the same line, or a line end after it).
    expect_error("vt-after-end.ply", head() + "end_header\v" + kBody,
                 ":9:11: error: PLY header: 'end_header' must end its line");
    expect_error("vt-then-line-end.ply", head() + "end_header\v\n" + kBody,
                 ":9:11: error: PLY header: 'end_header' must end its line");
    expect_error("word-after-end.ply", head() + "end_header 0 0 0\n" + kBody,
                 ":9:12: error: PLY header: 'end_header' must end its line");
    // Blanks and a carriage return before its line end are fine (ASCII PLY: read by Assimp).
    if (sr::mesh_import_available()) {
        const sr::ObjectLibrary lib =
            sr::read_objects(write_file("blanks.ply", head() + "end_header \t\r\n" + kBody), sr::Limits{});
        EXPECT_EQ(lib.definitions().at(0).polygon_count(), 1u);
    }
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

/// A binary PLY writer for the tests: values appended in the file's byte order.
struct PlyBytes {
    bool big;
    std::string bytes;
    template <class T>
    void put(T v) {
        char raw[sizeof v];
        std::memcpy(raw, &v, sizeof v);
        if (big) std::reverse(raw, raw + sizeof v);
        bytes.append(raw, sizeof v);
    }
};

/// A mesh written as binary PLY in one of several shapes: byte order, coordinates as float
/// or double, extra vertex properties, an element between vertices and faces, the index
/// list's types; positions repeated (merged), a -0, a point, a line and a quad among the
/// faces, vertices used by the point or the line alone, and one used by no face.
std::string shaped_ply(int shape) {
    const bool big = shape & 1, doubles = shape & 2, extras = shape & 4;
    std::mt19937 rng(static_cast<unsigned>(shape));
    std::uniform_int_distribution<int> grid(-3, 3);
    const int nv = 60, nf = 80;
    std::vector<std::array<double, 3>> v(nv);
    for (auto& p : v)
        for (double& c : p) c = grid(rng) * (doubles ? 0.1 : 0.25);  // few distinct positions: repeats
    v[5] = {-0.0, 0.5, 0.25};
    v[6] = {0.0, 0.5, 0.25};
    v[0] = {9, 9, 9};  // used by the point alone
    v[1] = {8, 8, 8};  // used by the line alone
    v[2] = {7, 7, 7};  // used by no face
    const char* count_type = shape % 3 == 0 ? "uchar" : shape % 3 == 1 ? "ushort" : "uint";
    const char* index_type = shape & 8 ? "int" : "uint";
    std::string head = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\ncomment made by ply_import_test\nelement vertex " + std::to_string(nv) + "\n";
    for (const char* a : {"x", "y", "z"}) head += std::string("property ") + (doubles ? "double " : "float ") + a + "\n";
    if (extras) head += "property float nx\nproperty uchar flags\nelement edge 2\nproperty int vertex1\nproperty int vertex2\n";
    head += "element face " + std::to_string(nf) + "\nproperty list " + count_type + " " + index_type + " vertex_indices\n";
    if (extras) head += "property short quality\n";
    head += "end_header\n";
    PlyBytes out{big, head};
    for (const auto& p : v) {
        for (double c : p) {
            if (doubles) out.put(c);
            else out.put(static_cast<float>(c));
        }
        if (extras) {
            out.put(0.5f);
            out.put(std::uint8_t{7});
        }
    }
    if (extras)
        for (int e = 0; e < 2; ++e) {
            out.put(std::int32_t{e});
            out.put(std::int32_t{e + 1});
        }
    std::uniform_int_distribution<int> vertex(3, nv - 1);
    for (int f = 0; f < nf; ++f) {
        const int n = f == 3 ? 1 : f == 4 ? 2 : f % 5 == 0 ? 4 : 3;
        if (shape % 3 == 0) out.put(static_cast<std::uint8_t>(n));
        else if (shape % 3 == 1) out.put(static_cast<std::uint16_t>(n));
        else out.put(static_cast<std::uint32_t>(n));
        for (int k = 0; k < n; ++k) {
            const int i = f == 3 ? 0 : f == 4 && k == 0 ? 1 : f == 7 && k == 0 ? 5 : f == 7 && k == 1 ? 6 : vertex(rng);
            if (shape & 8) out.put(static_cast<std::int32_t>(i));
            else out.put(static_cast<std::uint32_t>(i));
        }
        if (extras) out.put(std::int16_t{-3});
    }
    return out.bytes;
}

}  // namespace

TEST(PlyImport, BinaryPlyReadsAsAssimpReadsIt) {
    // Our binary PLY reader against Assimp's PLY reader and the importer's merge by
    // position: the same vertices in the same order, corners, starts and colours, for
    // every shape of file above and the binary PLY of Debian's test models.
    REQUIRE_ASSIMP();
    std::vector<std::string> paths;
    for (int shape = 0; shape < 16; ++shape)
        paths.push_back(write_file("shape" + std::to_string(shape) + ".ply", shaped_ply(shape)));
    const std::string model = "/usr/share/assimp/models/PLY/cube_binary.ply";
    if (fs::exists(model)) paths.push_back(model);
    for (const std::string& path : paths) {
        const sr::InputFile in = sr::read_input(path, sr::Limits{}.max_file_bytes,
                                                [](std::string_view, bool) { return sr::Reading{sr::Content::Binary}; });
        sr::MeshData ours;
        ASSERT_TRUE(sr::read_binary_ply(in, ours)) << path;
        const sr::MeshData theirs = sr::read_with_assimp(in);
        ASSERT_EQ(ours.positions.size(), theirs.positions.size()) << path;
        for (std::size_t i = 0; i < ours.positions.size(); ++i) {
            ASSERT_EQ(ours.positions[i], theirs.positions[i]) << path << " vertex " << i;
            ASSERT_EQ(std::signbit(ours.positions[i].x), std::signbit(theirs.positions[i].x)) << path << " vertex " << i;
        }
        EXPECT_TRUE(std::equal(ours.corners.begin(), ours.corners.end(), theirs.corners.begin(), theirs.corners.end()))
            << path;
        EXPECT_TRUE(std::equal(ours.starts.begin(), ours.starts.end(), theirs.starts.begin(), theirs.starts.end())) << path;
        EXPECT_TRUE(std::equal(ours.colors.begin(), ours.colors.end(), theirs.colors.begin(), theirs.colors.end())) << path;
    }
}

TEST(PlyImport, HeadersThisReaderDoesNotTakeGoToAssimp) {
    // ASCII, colours, no faces, an unknown type, CR LF line ends, a material or tristrips
    // element, faces before vertices: not ours (Assimp's).
    const std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\n";
    const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
    std::string crlf = bin + faces + "end_header\n";
    for (std::size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2)) crlf.insert(at, "\r");
    for (const std::string& text :
         {head() + "end_header\n" + kBody, bin + "property uchar red\n" + faces + "end_header\n", bin + "end_header\n",
          bin + "property int128 w\n" + faces + "end_header\n", crlf,
          bin + faces + "element material 1\nproperty float opacity\nend_header\n",
          bin + faces + "element tristrips 1\nproperty list int int vertex_indices\nend_header\n",
          "ply\nformat binary_little_endian 1.0\n" + faces + "element vertex 3\nproperty float x\nproperty float y\n"
          "property float z\nend_header\n"}) {
        const std::string bytes = text + std::string(64, '\0');  // a body (the header's counts fit)
        sr::InputFile in;
        in.name = "x.ply";
        in.bytes = bytes;
        sr::MeshData mesh;
        EXPECT_FALSE(sr::read_binary_ply(in, mesh)) << text;
        EXPECT_EQ(mesh.polygon_count(), 0u);
    }
    // A binary file that ends inside its faces is an error naming the element, as is a list
    // of negative length.
    std::string cut = bin + faces + "end_header\n" + std::string(36, '\0') + "\3";
    expect_error("cut.ply", cut, ":1:1: error: the file ends inside PLY element 'face': at instance 1 of 1");
    const std::string negative = bin + "element face 1\nproperty list char int vertex_indices\nend_header\n" +
                                 std::string(36, '\0') + "\xFF" + std::string(12, '\0');
    expect_error("negative.ply", negative, ":1:1: error: PLY element 'face', instance 1: a list of -1 items");
}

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
