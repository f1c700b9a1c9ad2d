// compare-renderers: render one scene with softgra and raca and report how far apart the
// two images are (RMSE, PSNR, maximum error), their run times and work, and a heat map.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>

#include "sr/raca/raycast.h"
#include "sr/app/command_line.h"
#include "sr/util/parallel.h"
#include "sr/app/image_compare.h"
#include "sr/app/image_file.h"
#include "sr/app/load.h"
#include "sr/softgra/scanline.h"

namespace {

template <class Fn>
double median_seconds(int runs, Fn&& fn) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        fn();
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"compare-renderers: softgra against raca on one scene (RMSE, PSNR, max error, times, heat map)",
                 "compare-renderers"};
    std::string scene_path, user_path, heatmap, out_softgra, out_raca;
    std::vector<int> size;
    int threads = 0, runs = 3;
    sr::softgra::Options sg;
    sr::raca::Options rc;
    rc.shadows = false;
    std::string sg_aa = "3x3";
    bool shadows = false;
    const std::map<std::string, sr::softgra::Shading> shadings{
        {"flat", sr::softgra::Shading::Flat}, {"gouraud", sr::softgra::Shading::Gouraud},
        {"phong", sr::softgra::Shading::Phong}};
    const std::map<std::string, sr::raca::Antialias> aas{{"none", sr::raca::Antialias::None},
                                                          {"corners", sr::raca::Antialias::Corners},
                                                          {"adaptive", sr::raca::Antialias::Adaptive}};
    app.add_option("scene", scene_path, "Object file")->required();
    app.add_option("user", user_path, "User file")->required();
    app.add_option("--size", size, "Image width and height (overrides the user file)")->expected(2);
    app.add_option("--shading", sg.shading, "softgra shading: flat, gouraud, phong")
        ->transform(CLI::CheckedTransformer(shadings, CLI::ignore_case))
        ->default_str("gouraud");
    app.add_option("--softgra-aa", sg_aa, "softgra antialiasing: none or 3x3")
        ->check(CLI::IsMember({"none", "3x3"}))
        ->capture_default_str();
    app.add_option("--raca-aa", rc.aa, "raca antialiasing: none, corners, adaptive")
        ->transform(CLI::CheckedTransformer(aas, CLI::ignore_case))
        ->default_str("adaptive");
    app.add_option("--aa-threshold", rc.threshold, "raca's subdivision threshold")->capture_default_str();
    app.add_option("--aa-depth", rc.depth, "raca's subdivision levels")->check(CLI::Range(1, 8))->capture_default_str();
    app.add_flag("--shadows", shadows, "Let raca cast shadows (softgra has none, so they count as error)");
    app.add_flag("--smooth", rc.smooth, "raca shades with interpolated vertex normals (like Gouraud and Phong)");
    app.add_option("--heatmap", heatmap, "Write the difference heat map (black 0, red, yellow, white >= 32/255)");
    app.add_option("--softgra-out", out_softgra, "Also write softgra's image");
    app.add_option("--raca-out", out_raca, "Also write raca's image");
    app.add_option("--threads", threads, "Worker threads for both (0: all cores)")->capture_default_str();
    app.add_option("--runs", runs, "Time each renderer this many times; report the median")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    if (auto status = sr::parse_command_line(app, argc, argv)) return *status;
    try {
        sr::SceneInput in = sr::load_scene(scene_path, user_path, sr::Limits{});
        const int w = size.empty() ? in.user.width : size[0], h = size.empty() ? in.user.height : size[1];
        sg.supersample = sg_aa == "3x3" ? 3 : 1;
        sg.threads = rc.threads = sr::resolve_threads(threads);
        rc.shadows = shadows;
        sr::softgra::Counts sgc;
        sr::raca::Counts rcc;
        sr::Image a, b;
        const double ta = median_seconds(runs, [&] { a = sr::softgra::render(in.scene, in.user, w, h, sg, &sgc); });
        const double tb = median_seconds(runs, [&] { b = sr::raca::render(in.scene, in.user, w, h, rc, &rcc); });
        const sr::ImageDiff d = sr::compare_images(a, b);
        std::cout << std::setprecision(6) << "size: " << w << "x" << h << "\n"
                  << "rmse: " << d.rmse << "\n"
                  << "psnr_db: " << d.psnr << "\n"
                  << "max_error: " << d.max_error << "\n"
                  << "mean_abs_error: " << d.mean_abs << "\n"
                  << "pixels_over_8_255: " << d.over << " (" << 100.0 * d.over / d.pixels << " %)\n"
                  << "softgra.seconds: " << ta << "\n"
                  << "softgra.spans: " << sgc.spans << "\n"
                  << "softgra.samples_depth_tested: " << sgc.samples_tested << "\n"
                  << "softgra.shade_evaluations: " << sgc.shade.evaluations << "\n"
                  << "raca.seconds: " << tb << "\n"
                  << "raca.rays_primary: " << rcc.primary_rays << "\n"
                  << "raca.rays_shadow: " << rcc.shadow_rays << "\n"
                  << "raca.polygon_tests: " << rcc.trace.polygon_tests << "\n"
                  << "raca.shade_evaluations: " << rcc.shade.evaluations << "\n";
        if (!heatmap.empty()) sr::write_image(heatmap, sr::difference_heatmap(a, b), {});
        if (!out_softgra.empty()) sr::write_image(out_softgra, a, {});
        if (!out_raca.empty()) sr::write_image(out_raca, b, {});
        return 0;
    } catch (const sr::InputError& e) {
        std::cerr << e.report() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "compare-renderers: error: " << e.what() << "\n";
        return 1;
    }
}
