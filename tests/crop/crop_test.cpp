// --crop: a window of the image, rendered alone, has the same bits as those pixels of the
// full render, in every mode of both renderers, with antialiasing at the window's border;
// and tiles rendered by GNU parallel and merged by oiiotool equal the full render.
#include <cstring>

#include <gtest/gtest.h>

#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;
using sr::PixelWindow;
using sr::raca::Antialias;
using sr::softgra::Shading;

constexpr int kW = 64, kH = 48;

// Windows that start and end mid-band (bands are 8 rows), one pixel, one column, one row,
// the bottom-right corner, and the whole image.
const PixelWindow kWindows[] = {{13, 7, 41, 30}, {0, 0, kW, kH}, {63, 47, 64, 48}, {5, 0, 6, kH},
                                {0, 9, kW, 10},  {31, 21, 33, 23}, {40, 25, kW, kH}};

/// How many of the window's pixels differ in any bit from the full image's.
int differing(const sr::Image& full, const sr::Image& part, const PixelWindow& w) {
    EXPECT_EQ(part.width, w.width());
    EXPECT_EQ(part.height, w.height());
    if (part.width != w.width() || part.height != w.height()) return w.width() * w.height();
    int bad = 0;
    for (int y = 0; y < w.height(); ++y)
        for (int x = 0; x < w.width(); ++x)
            bad += std::memcmp(&part.at(x, y), &full.at(w.x0 + x, w.y0 + y), sizeof(glm::vec3)) != 0;
    return bad;
}

const sr::PlacedScene& scene() {
    static const sr::PlacedScene s = srtest::placed_from_text(cube_on_checker().text());
    return s;
}
const sr::UserSettings& user() {
    static const sr::UserSettings u = srtest::user_from_text(cube_on_checker_view().text());
    return u;
}

struct SoftCase {
    const char* name;
    Shading shading;
    int supersample;
    bool wireframe;
};

std::ostream& operator<<(std::ostream& os, const SoftCase& c) { return os << c.name; }

class SoftgraCrop : public ::testing::TestWithParam<SoftCase> {};

TEST_P(SoftgraCrop, WindowEqualsFullRender) {
    sr::softgra::Options o = soft_opts(GetParam().shading, GetParam().supersample);
    o.wireframe = GetParam().wireframe;
    const sr::Image full = sr::softgra::render(scene(), user(), kW, kH, o);
    for (const PixelWindow& w : kWindows) {
        for (int threads : {1, 2}) {
            o.window = w;
            o.threads = threads;
            EXPECT_EQ(differing(full, sr::softgra::render(scene(), user(), kW, kH, o), w), 0)
                << "window " << w.x0 << " " << w.y0 << " " << w.x1 << " " << w.y1 << ", threads " << threads;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, SoftgraCrop,
                         ::testing::Values(SoftCase{"flat", Shading::Flat, 1, false},
                                           SoftCase{"gouraud3x3", Shading::Gouraud, 3, false},
                                           SoftCase{"phong3x3", Shading::Phong, 3, false},
                                           SoftCase{"phong", Shading::Phong, 1, false},
                                           SoftCase{"wire3x3", Shading::Flat, 3, true},
                                           SoftCase{"wire", Shading::Flat, 1, true}),
                         [](const auto& info) { return std::string(info.param.name); });

struct RacaCase {
    const char* name;
    Antialias aa;
    int depth;
};

std::ostream& operator<<(std::ostream& os, const RacaCase& c) { return os << c.name; }

class RacaCrop : public ::testing::TestWithParam<RacaCase> {};

TEST_P(RacaCrop, WindowEqualsFullRender) {
    sr::raca::Options o = raca_opts(GetParam().aa);
    o.depth = GetParam().depth;
    o.samples = 2;
    o.threshold = 0.05;
    std::vector<int> full_depths;
    sr::raca::Counts counts;
    const sr::Image full = sr::raca::render(scene(), user(), kW, kH, o, &counts, &full_depths);
    if (GetParam().aa == Antialias::Adaptive || GetParam().aa == Antialias::Refine) {
        ASSERT_GT(counts.work[sr::raca::Count::PixelsSubdivided], 50u);  // the borders do subdivide
    }
    for (const PixelWindow& w : kWindows) {
        for (int threads : {1, 2}) {
            o.window = w;
            o.threads = threads;
            std::vector<int> depths;
            const sr::Image part = sr::raca::render(scene(), user(), kW, kH, o, nullptr, &depths);
            EXPECT_EQ(differing(full, part, w), 0)
                << "window " << w.x0 << " " << w.y0 << " " << w.x1 << " " << w.y1 << ", threads " << threads;
            ASSERT_EQ(depths.size(), static_cast<std::size_t>(w.width() * w.height()));
            for (int y = 0; y < w.height(); ++y)
                for (int x = 0; x < w.width(); ++x)
                    ASSERT_EQ(depths[static_cast<std::size_t>(y * w.width() + x)],
                              full_depths[static_cast<std::size_t>((w.y0 + y) * kW + w.x0 + x)]);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, RacaCrop,
                         ::testing::Values(RacaCase{"none", Antialias::None, 1},
                                           RacaCase{"corners", Antialias::Corners, 1},
                                           RacaCase{"adaptive", Antialias::Adaptive, 1},
                                           RacaCase{"adaptive3", Antialias::Adaptive, 3},
                                           RacaCase{"grid", Antialias::Grid, 1},
                                           RacaCase{"refine3", Antialias::Refine, 3}),
                         [](const auto& info) { return std::string(info.param.name); });

// A window with no polygon in it renders as background and draws nothing.
TEST(SoftgraCrop, EmptyWindowCullsEverything) {
    sr::softgra::Options o = soft_opts(Shading::Gouraud, 3);
    o.window = {0, 0, 2, 2};  // the top-left corner: sky
    sr::softgra::Counts c;
    const sr::Image img = sr::softgra::render(scene(), user(), kW, kH, o, &c);
    EXPECT_EQ(c.work[sr::softgra::Count::Drawn], 0u);
    EXPECT_EQ(c.work[sr::softgra::Count::CulledOutside], scene().placed_polygons());
    for (const glm::vec3& p : img.pixels) EXPECT_EQ(p, user().background);
}

// ---- The command line and the tile script ----------------------------------------------

struct Files {
    srtest::TempDir dir;
    std::string scene, user;
    Files() {
        scene = dir.write("scene.obj", cube_on_checker().text());
        user = dir.write("user.txt", cube_on_checker_view().text());
    }
};

TEST(CropCli, WritesTheWindowOnly) {
    Files f;
    for (const char* program : {"softgra", "raca"}) {
        auto r = srtest::run_program(program, f.scene + " " + f.user + " -o " + f.dir.file("t.png") +
                                                  " --size 64 48 --crop 10 20 30 25 --quiet --stats");
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("crop.x1: 30"), std::string::npos) << r.out;
        const sr::Image img = srtest::read_image(f.dir.file("t.png"));
        EXPECT_EQ(img.width, 20);
        EXPECT_EQ(img.height, 5);
    }
}

TEST(CropCli, RefusesAWindowOutsideTheImage) {
    Files f;
    const char* bad[] = {"0 0 65 48", "0 0 64 49", "10 10 10 20", "20 10 10 20", "0 0 0 0", "-1 0 4 4", "1 2 3"};
    for (const char* program : {"softgra", "raca"}) {
        for (const char* crop : bad) {
            auto r = srtest::run_program(program, f.scene + " " + f.user + " -o " + f.dir.file("bad.png") +
                                                      " --size 64 48 --quiet --crop " + crop);
            EXPECT_EQ(r.status, 2) << program << " --crop " << crop;
            EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
            EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
            EXPECT_FALSE(srtest::file_exists(f.dir.file("bad.png")));
        }
    }
}

// The worked example of docs/tiles.md: tiles that do not divide the image, rendered by GNU
// parallel, merged by oiiotool, equal to the full render in every byte of every pixel.
TEST(CropTiles, MergedTilesEqualTheFullRender) {
    Files f;
    const std::string script = std::string(SR_SOURCE_DIR) + "/scripts/render-tiles.sh";
    struct Run {
        const char* program;
        const char* options;
    } runs[] = {{"raca", "--aa adaptive --aa-threshold 0.05"}, {"softgra", "--shading phong"}, {"softgra", "--mono"}};
    for (const Run& run : runs) {
        const std::string full = f.dir.file("full.png"), merged = f.dir.file("merged.png");
        auto r = srtest::run_program(run.program, f.scene + " " + f.user + " -o " + full + " --size 61 47 --quiet " +
                                                      run.options);
        ASSERT_EQ(r.status, 0) << r.err;
        r = srtest::run_command("JOBS=2 " + script + " " + srtest::program_path(run.program) + " " + f.scene + " " +
                                f.user + " " + merged + " 61 47 16 " + run.options);
        ASSERT_EQ(r.status, 0) << r.err << r.out;
        EXPECT_NE(r.out.find("12 tiles"), std::string::npos) << r.out;  // 4 × 3 tiles
        int ca = 0, cb = 0;
        const sr::Image a = srtest::read_image(full, &ca), b = srtest::read_image(merged, &cb);
        EXPECT_EQ(ca, cb);
        EXPECT_EQ(differing(a, b, PixelWindow{0, 0, 61, 47}), 0) << run.program << " " << run.options;
    }
}

}  // namespace
