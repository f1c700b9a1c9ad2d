// The renders of tests/reference/cases.txt — bench and figure scenes in every mode — must
// keep their exact bits (hashes.txt, recorded by make.sh from the build before the engine
// work): the engines may get faster, never different.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace {

std::string field(const std::string& stats, const std::string& key) {
    const std::size_t at = stats.find("\n" + key + ": ");
    if (at == std::string::npos) return "";
    const std::size_t from = at + key.size() + 3;
    return stats.substr(from, stats.find('\n', from) - from);
}

TEST(Reference, RendersAsRecorded) {
    const std::string here = std::string(SR_SOURCE_DIR) + "/tests/reference";
    srtest::TempDir dir;
    const srtest::RunResult scenes = srtest::run_command(std::string(SR_SOURCE_DIR) + "/bench/make-scenes.sh " +
                                                         SR_BIN_DIR "/.. " + dir.file("bench") + " && " + SR_SOURCE_DIR +
                                                         "/scenes/generate.sh " SR_BIN_DIR "/.. " + dir.file("figs"));
    ASSERT_EQ(scenes.status, 0) << scenes.err;
    std::ifstream hashes(here + "/hashes.txt");
    ASSERT_TRUE(hashes) << "no tests/reference/hashes.txt";
    int checked = 0;
    for (std::string line; std::getline(hashes, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream in(line.substr(0, line.find(" = ")));
        std::string scene, renderer, options, word;
        in >> scene >> renderer;
        while (in >> word) options += " " + word;
        const std::string want = line.substr(line.find(" = ") + 3);
        const std::string folder = dir.file((scene.back() == 'k' || scene == "1m" ? "bench/" : "figs/") + scene);
        const srtest::RunResult r = srtest::run_program(
            renderer, folder + "/scene.obj " + folder + "/user.txt -o " + dir.file("x.ppm") + " --size 160 120 --threads 2 --quiet --stats" + options);
        ASSERT_EQ(r.status, 0) << line << "\n" << r.err;
        const std::string got = field("\n" + r.out, "hash.image");
        EXPECT_EQ("\n" + got, "\n" + want) << line;  // each hash on a line of its own
        ++checked;
    }
    EXPECT_GE(checked, 29);
}

}  // namespace
