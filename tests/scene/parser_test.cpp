// Well-formed object files (docs/scene-format.md): free layout, comments, CRLF, byte-order mark,
// colours, names, includes (relative, read once, cycles), and which object is rendered.
#include <gtest/gtest.h>
#include "sr/geometry/flatten.h"

#include "scene_test_util.h"

namespace {

using scenetest::object_file_error;

#define TRI "define tri\n  V1 -1 -1 0;\n  V2 1 -1 0;\n  V3 0 1 0;\n  P white V1 V2 V3;\ndefend;\n"

sr::ObjectLibrary parse(const std::string& text) {
    sr::ObjectLibrary lib;
    sr::parse_object_text(text, "test.obj", lib);
    return lib;
}

std::vector<std::string> names(const sr::ObjectLibrary& lib) {
    std::vector<std::string> out;
    for (const auto& d : lib.definitions()) out.push_back(d.name);
    return out;
}

TEST(Parser, SpecExampleParses) {
    const char* text = R"(// a unit square, front face toward +z
define square
  V1 0 0 0;
  V2 1 0 0;
  V3 1 1 0;
  V4 0 1 0;
  P white V1 V2 V3 V4;
defend;

define scene
  call square translate -0.5 -0.5 0;
  call square rotate y 90 scale 2;
  call square mirror x translate 3 0 0;
defend;
)";
    sr::ObjectLibrary lib = parse(text);
    ASSERT_EQ(names(lib), (std::vector<std::string>{"square", "scene"}));
    const sr::Definition& sq = lib.definitions()[0];
    EXPECT_EQ(sq.positions.size(), 4u);
    EXPECT_TRUE(sq.vertex_names.empty());  // V1, V2, ... in order are not stored
    for (std::uint32_t v = 0; v < 4; ++v) EXPECT_EQ(sq.vertex_name(v), std::string("V").append(std::to_string(v + 1)));
    ASSERT_EQ(sq.polygon_count(), 1u);
    EXPECT_EQ(std::vector<std::uint32_t>(sq.corners.begin(), sq.corners.end()), (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(std::vector<std::uint32_t>(sq.starts.begin(), sq.starts.end()), (std::vector<std::uint32_t>{0, 4}));
    EXPECT_EQ(sq.polygon_loc(0).line, 7);
    EXPECT_EQ(sq.polygon_loc(0).column, 3);
    EXPECT_EQ(lib.definitions()[1].calls.size(), 3u);
    sr::Scene s = sr::flatten(lib);
    EXPECT_EQ(s.polygons.size(), 3u);
    EXPECT_EQ(s.nodes.size(), 4u);
}

TEST(Parser, LayoutIsFree) {
    // One line, tabs, a statement broken over lines, comments between tokens.
    sr::ObjectLibrary lib =
        parse("define\ta V1 0 0 0;V2\n1\n0 // x\n0\n;V3 0 1 0;P red\tV1 V2 V3;defend;define b call a;defend;");
    ASSERT_EQ(names(lib), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(lib.definitions()[0].positions[1], glm::dvec3(1, 0, 0));
}

TEST(Parser, CrlfFile) {
    std::string text = TRI "define scene\n  call tri translate 1 2 3;\ndefend;\n";
    std::string crlf;
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    ASSERT_EQ(scenetest::object_error(crlf), "no error");
    sr::Scene s = srtest::scene_from_text(crlf);
    ASSERT_EQ(s.polygons.size(), 1u);
    EXPECT_EQ(s.positions[0], glm::dvec3(0, 1, 3));
}

TEST(Parser, ByteOrderMark) {
    sr::ObjectLibrary lib = parse("\xEF\xBB\xBF" TRI);
    EXPECT_EQ(names(lib), (std::vector<std::string>{"tri"}));
}

TEST(Parser, CommentsAnywhere) {
    sr::ObjectLibrary lib = parse("// head\ndefine tri // the name\n  V1 -1 -1 0; // a vertex; with a ';'\n"
                                  "  V2 1 -1 0;\n  V3 0 1 0;\n  P white V1 V2 V3; // P red V1;\ndefend;// end");
    ASSERT_EQ(lib.definitions().size(), 1u);
    EXPECT_EQ(lib.definitions()[0].polygon_count(), 1u);
    EXPECT_EQ(lib.definitions()[0].positions.size(), 3u);
}

TEST(Parser, DefineMayEndWithSemicolon) {
    sr::ObjectLibrary lib = parse("define a;\n  V1 0 0 0; V2 1 0 0; V3 0 1 0; P red V1 V2 V3;\ndefend;\n");
    EXPECT_EQ(names(lib), (std::vector<std::string>{"a"}));
}

TEST(Parser, NamesWithDotsDashesAndVertexNameForms) {
    sr::ObjectLibrary lib =
        parse("define my-part.v2_\n  V1 0 0 0; Vtop 1 0 0; V3_7 0 1 0; V_ 0 0 1;\n  P red V1 Vtop V3_7 V_;\ndefend;\n"
              "define _x call my-part.v2_; defend;\n");
    EXPECT_EQ(names(lib), (std::vector<std::string>{"my-part.v2_", "_x"}));
    EXPECT_EQ(lib.definitions()[0].vertex_names, (std::vector<std::string>{"V1", "Vtop", "V3_7", "V_"}));
}

TEST(Parser, VertexNamesKeptFromTheFirstUnusualOne) {
    // V1 V2 in order are not stored; from V05 (not V3, and not of the usual form) they are.
    sr::ObjectLibrary lib = parse("define a\n  V1 0 0 0; V2 1 0 0; V05 0 1 0; V4 1 1 0;\n"
                                  "  P red V1 V2 V05 V4;\ndefend;\n");
    const sr::Definition& a = lib.definitions()[0];
    EXPECT_EQ(a.vertex_names, (std::vector<std::string>{"V1", "V2", "V05", "V4"}));
    EXPECT_EQ(std::vector<std::uint32_t>(a.corners.begin(), a.corners.end()), (std::vector<std::uint32_t>{0, 1, 2, 3}));
}

TEST(Parser, ColourNamesAndHex) {
    const struct {
        const char* word;
        unsigned rgb;
    } colours[] = {{"white", 0xFFFFFF}, {"black", 0x000000}, {"red", 0xFF0000},    {"green", 0x00FF00},
                   {"blue", 0x0000FF},  {"yellow", 0xFFFF00}, {"cyan", 0x00FFFF},  {"magenta", 0xFF00FF},
                   {"gray", 0x808080},  {"grey", 0x808080},  {"orange", 0xFFA500}, {"brown", 0xA52A2A},
                   {"pink", 0xFFC0CB},  {"purple", 0x800080}, {"#1a2B3c", 0x1A2B3C}, {"#000001", 0x000001}};
    for (const auto& c : colours) {
        glm::vec3 v(-1.0f);
        ASSERT_TRUE(sr::parse_color(c.word, v)) << c.word;
        EXPECT_EQ(v, glm::vec3((c.rgb >> 16) & 255u, (c.rgb >> 8) & 255u, c.rgb & 255u) / 255.0f) << c.word;
        // And through a polygon.
        sr::Scene s = srtest::scene_from_text(std::string("define a V1 0 0 0; V2 1 0 0; V3 0 1 0; P ") + c.word +
                                              " V1 V2 V3; defend;");
        EXPECT_EQ(s.polygons[0].color, v) << c.word;
    }
    glm::vec3 v;
    for (const char* bad : {"White", "GREY", "#12345", "#1234567", "#GG0000", "123456", "rgb", "", "#"})
        EXPECT_FALSE(sr::parse_color(bad, v)) << bad;
}

TEST(Parser, ObjectWithoutPolygonsIsAllowedBelowTheRoot) {
    sr::Scene s = srtest::scene_from_text("define empty V1 0 0 0; defend;\n" TRI
                                          "define scene call empty; call tri; defend;\n");
    EXPECT_EQ(s.polygons.size(), 1u);
    EXPECT_EQ(s.nodes.size(), 3u);
}

// --- root selection ---

TEST(Parser, RootIsTheObjectNamedScene) {
    sr::ObjectLibrary lib = parse(TRI "define scene call tri; defend;\n"
                                      "define later call tri; call tri translate 1 0 0; defend;\n");
    EXPECT_EQ(lib.root(), 1u);
    sr::Scene s = sr::flatten(lib);
    EXPECT_EQ(s.nodes[0].object, 1u);
    EXPECT_EQ(s.polygons.size(), 1u);
}

TEST(Parser, RootIsTheLastObjectWithoutScene) {
    sr::ObjectLibrary lib = parse(TRI "define two call tri; call tri translate 1 0 0; defend;\n"
                                      "define one call tri; defend;\n");
    EXPECT_EQ(lib.root(), 2u);
    sr::Scene s = sr::flatten(lib);
    EXPECT_EQ(s.nodes[0].object, 2u);
    EXPECT_EQ(s.polygons.size(), 1u);
}

TEST(ProgramRoot, SceneObjectIsRenderedEvenIfNotLast) {
    srtest::TempDir dir;
    std::string obj = dir.write("s.obj", TRI "define scene call tri; defend;\n"
                                             "define more call tri; call tri translate 1 0 0; call tri scale 2; defend;\n");
    std::string user = dir.write("u.txt", scenetest::kGoodUser);
    srtest::RunResult r = srtest::run_program("softgra", obj + " " + user + " -o " + dir.file("o.png") + " --stats --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\npolygons: 1\n"), std::string::npos) << r.out;
}

// --- includes ---

TEST(Include, RelativeToTheIncludingFilesFolder) {
    srtest::TempDir dir;
    // A hub.obj beside main.obj that must not be the one read for parts/wheel.obj.
    dir.write("hub.obj", "this is not an object file\n");
    dir.write("parts/hub.obj", "define hub V1 0 0 0; V2 1 0 0; V3 0 1 0; P red V1 V2 V3; defend;\n");
    dir.write("parts/wheel.obj", "include \"hub.obj\";\ndefine wheel call hub; call hub rotate z 180; defend;\n");
    std::string main = dir.write("main.obj", "include \"parts/wheel.obj\";\ndefine scene call wheel; defend;\n");
    sr::ObjectLibrary lib = sr::load_object_file(main);
    EXPECT_EQ(names(lib), (std::vector<std::string>{"hub", "wheel", "scene"}));
    EXPECT_EQ(sr::flatten(lib).polygons.size(), 2u);
}

TEST(Include, AFileIncludedTwiceIsReadOnce) {
    srtest::TempDir dir;
    dir.write("common.obj", "define base V1 0 0 0; V2 1 0 0; V3 0 1 0; P red V1 V2 V3; defend;\n");
    dir.write("a.obj", "include \"common.obj\";\ndefine left call base; defend;\n");
    dir.write("sub/b.obj", "include \"../common.obj\";\ndefine right call base; defend;\n");
    std::string main = dir.write("main.obj", "include \"a.obj\";\ninclude \"sub/b.obj\";\ninclude \"./common.obj\";\n"
                                             "define scene call left; call right; defend;\n");
    sr::ObjectLibrary lib = sr::load_object_file(main);
    EXPECT_EQ(names(lib), (std::vector<std::string>{"base", "left", "right", "scene"}));
}

TEST(Include, TextStandsWhereTheIncludeIs) {
    // The last object in reading order, includes expanded, is the root.
    srtest::TempDir dir;
    dir.write("last.obj", TRI "define last call tri; call tri translate 2 0 0; defend;\n");
    std::string main = dir.write("main.obj", "define first V1 0 0 0; V2 1 0 0; V3 0 1 0; P red V1 V2 V3; defend;\n"
                                             "include \"last.obj\";\n");
    sr::ObjectLibrary lib = sr::load_object_file(main);
    EXPECT_EQ(names(lib), (std::vector<std::string>{"first", "tri", "last"}));
    EXPECT_EQ(lib.definitions()[lib.root()].name, "last");
    // And an object of the including file may call one defined in the included file.
    dir.write("main2.obj", "include \"last.obj\";\ndefine scene call last scale 2; defend;\n");
    EXPECT_EQ(object_file_error(dir.file("main2.obj")), "no error");
}

TEST(Include, Cycle) {
    srtest::TempDir dir;
    std::string a = dir.write("a.obj", "include \"b.obj\";\n" TRI);
    dir.write("b.obj", "// b includes a\ninclude \"a.obj\";\n");
    EXPECT_EQ(object_file_error(a), dir.file("b.obj") + ":2:9: error: include cycle: a.obj -> b.obj -> a.obj");
}

TEST(Include, SelfInclusionIsACycle) {
    srtest::TempDir dir;
    std::string a = dir.write("a.obj", TRI "include \"a.obj\";\n");
    EXPECT_EQ(object_file_error(a), a + ":7:9: error: include cycle: a.obj -> a.obj");
}

TEST(Include, NotFound) {
    srtest::TempDir dir;
    std::string a = dir.write("a.obj", TRI "  include \"sub/none.obj\";\n");
    EXPECT_EQ(object_file_error(a),
              a + ":7:11: error: included file '" + dir.file("sub/none.obj") + "' not found");
}

TEST(Include, AFolderIsNotAFile) {
    srtest::TempDir dir;
    dir.write("sub/x.obj", TRI);
    std::string a = dir.write("a.obj", "include \"sub\";\n" TRI);
    // At the include, as a missing one is (it was at the folder's own 1:1).
    EXPECT_EQ(object_file_error(a), a + ":1:9: error: included file '" + dir.file("sub") + "' is a directory, not a file");
}

TEST(Include, ErrorsInIncludedFilesNameThatFile) {
    srtest::TempDir dir;
    dir.write("part.obj", "define part\n  V1 0 0 0;\n  P red V1 V1 V2;\ndefend;\n");
    std::string a = dir.write("a.obj", "// main\ninclude \"part.obj\";\n");
    EXPECT_EQ(object_file_error(a), dir.file("part.obj") + ":3:15: error: undefined vertex 'V2' in object 'part'");
}

TEST(ProgramInclude, CycleIsBadInput) {
    srtest::TempDir dir;
    std::string a = dir.write("a.obj", "include \"b.obj\";\n" TRI);
    dir.write("b.obj", "include \"a.obj\";\n");
    std::string user = dir.write("u.txt", scenetest::kGoodUser);
    srtest::RunResult r = srtest::run_program("softgra", a + " " + user + " -o " + dir.file("o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(scenetest::first_line(r.err), dir.file("b.obj") + ":1:9: error: include cycle: a.obj -> b.obj -> a.obj");
    EXPECT_FALSE(srtest::file_exists(dir.file("o.png")));
}

TEST(ProgramInclude, NotFoundIsBadInput) {
    srtest::TempDir dir;
    std::string a = dir.write("a.obj", "include \"gone.obj\";\n" TRI);
    std::string user = dir.write("u.txt", scenetest::kGoodUser);
    srtest::RunResult r = srtest::run_program("softgra", a + " " + user + " -o " + dir.file("o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(scenetest::first_line(r.err),
              a + ":1:9: error: included file '" + dir.file("gone.obj") + "' not found");
    EXPECT_FALSE(srtest::file_exists(dir.file("o.png")));
}

TEST(ProgramInclude, RendersAcrossFiles) {
    srtest::TempDir dir;
    dir.write("lib/tri.obj", TRI);
    std::string a = dir.write("a.obj", "include \"lib/tri.obj\";\ndefine scene call tri; call tri translate 0 0 -1; defend;\n");
    std::string user = dir.write("u.txt", scenetest::kGoodUser);
    srtest::RunResult r = srtest::run_program("softgra", a + " " + user + " -o " + dir.file("o.png") + " --stats --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\npolygons: 2\n"), std::string::npos) << r.out;
    EXPECT_TRUE(srtest::file_exists(dir.file("o.png")));
}

}  // namespace
