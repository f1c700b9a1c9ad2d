// What the programs write (-o): the stored bytes of an ambient-lit wall at the intensity
// asked, mono and gamma, the formats by extension, and outputs that fail, clash or are
// folders, without touching an existing file (softgra end to end; the writer itself:
// image_test.cpp).
#include <gtest/gtest.h>

#include "image_bytes.h"
#include "scene_test_util.h"
#include "sr/app/image_file.h"
#include "sr/util/atomic_file.h"
#include "support/test_support.h"

namespace {

using scenetest::bytes_of;
using scenetest::folder_entries;

// --- through softgra: a white square filling the view, lit by ambient light only, so
// that every pixel has the intensity `ambient` (times the colour). ---

const char* const kWall = "define wall V1 -100 -100 0; V2 100 -100 0; V3 100 100 0; V4 -100 100 0;\n"
                          "  P white V1 V2 V3 V4; defend;\n";
const char* const kRedWall = "define wall V1 -100 -100 0; V2 100 -100 0; V3 100 100 0; V4 -100 100 0;\n"
                             "  P red V1 V2 V3 V4; defend;\n";

srtest::RunResult render(const srtest::TempDir& dir, const char* object, const std::string& ambient,
                         const std::string& out, const std::string& extra = "") {
    std::string obj = dir.write("wall.obj", object);
    std::string user = dir.write("u.txt", "eye 0 0 10\nlook 0 0 0\nsize 6 4\nambient " + ambient + "\n");
    return srtest::run_program("softgra", obj + " " + user + " -o " + dir.file(out) + " --quiet " + extra);
}

TEST(ProgramOutput, HalfIntensityStores128) {
    srtest::TempDir dir;
    srtest::RunResult r = render(dir, kWall, "0.5", "o.png");
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<int> b = bytes_of(dir.file("o.png"));
    ASSERT_EQ(b.size(), 6u * 4u * 3u);
    for (int v : b) ASSERT_EQ(v, 128);
}

TEST(ProgramOutput, ExactByteIntensityStoresThatByte) {
    srtest::TempDir dir;
    srtest::RunResult r = render(dir, kWall, "0.392156862745098", "o.png");  // 100/255
    ASSERT_EQ(r.status, 0) << r.err;
    for (int v : bytes_of(dir.file("o.png"))) ASSERT_EQ(v, 100);
}

TEST(ProgramOutput, ExrStoresTheIntensity) {
    srtest::TempDir dir;
    srtest::RunResult r = render(dir, kWall, "0.3", "o.exr");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const glm::vec3& p : srtest::read_image(dir.file("o.exr")).pixels) ASSERT_NEAR(p.g, 0.3f, 1e-6);
}

TEST(ProgramOutput, MonoOption) {
    srtest::TempDir dir;
    srtest::RunResult r = render(dir, kRedWall, "1", "o.png", "--mono");
    ASSERT_EQ(r.status, 0) << r.err;
    int ch = 0;
    std::vector<int> b = bytes_of(dir.file("o.png"), &ch);
    EXPECT_EQ(ch, 1);
    for (int v : b) ASSERT_EQ(v, 54);  // 0.2126 * 255
}

TEST(ProgramOutput, ImgFileIsP6OrP5WithMono) {
    srtest::TempDir dir;
    ASSERT_EQ(render(dir, kRedWall, "1", "c.img").status, 0);
    EXPECT_EQ(srtest::read_text(dir.file("c.img")).substr(0, 2), "P6");
    ASSERT_EQ(render(dir, kRedWall, "1", "m.img", "--mono").status, 0);
    EXPECT_EQ(srtest::read_text(dir.file("m.img")).substr(0, 2), "P5");
    ASSERT_EQ(render(dir, kRedWall, "1", "g.pgm").status, 0);
    int ch = 0;
    std::vector<int> b = bytes_of(dir.file("g.pgm"), &ch);
    EXPECT_EQ(ch, 1);
    EXPECT_EQ(b.front(), 54);
}

TEST(ProgramOutput, GammaOption) {
    srtest::TempDir dir;
    ASSERT_EQ(render(dir, kWall, "0.25", "o.png", "--gamma 2").status, 0);
    for (int v : bytes_of(dir.file("o.png"))) ASSERT_EQ(v, 128);
}

TEST(ProgramOutput, UnknownExtensionIsExitOneAndKeepsTheFile) {
    srtest::TempDir dir;
    dir.write("o.xyz", "keep me");
    srtest::RunResult r = render(dir, kWall, "0.5", "o.xyz");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(scenetest::first_line(r.err), "softgra: error: unknown output format '.xyz' for '" + dir.file("o.xyz") +
                                               "' (known: " + sr::output_format_list() + ")");
    EXPECT_EQ(srtest::read_text(dir.file("o.xyz")), "keep me");
}

TEST(ProgramOutput, MissingFolderIsExitOne) {
    srtest::TempDir dir;
    srtest::RunResult r = render(dir, kWall, "0.5", "nowhere/o.png");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(scenetest::first_line(r.err), "softgra: error: output folder '" + dir.file("nowhere") + "' does not exist");
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"u.txt", "wall.obj"}));
}

TEST(ProgramOutput, OutputThatIsAFolderIsExitOne) {
    srtest::TempDir dir;
    std::filesystem::create_directory(dir.file("o.png"));
    srtest::RunResult r = render(dir, kWall, "0.5", "o.png");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err, "softgra: error: cannot write '" + dir.file("o.png") + "': it is a folder\n");
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.png", "u.txt", "wall.obj"}));
}

// A folder without an extension, or with a slash at the end, is named as a folder (it
// used to be refused for its missing extension); '-' says images do not go to stdout.
TEST(ProgramOutput, AFolderOrADashAsOutputIsNamedAsSuch) {
    srtest::TempDir dir;
    std::filesystem::create_directory(dir.file("renders"));
    srtest::RunResult r = render(dir, kWall, "0.5", "renders");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "softgra: error: cannot write '" + dir.file("renders") + "': it is a folder\n");
    r = render(dir, kWall, "0.5", "renders/");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "softgra: error: cannot write '" + dir.file("renders/") + "': it is a folder\n");
    std::string why;
    EXPECT_FALSE(sr::check_output_name("-", why));
    EXPECT_EQ(why, "an image cannot be written to standard output ('-'): name a file, such as out.png");
}

// Two outputs of one run naming one file (by any spelling of its path) are a usage error:
// one would silently overwrite the other.
TEST(ProgramOutput, TwoOutputsOfOneRunMustDiffer) {
    srtest::TempDir dir;
    srtest::RunResult r = render(dir, kWall, "0.5", "o.png", "--stats-json " + dir.file("./o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "softgra: error: -o and --stats-json name the same file ('" + dir.file("./o.png") +
                         "'): one would overwrite the other\n");
    const std::string obj = dir.file("wall.obj"), user = dir.file("u.txt");
    std::filesystem::create_directory(dir.file("sub"));
    r = srtest::run_program("raca", obj + " " + user + " -o " + dir.file("o.png") + " --aa-map " + dir.file("sub/../o.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("-o and --aa-map name the same file"), std::string::npos) << r.err;
    r = srtest::run_program("raca", obj + " " + user + " -o " + dir.file("o.png") + " --aa-map " + dir.file("m.png") +
                                        " --stats-json " + dir.file("m.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--stats-json and --aa-map name the same file"), std::string::npos) << r.err;
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"sub", "u.txt", "wall.obj"}));
    // A symbolic link is another name: the write replaces the link, not its target.
    std::filesystem::create_symlink("o.png", dir.file("link.png"));
    r = srtest::run_program("raca", obj + " " + user + " -o " + dir.file("o.png") + " --aa-map " + dir.file("link.png"));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(std::filesystem::is_symlink(dir.file("link.png")));
    EXPECT_TRUE(sr::same_file(dir.file("o.png"), dir.file("sub/../o.png")));
    EXPECT_FALSE(sr::same_file(dir.file("o.png"), dir.file("link.png")));
    r = srtest::run_program("raca", obj + " " + user + " -o " + dir.file("o.png") + " --aa-map " + dir.file("m.png"));
    EXPECT_EQ(r.status, 0) << r.err;
    // compare-renderers' three outputs likewise.
    r = srtest::run_program("compare-renderers", obj + " " + user + " --runs 1 --heatmap " + dir.file("h.png") +
                                                     " --raca-out " + dir.file("h.png"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--heatmap and --raca-out name the same file"), std::string::npos) << r.err;
}

TEST(ProgramOutput, BadInputKeepsAnExistingOutput) {
    srtest::TempDir dir;
    dir.write("o.png", "previous image");
    srtest::RunResult r = render(dir, "define wall V1 0 0 0; defend", "0.5", "o.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(srtest::read_text(dir.file("o.png")), "previous image");
}

TEST(ProgramOutput, SuccessReplacesAnExistingOutput) {
    srtest::TempDir dir;
    dir.write("o.png", "previous image");
    ASSERT_EQ(render(dir, kWall, "0.5", "o.png").status, 0);
    EXPECT_EQ(bytes_of(dir.file("o.png")).front(), 128);
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"o.png", "u.txt", "wall.obj"}));
}

}  // namespace
