// The lint tool: one test per warning kind with the exact FILE:LINE:COL: warning: line,
// clean objects without any, and the command line (exit status, --werror, summary, errors).
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "checks.h"
#include "sr/file/mesh_import.h"
#include "sr/file/parser.h"
#include "support/test_support.h"

namespace {

struct Linted {
    int status = -1;
    std::vector<std::string> lines;  ///< stdout, one entry per line
    std::string err;
    std::string obj, user;           ///< the paths given
};

std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

/// Runs lint on `obj_text` (scene.obj) and, when given, `user_text` (user.txt).
Linted lint(const srtest::TempDir& dir, const std::string& obj_text, const std::string& user_text = "",
            const std::string& options = "") {
    Linted r;
    r.obj = dir.write("scene.obj", obj_text);
    std::string args = srtest::shell_quote(r.obj);
    if (!user_text.empty()) {
        r.user = dir.write("user.txt", user_text);
        args += ' ';
        args += srtest::shell_quote(r.user);
    }
    srtest::RunResult run = srtest::run_program("lint", args + " " + options);
    r.status = run.status;
    r.lines = split_lines(run.out);
    r.err = run.err;
    return r;
}

std::string at(const std::string& file, int line, int column) {
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": warning: ";
}

std::string note_at(const std::string& file, int line, int column) {
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": note: ";
}

/// Lints `obj_text` (and `user_text`, when given) and checks that it gives exactly one
/// warning, `what` at LINE:COL of the object file (of the user file, when given), and exit
/// status 0.
void expect_only_warning(const std::string& obj_text, int line, int column, const std::string& what,
                         const std::string& user_text = "") {
    srtest::TempDir dir;
    const Linted r = lint(dir, obj_text, user_text);
    EXPECT_EQ(r.status, 0);
    ASSERT_EQ(r.lines.size(), 1u) << r.err;
    EXPECT_EQ(r.lines[0], at(user_text.empty() ? r.obj : r.user, line, column) + what);
}

const char* const kUser = "eye 0 0 5\nlook 0 0 0\n";

// A unit cube, every face counter-clockwise from outside, vertices shared.
const char* const kCube = R"(define cube
  V1 0 0 0;  V2 1 0 0;  V3 1 1 0;  V4 0 1 0;
  V5 0 0 1;  V6 1 0 1;  V7 1 1 1;  V8 0 1 1;
  P red   V5 V6 V7 V8;
  P red   V2 V1 V4 V3;
  P green V6 V2 V3 V7;
  P green V1 V5 V8 V4;
  P blue  V8 V7 V3 V4;
  P blue  V1 V2 V6 V5;
defend;
)";

}  // namespace

TEST(Lint, NonPlanarPolygon) {
    expect_only_warning(R"(define warp
  V1 0 0 0;
  V2 1 0 0;
  V3 1 1 0;
  V4 0.5 1.5 0.1;
  V5 0 1 0;
  P white V1 V2 V3 V4 V5;
defend;
)",
                        7, 3, "polygon 1 of 'warp' is not planar: vertex 'V4' lies 0.048 from its "
                        "plane (0.0266 of its size)");
}

TEST(Lint, SlightlyNonPlanarWithinToleranceAtAnyScale) {
    // 1e-8 of the size out of plane passes; 1e-4 warns, at 1e-5 scale as at 1e5.
    for (double scale : {1e-5, 1.0, 1e5}) {
        srtest::TempDir dir;
        auto quad = [&](double lift) {
            std::ostringstream s;
            s.precision(17);
            s << "define q\n  V1 0 0 0;\n  V2 " << scale << " 0 0;\n  V3 " << scale << " " << scale
              << " 0;\n  V4 0 " << scale << " " << lift * scale << ";\n  P white V1 V2 V3 V4;\ndefend;\n";
            return s.str();
        };
        EXPECT_TRUE(lint(dir, quad(1e-8)).lines.empty()) << scale;
        EXPECT_EQ(lint(dir, quad(1e-4)).lines.size(), 1u) << scale;
    }
}

TEST(Lint, ConcavePolygon) {
    expect_only_warning(R"(define ell
  V1 0 0 0; V2 2 0 0; V3 2 1 0; V4 1 1 0; V5 1 2 0; V6 0 2 0;
  P white V1 V2 V3 V4 V5 V6;
defend;
)",
                        3, 3, "polygon 1 of 'ell' is concave at vertex 'V4'");
}

TEST(Lint, SelfCrossingPolygon) {
    // a pentagram: every corner turns left, but the outline winds twice
    expect_only_warning(R"(define star
  V1 1 0 0; V2 0.309017 0.951057 0; V3 -0.809017 0.587785 0; V4 -0.809017 -0.587785 0; V5 0.309017 -0.951057 0;
  P white V1 V3 V5 V2 V4;
defend;
)",
                        3, 3, "polygon 1 of 'star' crosses itself (its outline winds 2 times)");
}

TEST(Lint, ZeroAreaPolygon) {
    expect_only_warning(R"(define flat
  V1 0 0 0; V2 1 1 1; V3 2 2 2; V4 0 1 0;
  P white V1 V2 V3;
  P white V1 V2 V4;
defend;
)",
                        3, 3, "polygon 1 of 'flat' has zero area and draws nothing");
}

TEST(Lint, SliverPolygon) {
    // area / longest² = 0.0005 warns; 0.005 does not.
    expect_only_warning(R"(define thin
  V1 0 0 0; V2 1 0 0; V3 0.5 0.001 0;
  V4 0 1 0; V5 1 1 0; V6 0.5 1.01 0;
  P white V1 V2 V3;
  P white V4 V5 V6;
defend;
)",
                        4, 3, "polygon 1 of 'thin' is a sliver (area / longest edge^2 = 0.0005 < 0.001)");
}

TEST(Lint, RepeatedVertexConsecutive) {
    expect_only_warning(R"(define rep
  V1 0 0 0; V2 1 0 0; V3 1 1 0; V4 0 1 0;
  P white V1 V2 V2 V3 V4;
defend;
)",
                        3, 3, "repeated vertex in polygon 1 of 'rep': 'V2' (2 times)");
}

TEST(Lint, RepeatedVerticesNotConsecutive) {
    srtest::TempDir dir;  // the closing repeat of V1 and a repeat of V3 further on
    Linted r = lint(dir, R"(define rep
  V1 0 0 0; V2 1 0 0; V3 1 1 0; V4 0 1 0;
  P white V1 V2 V3 V4 V3 V1;
defend;
)");
    ASSERT_GE(r.lines.size(), 1u) << r.err;
    EXPECT_EQ(r.lines[0], at(r.obj, 3, 3) + "repeated vertices in polygon 1 of 'rep': 'V1' (2 times), 'V3' (2 times)");
}

TEST(Lint, RepeatsLeavingTwoVerticesHaveZeroArea) {
    srtest::TempDir dir;
    Linted r = lint(dir, "define two\n  V1 0 0 0; V2 1 0 0;\n  P white V1 V2 V2;\ndefend;\n");
    ASSERT_EQ(r.lines.size(), 2u) << r.err;
    EXPECT_EQ(r.lines[0], at(r.obj, 3, 3) + "repeated vertex in polygon 1 of 'two': 'V2' (2 times)");
    EXPECT_EQ(r.lines[1], at(r.obj, 3, 3) + "polygon 1 of 'two' has zero area (2 distinct vertices) and draws nothing");
}

TEST(Lint, TJunction) {
    // V7 splits the right squares' shared side, but not the left square's edge V2-V3
    expect_only_warning(R"(define tee
  V1 0 0 0; V2 1 0 0; V3 1 2 0; V4 0 2 0;
  V5 2 0 0; V6 2 1 0; V7 1 1 0; V8 2 2 0;
  P white V1 V2 V3 V4;
  P white V2 V5 V6 V7;
  P white V7 V6 V8 V3;
defend;
)",
                        4, 3, "T-junction: vertex 'V7' lies inside edge V2-V3 of polygon 1 of 'tee'");
}

TEST(Lint, TJunctionOnALongEdgeAmongManySmallPolygons) {
    // A long edge crosses many grid cells: the walk along it must still find the vertex.
    std::ostringstream s;
    s << "define strip\n  V_a 0 0 0; V_b 100 0 0; V_c 100 -1 0; V_d 0 -1 0;\n  P white V_d V_c V_b V_a;\n";
    for (int i = 0; i <= 100; ++i) s << "  V" << i << "_0 " << i << " 0 0; V" << i << "_1 " << i << " 1 0;\n";
    for (int i = 0; i < 100; ++i)
        s << "  P white V" << i << "_0 V" << i + 1 << "_0 V" << i + 1 << "_1 V" << i << "_1;\n";
    s << "defend;\n";
    srtest::TempDir dir;
    Linted r = lint(dir, s.str());
    // The strip's edge V_b-V_a holds the 99 inner vertices V99_0 ... V1_0, listed in that order along it
    // (its ends are V100_0 and V0_0, other names for the points V_b and V_a: not inside).
    ASSERT_EQ(r.lines.size(), 99u) << r.err;
    const std::string inside = " lies inside edge V_b-V_a of polygon 1 of 'strip'";
    EXPECT_EQ(r.lines[0], at(r.obj, 3, 3) + "T-junction: vertex 'V99_0'" + inside);
    EXPECT_EQ(r.lines[98], at(r.obj, 3, 3) + "T-junction: vertex 'V1_0'" + inside);
}

TEST(Lint, InconsistentWinding) {
    expect_only_warning(R"(define pair
  V1 0 0 0; V2 1 0 0; V3 1 1 0; V4 0 1 0; V5 2 0 0; V6 2 1 0;
  P white V1 V2 V3 V4;
  P white V3 V6 V5 V2;
defend;
)",
                        4, 3, "polygon 2 of 'pair' runs edge V2->V3 the same way as polygon 1 (3:3): "
                        "neighbours wound inconsistently");
}

TEST(Lint, MirroredCall) {
    srtest::TempDir dir;
    Linted r = lint(dir, std::string(kCube) + R"(define scene
  call cube;
  call cube mirror x translate 3 0 0;
  call cube mirror x mirror y;
  call cube scale 1 1 -2;
defend;
)");
    // Notes, not warnings: the renderers reverse the winding themselves, so --werror is not
    // failed by them. Two mirrors make a rotation: no note.
    ASSERT_EQ(r.lines.size(), 2u) << r.err;
    EXPECT_EQ(r.lines[0], note_at(r.obj, 13, 3) + "call of 'cube' mirrors it (determinant -1): its winding is reversed "
                                                  "automatically, so it still faces outward");
    EXPECT_EQ(r.lines[1], note_at(r.obj, 15, 3) + "call of 'cube' mirrors it (determinant -2): its winding is reversed "
                                                  "automatically, so it still faces outward");
    EXPECT_EQ(r.err, "0 warnings\n");
}

TEST(Lint, LargeCoordinatesInAPolygon) {
    srtest::TempDir dir;
    Linted r = lint(dir, R"(define far
  V1 1e9 0 0; V2 1000000001 0 0; V3 1e9 1 0;
  P white V1 V2 V3;
  V4 1e7 0 0; V5 10000001 0 0; V6 1e7 1 0;
  P white V4 V5 V6;
defend;
)");
    ASSERT_EQ(r.lines.size(), 1u) << r.err;  // 1e7 / 1 is below 2^24
    EXPECT_EQ(r.lines[0], at(r.obj, 3, 3) + "polygon 1 of 'far' has coordinates up to 1e+09 but an edge of 1: "
                                            "single precision (24 bits) would lose its shape");
}

TEST(Lint, LargeCoordinatesByPlacement) {
    srtest::TempDir dir;
    Linted r = lint(dir, std::string(kCube) + R"(define group
  call cube translate 1e7 0 0;
  call cube scale 0.1 translate 1e6 0 0;
defend;
define scene
  call group;
  call group translate 0 0 -1e8;
  call cube scale 1e-3 translate 1e5 0 0;
  call cube scale 1e-3 translate 1e4 0 0;
defend;
)");
    // Each copy in group is below 2^24 (1e7 / 1 and 1e6 / 0.1), though group's box (1e7) over its
    // shortest edge (0.1) is not: the bound is per polygon. Its copy at 1e8, edges 0.1, is over;
    // so is a cube of edge 1e-3 at 1e5, but not at 1e4.
    ASSERT_EQ(r.lines.size(), 2u) << r.err;
    EXPECT_EQ(r.lines[0], at(r.obj, 17, 3) + "this copy of 'group' reaches coordinates up to 1e+08 with edges as "
                                             "short as 0.1: single precision (24 bits) would lose its shape");
    EXPECT_EQ(r.lines[1], at(r.obj, 18, 3) + "this copy of 'cube' reaches coordinates up to 1e+05 with edges as short "
                                             "as 0.001: single precision (24 bits) would lose its shape");
}

TEST(Lint, GlossZero) {
    expect_only_warning(kCube, 4, 1,
                        "gloss 0: the specular term is ks wherever R.V > 0, a flat brightening of half of each lit "
                        "surface instead of a highlight",
                        std::string(kUser) + "ks 0.5\ngloss 0\n");
}

TEST(Lint, GlossAboveTenThousand) {
    expect_only_warning(kCube, 3, 3,
                        "gloss 20000 is above 10^4: the highlight is a spot 0.954 degrees wide at half height, "
                        "easily missed between vertices and samples",
                        std::string(kUser) + "  gloss 20000 // a mirror?\n");
    srtest::TempDir dir;
    EXPECT_TRUE(lint(dir, kCube, std::string(kUser) + "gloss 10000\n").lines.empty());
    EXPECT_TRUE(lint(dir, kCube, std::string(kUser) + "gloss 0.5\n").lines.empty());
}

TEST(Lint, WarningsInAnIncludedFileNameThatFile) {
    srtest::TempDir dir;
    std::string part = dir.write("part.obj",
                                 "define ell\n  V1 0 0 0; V2 2 0 0; V3 2 1 0; V4 1 1 0; V5 1 2 0; V6 0 2 0;\n"
                                 "  P white V1 V2 V3 V4 V5 V6;\ndefend;\n");
    Linted r = lint(dir, "include \"part.obj\";\ndefine scene\n  call ell mirror z;\ndefend;\n");
    ASSERT_EQ(r.lines.size(), 2u) << r.err;
    EXPECT_EQ(r.lines[0], at(part, 3, 3) + "polygon 1 of 'ell' is concave at vertex 'V4'");  // the included file first
    EXPECT_EQ(r.lines[1].rfind(note_at(r.obj, 3, 3), 0), 0u) << r.lines[1];
}

TEST(Lint, MeshFilesAreCheckedToo) {
    if (!sr::mesh_import_available()) GTEST_SKIP() << "built without Assimp";
    srtest::TempDir dir;
    std::string mesh = dir.write("warp.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0.1\nv 0 1 0\nf 1 2 3 4 5\n");
    srtest::RunResult run = srtest::run_program("lint", srtest::shell_quote(mesh));
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.out, at(mesh, 1, 1) + "polygon 1 of 'warp' is not planar: vertex 'V4' lies 0.048 from its "
                                        "plane (0.0266 of its size)\n");
}

// ---- clean objects ----

TEST(Lint, CleanCubeHasNoWarning) {
    srtest::TempDir dir;
    Linted r = lint(dir, std::string(kCube) + "define scene\n  call cube rotate y 30 translate 1 2 3;\ndefend;\n",
                    std::string(kUser) + "light 3 3 3 1\n", "--werror");
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(r.lines.empty()) << r.lines.front();
    EXPECT_EQ(r.err, "0 warnings\n");
}

TEST(Lint, CleanGeneratedSphereHasNoWarning) {
    srtest::RunResult sphere = srtest::run_program("sphere", "1 12 24");
    ASSERT_EQ(sphere.status, 0) << sphere.err;
    srtest::TempDir dir;
    Linted r = lint(dir, sphere.out, "", "--werror");
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(r.lines.empty()) << r.lines.front();
    EXPECT_EQ(r.err, "0 warnings\n");
}

TEST(Lint, CleanGeneratedShapesHaveNoWarning) {
    for (const char* g :
         {"sphere 2 64 128", "donut 1 0.3", "cylinder 0.5 2 32", "cylinder 1 1 5 --open", "check 8 8"}) {
        std::string cmd(g);
        const std::size_t space = cmd.find(' ');
        srtest::RunResult out = srtest::run_program(cmd.substr(0, space), cmd.substr(space + 1));
        ASSERT_EQ(out.status, 0) << g << ": " << out.err;
        srtest::TempDir dir;
        Linted r = lint(dir, out.out);
        EXPECT_EQ(r.status, 0) << g;
        EXPECT_TRUE(r.lines.empty()) << g << ": " << r.lines.front();
    }
}

// ---- the command line ----

TEST(Lint, WarningsExitZeroOrOneWithWerrorAndAreCounted) {
    srtest::TempDir dir;
    const std::string obj =
        "define two\n  V1 0 0 0; V2 1 0 0; V3 2 0 0;\n  P white V1 V2 V3;\n  P white V1 V2 V3;\ndefend;\n";
    Linted plain = lint(dir, obj);
    EXPECT_EQ(plain.status, 0);
    EXPECT_EQ(plain.lines.size(), 2u);
    EXPECT_EQ(plain.err, "2 warnings\n");
    Linted strict = lint(dir, obj, "", "--werror");
    EXPECT_EQ(strict.status, 1);
    EXPECT_EQ(strict.lines, plain.lines);
    EXPECT_EQ(strict.err, "2 warnings\n");
    EXPECT_EQ(lint(dir, "define one\n  V1 0 0 0; V2 1 0 0; V3 2 0 0;\n  P white V1 V2 V3;\ndefend;\n").err,
              "1 warning\n");
}

TEST(Lint, BadObjectFileIsAnError) {
    srtest::TempDir dir;
    Linted r = lint(dir, "define x\n  V1 0 0 0; V2 1 0 0;\n  P white V1 V2 V9;\ndefend;\n");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.lines.empty());
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), r.obj + ":3:17: error: undefined vertex 'V9' in object 'x'");
}

// What only the placed scene shows is refused as the renderers refuse it, not passed with
// warnings of its consequences (a vertex beyond their range; one placed there).
TEST(Lint, CoordinatesBeyondTheRenderersRangeAreAnError) {
    srtest::TempDir dir;
    Linted own = lint(dir, "define x\n  V1 0 0 0;\n  V2 1 0 0;\n  V3 0 1e151 0;\n  P white V1 V2 V3;\ndefend;\n");
    EXPECT_EQ(own.status, 2);
    EXPECT_TRUE(own.lines.empty());
    EXPECT_EQ(own.err.substr(0, own.err.find('\n')),
              own.obj + ":4:3: error: vertex 'V3' of 'x' has a coordinate of 1e+151, beyond the 1e+150 the renderers "
                        "compute with");
    Linted placed = lint(dir, std::string(kCube) + "define scene\n  call cube scale 1e151;\ndefend;\n");
    EXPECT_EQ(placed.status, 2);
    EXPECT_TRUE(placed.lines.empty());
    EXPECT_NE(placed.err.find("placed here, vertex"), std::string::npos) << placed.err;
}

TEST(Lint, BadUserFileIsAnError) {
    srtest::TempDir dir;
    Linted r = lint(dir, kCube, std::string(kUser) + "gloss -1\n");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.lines.empty());
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), r.user + ":3:7: error: 'gloss' must not be negative, found -1");
}

TEST(Lint, MissingFileIsAnError) {
    srtest::TempDir dir;
    srtest::RunResult run = srtest::run_program("lint", srtest::shell_quote(dir.file("none.obj")));
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.err.substr(0, run.err.find('\n')), dir.file("none.obj") + ":1:1: error: cannot open file: No such file or directory");
}

TEST(Lint, UsageErrorsAndHelp) {
    EXPECT_EQ(srtest::run_program("lint", "").status, 2);
    EXPECT_EQ(srtest::run_program("lint", "a.obj b.txt c").status, 2);
    srtest::RunResult help = srtest::run_program("lint", "--help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("Usage: lint"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--werror"), std::string::npos);
}

// ---- the checks as functions ----

TEST(LintChecks, MinSingularValue) {
    EXPECT_NEAR(sr::lint::min_singular_value(glm::dmat3(1.0)), 1.0, 1e-12);
    EXPECT_NEAR(sr::lint::min_singular_value(glm::dmat3(glm::dvec3(2, 0, 0), glm::dvec3(0, -0.5, 0),
                                                        glm::dvec3(0, 0, 3))),
                0.5, 1e-12);
    // A rotation after a non-uniform scale: the singular values stay the scale factors.
    const double c = std::cos(0.3), s = std::sin(0.3);
    const glm::dmat3 rot(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
    const glm::dmat3 scale(glm::dvec3(4, 0, 0), glm::dvec3(0, 0.25, 0), glm::dvec3(0, 0, 1));
    EXPECT_NEAR(sr::lint::min_singular_value(rot * scale * glm::transpose(rot)), 0.25, 1e-12);
    // Tiny and huge placements: MᵀM would underflow or overflow without rescaling.
    EXPECT_NEAR(sr::lint::min_singular_value(glm::dmat3(1e-300)) / 1e-300, 1.0, 1e-12);
    EXPECT_NEAR(sr::lint::min_singular_value(glm::dmat3(1e200)) / 1e200, 1.0, 1e-12);
}

TEST(LintChecks, TJunctionWorkLimitGivesANote) {
    sr::lint::RecordingLibrary rec;
    sr::parse_object_text(kCube, "cube.obj", rec);
    sr::lint::Thresholds t;
    t.t_junction_work = 3;
    std::vector<sr::lint::Diagnostic> out;
    const sr::Definition& d = rec.library().definitions()[0];
    sr::lint::check_t_junctions(d, std::vector<char>(d.polygon_count(), 1), t, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].kind, sr::lint::Diagnostic::Kind::Note);
    EXPECT_EQ(sr::lint::format(out[0]).rfind("cube.obj:1:1: note: T-junction check of 'cube' stopped after ", 0), 0u);
}
