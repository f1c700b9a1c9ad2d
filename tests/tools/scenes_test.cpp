// The figure scenes (scenes/): generated from the tools, they load, and render to pictures
// that show something.
#include <cstdlib>
#include <filesystem>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "sr/app/load.h"
#include "sr/geometry/flatten.h"
#include "support/test_support.h"

namespace {

const char* const figures[] = {"fig3", "fig4", "fig5", "fig6"};

std::string build_dir() { return std::filesystem::path(SR_BIN_DIR).parent_path().string(); }

int run_script(const std::string& script, const std::string& args, const srtest::TempDir& dir) {
    const std::string cmd = srtest::shell_quote(std::string(SR_SOURCE_DIR) + "/scenes/" + script) + " " +
                            srtest::shell_quote(build_dir()) + " " + args + " >" +
                            srtest::shell_quote(dir.file("script.out")) + " 2>" + srtest::shell_quote(dir.file("script.err"));
    return std::system(cmd.c_str());
}

// The fraction of pixels that differ from the background colour.
double covered(const sr::Image& img, const glm::vec3& background) {
    std::size_t n = 0;
    for (const glm::vec3& p : img.pixels) n += glm::length(p - background) > 0.02f;
    return static_cast<double>(n) / static_cast<double>(img.pixels.size());
}

double mean_luminance(const sr::Image& img) {
    double s = 0;
    for (const glm::vec3& p : img.pixels) s += sr::luminance(p);
    return s / static_cast<double>(img.pixels.size());
}

}  // namespace

TEST(ToolScenes, EveryFigureLoadsWithoutDegeneratePolygons) {
    srtest::TempDir dir;
    ASSERT_EQ(run_script("generate.sh", srtest::shell_quote(dir.file("out")), dir), 0) << srtest::read_text(dir.file("script.err"));
    for (const char* fig : figures) {
        const std::string folder = dir.file("out") + "/" + fig;
        sr::SceneInput in = sr::load_scene(folder + "/scene.obj", folder + "/user.txt", sr::Limits{});
        const sr::Scene flat = sr::flatten(in.scene);
        EXPECT_GT(flat.polygons.size(), 400u) << fig;
        EXPECT_EQ(flat.degenerate_polygons, 0u) << fig;
        // Every generated object is used: more placed copies than object files besides scene.obj.
        int objects = 0;
        for (const auto& e : std::filesystem::directory_iterator(folder))
            objects += e.path().extension() == ".obj" && e.path().filename() != "scene.obj";
        EXPECT_GE(objects, 4) << fig;
        EXPECT_GT(in.scene.placements().size(), static_cast<std::size_t>(objects)) << fig;
    }
}

TEST(ToolScenes, RenderFiguresScriptDrawsEachFigure) {
    srtest::TempDir dir;
    ASSERT_EQ(run_script("render-figures.sh", srtest::shell_quote(dir.file("out")) + " --size 160 120", dir), 0)
        << srtest::read_text(dir.file("script.err"));
    struct Expect {
        const char* fig;
        glm::vec3 background;
        double min_covered;
    };
    const Expect expects[] = {{"fig3", glm::vec3(0.0f), 0.05},
                              {"fig4", glm::vec3(0x10, 0x18, 0x28) / 255.0f, 0.3},
                              {"fig5", glm::vec3(0x00, 0x00, 0x10) / 255.0f, 0.3},
                              {"fig6", glm::vec3(0x18, 0x20, 0x30) / 255.0f, 0.4}};
    for (const Expect& e : expects) {
        const std::string png = dir.file("out") + "/" + e.fig + ".png";
        if (std::string(e.fig) == "fig6" && !srtest::file_exists(png)) {
            // Skipped only where raca is missing or failed, and then said so.
            EXPECT_NE(srtest::read_text(dir.file("script.err")).find("fig6"), std::string::npos);
            continue;
        }
        ASSERT_TRUE(srtest::file_exists(png)) << png;
        sr::Image img = srtest::read_image(png);
        EXPECT_EQ(img.width, 160);
        EXPECT_EQ(img.height, 120);
        EXPECT_GT(covered(img, e.background), e.min_covered) << e.fig;  // objects on screen
        // Not black, not washed out.
        EXPECT_GT(mean_luminance(img), std::string(e.fig) == "fig3" ? 0.02 : 0.12) << e.fig;
        EXPECT_LT(mean_luminance(img), 0.8) << e.fig;
        // Nothing touches the top edge: the objects are not cut off there.
        std::size_t top = 0;
        for (int x = 0; x < img.width; ++x) top += glm::length(img.at(x, 0) - e.background) > 0.02f;
        EXPECT_EQ(top, 0u) << e.fig;
    }
}
