// Inputs read once, from files, pipes, FIFOs and standard input, and inputs that never
// end: refused at the first byte their format forbids, or at --max-file-bytes.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include <gtest/gtest.h>

#include "sr/file/mesh_import.h"
#include "support/test_support.h"

namespace {

const char* const kScene = "define tri V1 -1 -1 0; V2 1 -1 0; V3 0 1 0; P white V1 V2 V3; defend;\n";
const char* const kUser = "eye 0 0 5\nlook 0 0 0\nsize 16 12\nambient 0.5\n";

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// A command run with a time limit: `timeout` ends it with status 124 if it hangs.
srtest::RunResult run_bounded(const std::string& command, int seconds = 20) {
    return srtest::run_command("timeout " + std::to_string(seconds) + " " + command);
}

TEST(ReadOnce, SceneFromAFifo) {
    srtest::TempDir dir;
    const std::string scene = dir.write("scene.obj", kScene), user = dir.write("user.txt", kUser);
    const std::string fifo = dir.file("ff");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto t0 = std::chrono::steady_clock::now();
    const srtest::RunResult r = run_bounded("sh -c 'cat " + scene + " > " + fifo + " & exec " +
                                            srtest::program_path("softgra") + " " + fifo + " " + user + " -o " +
                                            dir.file("x.png") + " --quiet'");
    EXPECT_EQ(r.status, 0) << r.err;  // it used to block for ever (the file was opened twice)
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10);
    EXPECT_TRUE(srtest::file_exists(dir.file("x.png")));
}

TEST(ReadOnce, SceneAndUserFileFromAPipe) {
    srtest::TempDir dir;
    const std::string scene = dir.write("scene.obj", kScene), user = dir.write("user.txt", kUser);
    for (const char* name : {"-", "/dev/stdin"}) {
        const srtest::RunResult a = run_bounded("sh -c 'cat " + scene + " | " + srtest::program_path("raca") + " " +
                                                name + " " + user + " -o " + dir.file("a.png") + " --quiet'");
        EXPECT_EQ(a.status, 0) << name << ": " << a.err;  // /dev/stdin used to define nothing
        const srtest::RunResult b = run_bounded("sh -c 'cat " + user + " | " + srtest::program_path("softgra") + " " +
                                                scene + " " + name + " -o " + dir.file("b.png") + " --quiet'");
        EXPECT_EQ(b.status, 0) << name << ": " << b.err;
    }
    // Both from one standard input cannot be.
    const srtest::RunResult both = srtest::run_program("softgra", "- - -o " + dir.file("c.png"), kScene);
    EXPECT_EQ(both.status, 2);
    EXPECT_EQ(both.err, "softgra: error: standard input ('-') can be the object file or the user file, not both\n");
}

TEST(ReadOnce, ErrorsInStandardInputNameIt) {
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    const srtest::RunResult r = srtest::run_program("softgra", "- " + user + " -o " + dir.file("x.png"),
                                                    "define a\n  V1 0 0;\ndefend;\n");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r.err), "<stdin>:2:9: error: vertex 'V1' needs 3 coordinates, found 2");
}

// Endless inputs are refused at once, at their first byte (a NUL): they used to be read to
// 4.3 GB first.
TEST(EndlessInput, DevZeroAsObjectUserOrIncludedFile) {
    srtest::TempDir dir;
    const std::string scene = dir.write("scene.obj", kScene), user = dir.write("user.txt", kUser);
    const std::string includer = dir.write("inc.obj", "include \"/dev/zero\";\n");
    const std::string out = " -o " + dir.file("x.png");
    struct Case {
        std::string args, headline;
    };
    for (const Case& c : {Case{"/dev/zero " + user, "/dev/zero:1:1: error: unexpected NUL byte (this is not a text file)"},
                          Case{scene + " /dev/zero", "/dev/zero:1:1: error: unexpected NUL byte (this is not a text file)"},
                          Case{includer + " " + user, "/dev/zero:1:1: error: unexpected NUL byte (this is not a text file)"}}) {
        const auto t0 = std::chrono::steady_clock::now();
        const srtest::RunResult r = run_bounded(srtest::program_path("softgra") + " " + c.args + out);
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_EQ(first_line(r.err), c.headline) << c.args;
        EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5) << c.args;
    }
    const srtest::RunResult lint = run_bounded(srtest::program_path("lint") + " /dev/zero");
    EXPECT_EQ(lint.status, 2);  // it used to end in std::bad_alloc after 39 s
    EXPECT_EQ(first_line(lint.err), "/dev/zero:1:1: error: unexpected NUL byte (this is not a text file)");
    EXPECT_FALSE(srtest::file_exists(dir.file("x.png")));
}

TEST(EndlessInput, DevUrandomIsRefusedAtOnce) {
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    const auto t0 = std::chrono::steady_clock::now();
    const srtest::RunResult r = run_bounded(srtest::program_path("raca") + " /dev/urandom " + user + " -o " + dir.file("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r.err).rfind("/dev/urandom:", 0), 0u) << r.err;
    EXPECT_NE(first_line(r.err).find(": error: "), std::string::npos) << r.err;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5);
}

TEST(EndlessInput, ABinaryStlStreamStopsAtItsFirstNonFiniteFacet) {
    // A stream that looks like binary STL announces its length (here 500 MB): it is read
    // no further than its first facet with a coordinate that is not a number, so random
    // bytes that happen to look like STL end within their first facets (a NaN or infinity
    // is one float in 256 of them) instead of being read to the announced length.
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    std::string stl(80, 'x');
    const std::uint32_t facets = 10'000'000;
    stl.append(reinterpret_cast<const char*>(&facets), 4);
    auto facet = [&](float x) {
        const float f[12] = {0, 0, 1, x, 0, 0, 1, 0, 0, 0, 1, 0};
        stl.append(reinterpret_cast<const char*>(f), sizeof f);
        stl.append(2, '\0');
    };
    facet(0);
    facet(0);
    facet(std::nanf(""));
    const std::string file = dir.write("nan.stl", stl);
    const auto t0 = std::chrono::steady_clock::now();
    const srtest::RunResult r =
        run_bounded("sh -c 'cat " + file + " /dev/zero | " + srtest::program_path("raca") + " - " + user + " -o " + dir.file("x.png") + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r.err), "<stdin>:1:1: error: facet 3 has a vertex coordinate that is not a finite number (binary STL)");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5);
    EXPECT_FALSE(srtest::file_exists(dir.file("x.png")));
}

TEST(EndlessInput, AMeshTooLargeToImportIsALocatedLimit) {
    // Assimp holds some 8 bytes per byte of a binary mesh: a 40 MiB PLY that goes to Assimp
    // (its vertices have a colour) under a 600 MB address-space limit is refused before
    // Assimp allocates (it ended in std::bad_alloc, reported as "not a mesh"). A binary STL
    // of the same size is read by our own reader, in far less: it renders.
#if SRTEST_UNDER_SANITIZER
    GTEST_SKIP() << "a sanitizer reserves more address space than an address-space limit allows";
#else
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    auto run = [&](const std::string& mesh) {
        return srtest::run_command("ulimit -v 600000; exec " + srtest::program_path("raca") + " " + mesh + " " + user +
                                   " -o " + dir.file("x.png"));
    };
    const std::uint32_t vertices = 3'300'000;
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices) +
                      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float xyz[3] = {0, 0, 0};
    std::string vertex(reinterpret_cast<const char*>(xyz), sizeof xyz);
    vertex.push_back('\x7f');
    for (std::uint32_t i = 0; i < vertices; ++i) ply += vertex;
    const std::int32_t face[3] = {0, 1, 2};
    ply.push_back('\3');
    ply.append(reinterpret_cast<const char*>(face), sizeof face);
    const std::string big_ply = dir.write("big.ply", ply);
    srtest::RunResult r = run(big_ply);
    if (sr::mesh_import_available()) {
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(first_line(r.err).rfind(big_ply + ":1:1: error: a mesh of 40 MiB needs about 327 MiB to import, more than the ", 0), 0u)
            << r.err;
        EXPECT_FALSE(srtest::file_exists(dir.file("x.png")));
    }
    const std::uint32_t facets = 800'000;
    std::string stl(80, 'x');
    stl.append(reinterpret_cast<const char*>(&facets), 4);
    const float f[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::string one(reinterpret_cast<const char*>(f), sizeof f);
    one.append(2, '\0');
    for (std::uint32_t i = 0; i < facets; ++i) stl += one;
    r = run(dir.write("big.stl", stl));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(srtest::file_exists(dir.file("x.png")));
#endif
}

TEST(EndlessInput, AnErrorOnAVeryLongLineEchoesAWindowOfIt) {
    // A 2 MB line with its error at the end: the echo is a window around the column, not
    // the line (a 200 MB line used to print 419 MB of stderr).
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    const std::string line = "define a V1 0 0 0; V2 1 0 0; V3 0 1 0; P red V1 V2 V3;" + std::string(2'000'000, ' ') + "P red V1 V2 V9; defend;\n";
    const std::string scene = dir.write("long.obj", line);
    const srtest::RunResult r = srtest::run_program("raca", scene + " " + user + " -o " + dir.file("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r.err).rfind(scene + ":1:", 0), 0u) << first_line(r.err);
    EXPECT_NE(first_line(r.err).find("V9"), std::string::npos) << first_line(r.err);
    EXPECT_LT(r.err.size(), 1200u) << "the echo is bounded";
}

TEST(EndlessInput, MaxFileBytes) {
    srtest::TempDir dir;
    const std::string scene = dir.write("scene.obj", kScene), user = dir.write("user.txt", kUser);
    const srtest::RunResult file = srtest::run_program("softgra", scene + " " + user + " -o " + dir.file("x.png") +
                                                                    " --max-file-bytes 60");
    EXPECT_EQ(file.status, 2);
    EXPECT_EQ(first_line(file.err), scene + ":1:1: error: file of " + std::to_string(std::string(kScene).size()) +
                                        " bytes is larger than the limit of 60 bytes (--max-file-bytes)");
    // From a stream that never ends: stopped at the limit.
    const srtest::RunResult stream = run_bounded("sh -c 'yes \"// a comment\" | " + srtest::program_path("softgra") +
                                                 " - " + user + " -o " + dir.file("x.png") + " --max-file-bytes 100000'");
    EXPECT_EQ(stream.status, 2);
    EXPECT_EQ(first_line(stream.err),
              "<stdin>:1:1: error: input is larger than the limit of 100000 bytes (--max-file-bytes)");
    const srtest::RunResult fine = srtest::run_program("softgra", scene + " " + user + " -o " + dir.file("x.png") +
                                                                    " --max-file-bytes " + std::to_string(std::string(kScene).size()));
    EXPECT_EQ(fine.status, 0) << fine.err;
}

// Control bytes are errors anywhere in a text input, comments included (as the docs say);
// other bytes (UTF-8 or not) may stand in comments.
TEST(TextInput, ControlBytesInCommentsAreErrorsOtherBytesAreNot) {
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    const std::string nul = dir.write("nul.obj", std::string("// a comment \0 with a NUL\n", 26) + kScene);
    const srtest::RunResult a = srtest::run_program("softgra", nul + " " + user + " -o " + dir.file("x.png"));
    EXPECT_EQ(a.status, 2);
    EXPECT_EQ(first_line(a.err), nul + ":1:14: error: unexpected NUL byte (this is not a text file)");
    const std::string latin1 = dir.write("latin1.obj", "// caf\xE9 \xFF\xFE\n" + std::string(kScene));
    const srtest::RunResult b = srtest::run_program("softgra", latin1 + " " + user + " -o " + dir.file("x.png"));
    EXPECT_EQ(b.status, 0) << b.err;
}

TEST(Includes, SymbolicLinkLoopSaysSo) {
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    std::filesystem::create_symlink(dir.file("loop.obj"), dir.file("loop.obj"));
    const std::string main = dir.write("main.obj", "include \"loop.obj\";\n" + std::string(kScene));
    const srtest::RunResult r = srtest::run_program("softgra", main + " " + user + " -o " + dir.file("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r.err), main + ":1:9: error: cannot open included file '" + dir.file("loop.obj") +
                                     "': Too many levels of symbolic links");
}

TEST(Includes, HardLinkedSelfIncludeIsACycleAtOnce) {
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", kUser);
    const std::string a = dir.write("a.obj", "include \"b.obj\";\n" + std::string(kScene));
    std::filesystem::create_hard_link(a, dir.file("b.obj"));
    const srtest::RunResult r = srtest::run_program("softgra", a + " " + user + " -o " + dir.file("x.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r.err), a + ":1:9: error: include cycle: a.obj -> b.obj");
}

TEST(Meshes, BinaryMeshFromAPipe) {
    const std::string stl = "/usr/share/assimp/models/STL/Spider_binary.stl";
    if (!sr::mesh_import_available() || !srtest::file_exists(stl)) GTEST_SKIP() << "needs Assimp and its test models";
    srtest::TempDir dir;
    const std::string user = dir.write("user.txt", "eye 0 0 20\nlook 0 0 0\nsize 16 12\n");
    const srtest::RunResult file = srtest::run_program("softgra", stl + " " + user + " -o " + dir.file("a.png") + " --stats");
    ASSERT_EQ(file.status, 0) << file.err;
    const srtest::RunResult pipe = run_bounded("sh -c 'cat " + stl + " | " + srtest::program_path("softgra") + " - " +
                                               user + " -o " + dir.file("b.png") + " --stats'");
    ASSERT_EQ(pipe.status, 0) << pipe.err;
    auto polygons = [](const std::string& stats) { return stats.substr(stats.find("\npolygons: "), 20); };
    EXPECT_EQ(polygons(pipe.out), polygons(file.out));
    EXPECT_TRUE(srtest::read_text(dir.file("a.png")).size() > 0);
}

}  // namespace
