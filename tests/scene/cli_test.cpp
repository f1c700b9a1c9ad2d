// The command line shared by softgra and raca (src/render/cli.cpp): option order,
// --size, usage errors (exit 2), --help and --version, --stats, and that both renderers
// report bad input the same way.
#include <gtest/gtest.h>

#include "scene_test_util.h"

namespace {

using scenetest::first_line;
using srtest::run_program;

const char* const kTwoPolygons = "define a V1 -1 -1 0; V2 1 -1 0; V3 0 1 0; V4 2 -1 0;\n"
                                 "  P white V1 V2 V3;\n  P red V1 V2 V4;\ndefend;\n";  // the second has zero area

struct Files {
    srtest::TempDir dir;
    std::string obj = dir.write("s.obj", kTwoPolygons);
    std::string user = dir.write("u.txt", "eye 0 0 10\nlook 0 0 0\nsize 8 6\nlight 5 5 5 1\n");
    std::string out = dir.file("o.png");
};

TEST(Cli, OptionsBeforeAndAfterPositionals) {
    Files f;
    srtest::RunResult r = run_program("softgra", "--quiet -o " + f.out + " --size 5 3 " + f.obj + " --aa none " + f.user);
    ASSERT_EQ(r.status, 0) << r.err;
    sr::Image img = srtest::read_image(f.out);
    EXPECT_EQ(img.width, 5);
    EXPECT_EQ(img.height, 3);
    // Between the positionals too; a two-valued option takes exactly two.
    r = run_program("softgra", f.obj + " --size 4 2 " + f.user + " -o " + f.out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(srtest::read_image(f.out).width, 4);
}

TEST(Cli, SizeComesFromTheUserFileUnlessOverridden) {
    Files f;
    ASSERT_EQ(run_program("softgra", f.obj + " " + f.user + " -o " + f.out).status, 0);
    EXPECT_EQ(srtest::read_image(f.out).width, 8);
    EXPECT_EQ(srtest::read_image(f.out).height, 6);
    ASSERT_EQ(run_program("softgra", f.obj + " " + f.user + " --output " + f.out + " --size 3 7").status, 0);
    EXPECT_EQ(srtest::read_image(f.out).width, 3);
    EXPECT_EQ(srtest::read_image(f.out).height, 7);
}

TEST(Cli, StatsCountPolygonsAndDegenerateOnes) {
    Files f;
    srtest::RunResult r = run_program("softgra", f.obj + " " + f.user + " -o " + f.out + " --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("polygons: 2\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("polygons.degenerate: 1\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("width: 8\n"), std::string::npos) << r.out;
    // Without --stats, nothing on stdout.
    r = run_program("softgra", f.obj + " " + f.user + " -o " + f.out);
    EXPECT_EQ(r.out, "");
}

TEST(Cli, UsageErrorsExitTwo) {
    Files f;
    const std::string ok = f.obj + " " + f.user;
    for (const std::string& args : {ok,                                   // no -o
                                    f.obj + " -o " + f.out,               // no user file
                                    ok + " -o " + f.out + " --bogus",     // unknown option
                                    ok + " -o " + f.out + " --size 0 5",  // not positive
                                    ok + " -o " + f.out + " --size 5",    // one value
                                    ok + " -o " + f.out + " --gamma 0",
                                    ok + " -o " + f.out + " --threads -2",
                                    ok + " -o " + f.out + " --max-polygons -1",
                                    ok + " -o " + f.out + " extra"}) {
        srtest::RunResult r = run_program("softgra", args);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
        EXPECT_TRUE(first_line(r.err).starts_with("softgra: error: ")) << args << "\n" << r.err;
        EXPECT_FALSE(srtest::file_exists(f.out)) << args;
    }
}

TEST(Cli, SizeOptionTooLargeForMemory) {
    Files f;
    srtest::RunResult r = run_program("softgra", f.obj + " " + f.user + " -o " + f.out + " --size 1048576 1048576");
    EXPECT_EQ(r.status, 1);  // more than the machine holds: not a usage error
    EXPECT_EQ(first_line(r.err), "softgra: error: image size 1048576x1048576 is too large for this machine's memory");
    EXPECT_FALSE(srtest::file_exists(f.out));
}

TEST(Cli, HelpAndVersion) {
    srtest::RunResult r = run_program("softgra", "--help");
    EXPECT_EQ(r.status, 0);
    for (const char* opt : {"--output", "--size", "--max-depth", "--max-polygons", "--mono", "--shading"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
    r = run_program("softgra", "--version");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, std::string("softgra ") + SR_VERSION + "\n");
}

TEST(Cli, RacaReportsInputErrorsTheSameWay) {
    // The loading and the error report are shared: raca must print the same headline.
    srtest::TempDir dir;
    std::string obj = dir.write("s.obj", "define a\n  V1 0 0 0; V2 1 0 0;\n  P red V1 V2 V9;\ndefend;\n");
    std::string user = dir.write("u.txt", scenetest::kGoodUser);
    for (const char* program : {"softgra", "raca"}) {
        srtest::RunResult r = run_program(program, obj + " " + user + " -o " + dir.file("o.png") + " --quiet");
        EXPECT_EQ(r.status, 2) << program;
        EXPECT_EQ(first_line(r.err), obj + ":3:15: error: undefined vertex 'V9' in object 'a'") << program;
        EXPECT_FALSE(srtest::file_exists(dir.file("o.png"))) << program;
    }
}

}  // namespace
