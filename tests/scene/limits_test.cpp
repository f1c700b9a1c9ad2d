// The limits that protect the machine (docs/scene-format.md): instance depth (--max-depth, default 64),
// polygons after flattening (--max-polygons, default 20 million), and the memory the
// flattened scene would take. Each is an input error found before memory is spent.
#include <cstdio>

#include <gtest/gtest.h>
#include "sr/geometry/flatten.h"

#include "scene_test_util.h"

namespace {

using scenetest::object_error;

// Object l0 is a triangle; each l<k> calls l<k-1> `fanout` times. One object per line.
std::string tower(int levels, int fanout, const char* leaf = "V1 0 0 0; V2 1 0 0; V3 0 1 0; P white V1 V2 V3;") {
    std::string s = std::string("define l0 ") + leaf + " defend;\n";
    for (int k = 1; k < levels; ++k) {
        s += "define l" + std::to_string(k);
        for (int i = 0; i < fanout; ++i) s += " call l" + std::to_string(k - 1) + " translate " + std::to_string(i) + " 0 0;";
        s += " defend;\n";
    }
    return s;
}

TEST(Limits, TenCallsTwelveDeepIsRefused) {
    // 10^11 polygons: the count is known from the definitions, before anything is allocated.
    EXPECT_EQ(object_error(tower(12, 10)),
              "test.obj:12:1: error: object 'l11' has 100000000000 polygons after flattening, more than the limit "
              "20000000 (--max-polygons)");
}

TEST(Limits, CountBeyond64BitsIsRefused) {
    EXPECT_EQ(object_error(tower(30, 10)),
              "test.obj:30:1: error: object 'l29' has more than 2^64 polygons after flattening, more than the limit "
              "20000000 (--max-polygons)");
}

TEST(Limits, PolygonLimitIsSettable) {
    sr::Limits small;
    small.max_polygons = 1000;
    EXPECT_EQ(object_error(tower(4, 10), small), "no error");  // exactly 1000
    EXPECT_EQ(object_error(tower(4, 10) + "define more call l3; call l0; defend;\n", small),
              "test.obj:5:1: error: object 'more' has 1001 polygons after flattening, more than the limit 1000 "
              "(--max-polygons)");
    sr::Limits large;
    large.max_polygons = 1000000;
    sr::ObjectLibrary lib(large);
    sr::parse_object_text(tower(7, 10), "test.obj", lib);  // 10^6
    EXPECT_EQ(sr::flatten(lib).polygons.size(), 1000000u);
}

TEST(Limits, OnlyTheRootsCountMatters) {
    // A huge object that is defined but not rendered costs nothing.
    EXPECT_EQ(object_error(tower(12, 10) + "define scene call l2; defend;\n"), "no error");
}

TEST(Limits, CopiesOfEmptyObjectsAreRefused) {
    // No polygons to count, but 10^9 copies: the memory they would take is refused.
    std::string text = tower(10, 10, "V1 0 0 0;") + "define scene V1 0 0 0; V2 1 0 0; V3 0 1 0; P white V1 V2 V3; call l9; defend;\n";
    std::string e = object_error(text);
    EXPECT_TRUE(e.starts_with("test.obj:11:1: error: object 'scene' would take ")) << e;
    EXPECT_NE(e.find("1111111112 copies"), std::string::npos) << e;
    // 10^10 copies do not even have 32-bit indices.
    text = tower(11, 10, "V1 0 0 0;") + "define scene V1 0 0 0; V2 1 0 0; V3 0 1 0; P white V1 V2 V3; call l10; defend;\n";
    EXPECT_EQ(object_error(text), "test.obj:12:1: error: object 'scene' is too large to place (11111111112 copies, more "
                                  "than 2^32)");
}

TEST(Limits, UnusedVerticesAreRefused) {
    // 10^5 polygons (under the polygon limit) but 10^9 vertices.
    std::string leaf;
    for (int i = 0; i < 10000; ++i) {
        const std::string n = std::to_string(i);
        leaf.append("V").append(n).append(" 0 0 ").append(n).append(";");
    }
    leaf += " P white V0 V1 V2;";
    std::string e = object_error(tower(6, 10, leaf.c_str()));
    EXPECT_TRUE(e.starts_with("test.obj:6:1: error: object 'l5' would take ")) << e;
    EXPECT_NE(e.find("(1000000000 vertices, "), std::string::npos) << e;
}

TEST(Limits, MemoryBudgetIsSettable) {
    sr::Limits tight;
    // The copies' matrices do not fit...
    tight.max_bytes = 10000;
    std::string e = object_error(tower(3, 10), tight);  // 100 polygons
    EXPECT_EQ(e, "test.obj:3:1: error: object 'l2' would take 0 MiB placed (3 vertices stored, 111 copies), more than "
                 "the 0 MiB allowed");
    // ... or they do, but their world-space copy does not.
    tight.max_bytes = 30000;
    e = object_error(tower(3, 10), tight);
    EXPECT_EQ(e, "test.obj:3:1: error: object 'l2' would take 0 MiB after flattening (300 vertices, 111 copies), more "
                 "than the 0 MiB allowed");
    tight.max_bytes = 1 << 20;
    EXPECT_EQ(object_error(tower(3, 10), tight), "no error");
}

TEST(Limits, DepthLimitDefault64) {
    // l0 has depth 1, l<k> depth k+1: l63 is 64 deep (allowed), l64 is 65 deep.
    EXPECT_EQ(object_error(tower(64, 1)), "no error");
    EXPECT_EQ(object_error(tower(65, 1)),
              "test.obj:65:12: error: instances nested 65 deep, more than the limit 64 (--max-depth)");
}

TEST(Limits, DepthLimitIsSettable) {
    sr::Limits l;
    l.max_depth = 3;
    EXPECT_EQ(object_error(tower(3, 2), l), "no error");
    EXPECT_EQ(object_error(tower(4, 2), l),
              "test.obj:4:11: error: instances nested 4 deep, more than the limit 3 (--max-depth)");
    l.max_depth = 1;  // no calls at all
    EXPECT_EQ(object_error("define a V1 0 0 0; V2 1 0 0; V3 0 1 0; P white V1 V2 V3; defend;\n", l), "no error");
    EXPECT_EQ(object_error(tower(2, 1), l),
              "test.obj:2:11: error: instances nested 2 deep, more than the limit 1 (--max-depth)");
}

TEST(Limits, DepthIsTheLongestChainNotTheNumberOfCalls) {
    sr::Limits l;
    l.max_depth = 2;
    // 50 calls, all one level deep.
    EXPECT_EQ(object_error(tower(2, 50), l), "no error");
    // The deep branch is refused even when it is not the first call.
    std::string text = tower(2, 1) + "define b call l0; call l1; defend;\n";
    EXPECT_EQ(object_error(text, l), "test.obj:3:19: error: instances nested 3 deep, more than the limit 2 (--max-depth)");
}

// --- through softgra ---

TEST(ProgramLimits, TenCallsTwelveDeepIsBadInput) {
    scenetest::expect_softgra_input_error(
        tower(12, 10), scenetest::kGoodUser,
        "{obj}:12:1: error: object 'l11' has 100000000000 polygons after flattening, more than the limit "
        "20000000 (--max-polygons)");
}

TEST(ProgramLimits, MaxDepthOption) {
    scenetest::expect_softgra_input_error(
        tower(4, 1), scenetest::kGoodUser,
        "{obj}:3:11: error: instances nested 3 deep, more than the limit 2 (--max-depth)", "--max-depth 2");
    srtest::TempDir dir;
    std::string obj = dir.write("s.obj", tower(4, 1));
    std::string user = dir.write("u.txt", scenetest::kGoodUser);
    srtest::RunResult r = srtest::run_program("softgra", obj + " " + user + " -o " + dir.file("o.png") + " --max-depth 4");
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST(ProgramLimits, MaxPolygonsOption) {
    scenetest::expect_softgra_input_error(
        tower(3, 3), scenetest::kGoodUser,
        "{obj}:3:1: error: object 'l2' has 9 polygons after flattening, more than the limit 8 (--max-polygons)",
        "--max-polygons 8");
    srtest::TempDir dir;
    std::string obj = dir.write("s.obj", tower(3, 3));
    std::string user = dir.write("u.txt", scenetest::kGoodUser);
    srtest::RunResult r =
        srtest::run_program("softgra", "--max-polygons 9 " + obj + " " + user + " -o " + dir.file("o.png") + " --stats");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\npolygons: 9\n"), std::string::npos) << r.out;
}

// --max-placed bounds the placed polygons in raca with any --accel: with bvh, where
// --max-polygons counts the stored ones (one triangle here), and with spheres, which
// makes every copy (it used to be ignored there).
TEST(ProgramLimits, MaxPlacedOption) {
    srtest::TempDir dir;
    const std::string obj = dir.write("s.obj", tower(3, 3)), user = dir.write("u.txt", scenetest::kGoodUser);
    for (const char* accel : {"bvh", "spheres"}) {
        const std::string args = obj + " " + user + " -o " + dir.file("o.png") + " --accel " + accel + " --max-placed ";
        srtest::RunResult r = srtest::run_program("raca", args + "8");
        EXPECT_EQ(r.status, 2) << accel;
        EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
                  obj + ":3:1: error: object 'l2' places 9 polygons, more than the limit 8 (--max-placed)")
            << accel;
        EXPECT_FALSE(srtest::file_exists(dir.file("o.png"))) << accel;
        r = srtest::run_program("raca", args + "9 --max-polygons " + (accel == std::string("bvh") ? "1" : "9"));
        EXPECT_EQ(r.status, 0) << accel << ": " << r.err;
        std::remove(dir.file("o.png").c_str());
    }
}

TEST(ProgramLimits, BadLimitValuesAreUsageErrors) {
    srtest::TempDir dir;
    std::string obj = dir.write("s.obj", tower(2, 1));
    std::string user = dir.write("u.txt", scenetest::kGoodUser);
    for (const char* opt : {"--max-depth 0", "--max-depth -3", "--max-depth x", "--max-polygons lots"}) {
        srtest::RunResult r = srtest::run_program("softgra", obj + " " + user + " -o " + dir.file("o.png") + " " + opt);
        EXPECT_EQ(r.status, 2) << opt << ": " << r.err;
        EXPECT_FALSE(srtest::file_exists(dir.file("o.png"))) << opt;
    }
}

}  // namespace
