// softgra's command line: --mono and .pgm write the luminance, --threads changes no pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;

struct Files {
    srtest::TempDir dir;
    std::string obj, user;
    Files(const Mesh& m, const Params& s) {
        obj = dir.write("scene.obj", m.text());
        user = dir.write("user.txt", s.text() + "size 40 30\n");
    }
};

TEST(SoftgraCli, MonoAndPgmWriteTheRoundedLuminanceForAnyThreadCount) {
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    Files f(m, s);
    const sr::Image colour = softgra(m, s, 40, 30, soft_opts(sr::softgra::Shading::Phong));
    std::vector<sr::Image> imgs;
    for (std::string out : {"mono.png", "grey.pgm"}) {
        const std::string flags = out == "mono.png" ? " --mono --threads 3" : " --threads 1";
        const srtest::RunResult r = srtest::run_program(
            "softgra", f.obj + " " + f.user + " -o " + f.dir.file(out) + flags + " --shading phong --aa none --quiet");
        ASSERT_EQ(r.status, 0) << r.err;
        int channels = 0;
        imgs.push_back(srtest::read_image(f.dir.file(out), &channels));
        const sr::Image& img = imgs.back();
        EXPECT_EQ(channels, 1) << out;
        ASSERT_EQ(img.width, 40);
        ASSERT_EQ(img.height, 30);
        for (std::size_t i = 0; i < img.pixels.size(); ++i) {
            const glm::vec3 c = colour.pixels[i];
            const double lum = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
            EXPECT_NEAR(img.pixels[i].r, std::round(255 * lum) / 255, 0.5 / 255 + 1e-6) << out << " pixel " << i;
        }
    }
    EXPECT_TRUE(identical(imgs[0], imgs[1]));
}

TEST(SoftgraCli, ColourFileHoldsTheRoundedInProcessImage) {
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    Files f(m, s);
    const std::string out = f.dir.file("c.png");
    const srtest::RunResult r = srtest::run_program("softgra", f.obj + " " + f.user + " -o " + out + " --threads 2 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const sr::Image img = srtest::read_image(out);
    // The defaults (Gouraud, 3×3), one thread in process: round(255·I) in the file.
    const sr::Image direct = softgra(m, s, 40, 30, soft_opts(sr::softgra::Shading::Gouraud, 3));
    ASSERT_EQ(img.pixels.size(), direct.pixels.size());
    for (std::size_t i = 0; i < direct.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(img.pixels[i][c], std::round(255 * direct.pixels[i][c]) / 255, 1e-6) << i;
}

}  // namespace
