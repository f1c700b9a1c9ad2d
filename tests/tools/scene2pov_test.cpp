// scene2pov: the shadow switch (the rest of its output is checked by bench/run.sh, which
// renders it with POV-Ray and compares).
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.h"

namespace {

std::size_t count_of(const std::string& text, const std::string& word) {
    std::size_t n = 0;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
    return n;
}

// Shadows by default and with --shadows; --no-shadows (raca's name) marks the mesh
// no_shadow; both together are a usage error (they used to be taken, the last winning).
TEST(ToolSceneToPov, ShadowsOnOffNotBoth) {
    srtest::TempDir dir;
    const std::string args = dir.write("s.obj", "define s V1 0 0 0; V2 1 0 0; V3 0 1 0; P red V1 V2 V3; defend;\n") +
                             " " + dir.write("u.txt", "eye 0 0 5\nlook 0 0 0\nlight 1 2 3 1\n");
    const srtest::RunResult plain = srtest::run_program("scene2pov", args);
    const srtest::RunResult on = srtest::run_program("scene2pov", args + " --shadows");
    const srtest::RunResult off = srtest::run_program("scene2pov", args + " --no-shadows");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(count_of(plain.out, "no_shadow"), 0u);
    EXPECT_EQ(on.out, plain.out);
    ASSERT_EQ(off.status, 0) << off.err;
    EXPECT_EQ(count_of(off.out, "  no_shadow\n"), 1u);
    const srtest::RunResult both = srtest::run_program("scene2pov", args + " --shadows --no-shadows");
    EXPECT_EQ(both.status, 2);
    EXPECT_TRUE(both.out.empty());
    EXPECT_EQ(both.err, "scene2pov: error: --shadows excludes --no-shadows (see scene2pov --help)\n");
}

}  // namespace
