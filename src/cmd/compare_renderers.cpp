// compare-renderers: render one scene with softgra and raca and report how far apart the
// two images are (RMSE, PSNR, maximum error), their run times and work, and a heat map.
// Options have the renderers' own names and defaults.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

#include "sr/app/command_line.h"
#include "sr/app/image_compare.h"
#include "sr/app/image_file.h"
#include "sr/app/load.h"
#include "sr/geometry/flatten.h"
#include "sr/raca/raycast.h"
#include "sr/softgra/scanline.h"
#include "sr/util/parallel.h"
#include "sr/util/progress.h"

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

enum class Normals { Plane, Interpolated };

}  // namespace

int main(int argc, char** argv) {
    using sr::raca::Antialias;
    CLI::App app{"compare-renderers: softgra against raca on one scene (RMSE, PSNR, max error, times, heat map)",
                 "compare-renderers"};
    sr::cli::set_conventions(app);
    std::string scene_path, user_path, heatmap, out_softgra, out_raca, sg_aa = "3x3";
    std::vector<int> size;
    int threads = 0, runs = 3;
    bool no_shadows = false, quiet = false;
    Normals normals = Normals::Plane;
    sr::softgra::Options sg;
    sr::raca::Options rc;
    app.add_option("SCENE", scene_path, "Object file")->required();
    app.add_option("USER", user_path, "User file")->required();
    app.add_option("--size", size, "Image width and height (overrides the user file)")
        ->expected(2)
        ->allow_extra_args(false)
        ->type_name("W H")
        ->transform(sr::cli::whole(1, 1 << 16));
    sr::cli::add_choice<sr::softgra::Shading>(app, "--shading", sg.shading,
                                              {{"flat", sr::softgra::Shading::Flat},
                                               {"gouraud", sr::softgra::Shading::Gouraud},
                                               {"phong", sr::softgra::Shading::Phong}},
                                              "softgra's shading", "gouraud");
    app.add_option("--softgra-aa", sg_aa, "softgra's antialiasing: none or NxN (N in 1..16)")
        ->transform(sr::cli::grid_or_none())
        ->type_name("none|3x3|NxN")
        ->capture_default_str();
    sr::cli::add_choice<Antialias>(app, "--raca-aa", rc.aa,
                                   {{"none", Antialias::None},
                                    {"corners", Antialias::Corners},
                                    {"adaptive", Antialias::Adaptive},
                                    {"grid", Antialias::Grid},
                                    {"refine", Antialias::Refine}},
                                   "raca's antialiasing (as raca --aa)", "adaptive");
    app.add_option("--aa-threshold", rc.threshold, "raca's subdivision threshold (--raca-aa adaptive or refine)")
        ->check(sr::cli::number(0, 1))
        ->capture_default_str();
    auto* depth = app.add_option("--aa-depth", rc.depth,
                                 "raca's subdivision levels (--raca-aa adaptive: default 1; refine: default " +
                                     std::to_string(sr::raca::kRefineDepth) + ")")
                      ->transform(sr::cli::whole(1, 8));
    app.add_option("--aa-samples", rc.samples, "raca's rays per pixel along each axis (--raca-aa grid)")
        ->transform(sr::cli::whole(1, 64))
        ->capture_default_str();
    app.add_flag("--no-shadows", no_shadows, "raca casts no shadows (softgra has none: with them they count as error)");
    sr::cli::add_choice<Normals>(app, "--normals", normals,
                                 {{"plane", Normals::Plane}, {"interpolated", Normals::Interpolated}},
                                 "raca's shading normal (interpolated is what Gouraud and Phong use)", "plane");
    std::optional<double> crease;
    sr::cli::add_crease(app, crease, "gouraud, phong, --normals interpolated");
    app.add_option("--heatmap", heatmap, "Write the difference heat map (black 0, red, yellow, white >= 32/255)")
        ->type_name("FILE");
    app.add_option("--softgra-out", out_softgra, "Also write softgra's image")->type_name("FILE");
    app.add_option("--raca-out", out_raca, "Also write raca's image")->type_name("FILE");
    app.add_option("--threads", threads, "Worker threads for both (0: all cores)")
        ->transform(sr::cli::whole(0, 1024))
        ->capture_default_str();
    app.add_option("--runs", runs, "Time each renderer this many times; report the median")
        ->transform(sr::cli::whole(1, 100))
        ->capture_default_str();
    app.add_flag("--quiet", quiet, "No progress line on stderr");
    app.footer("Example:\n  compare-renderers scene.obj user.txt --shading phong --softgra-aa none --raca-aa none "
               "--no-shadows --normals interpolated --heatmap diff.png");
    if (auto status = sr::cli::parse(app, argc, argv)) return *status;
    using Output = std::pair<const char*, const std::string*>;
    const auto outputs = {Output{"--heatmap", &heatmap}, Output{"--softgra-out", &out_softgra},
                          Output{"--raca-out", &out_raca}};  // a std::initializer_list, as output_clash takes
    for (const Output& out : outputs) {
        std::string why;
        if (!out.second->empty() && !sr::check_output_name(*out.second, why)) {
            std::cerr << "compare-renderers: error: " << why << "\n";
            return 1;
        }
    }
    if (const std::string clash = sr::cli::output_clash(outputs); !clash.empty()) {
        std::cerr << "compare-renderers: error: " << clash << "\n";
        return 2;
    }
    try {
        if (!heatmap.empty() || !out_softgra.empty() || !out_raca.empty()) sr::preload_image_io();
        sr::SceneInput in = sr::load_scene(scene_path, user_path, sr::Limits{});
        if (crease) in.user.crease = crease;
        const int w = size.empty() ? in.user.width : size[0], h = size.empty() ? in.user.height : size[1];
        sg.supersample = sg_aa == "none" ? 1 : sr::cli::grid_of(sg_aa);
        sg.threads = rc.threads = sr::resolve_threads(threads);
        sg.progress = rc.progress = !quiet;
        rc.shadows = !no_shadows;
        rc.smooth = normals == Normals::Interpolated;
        if (rc.aa == Antialias::Refine && depth->count() == 0) rc.depth = sr::raca::kRefineDepth;
        sr::softgra::Counts sgc;
        sr::raca::Counts rcc;
        sr::Image a, b;
        const double ta = median_seconds(runs, [&] { a = sr::softgra::render(in.scene, in.user, w, h, sg, &sgc); });
        const sr::Scene flat = sr::flatten(in.scene, sr::Crease(in.user.crease));  // raca's world-space copy, made once
        const double tb = median_seconds(runs, [&] { b = sr::raca::render(flat, in.user, w, h, rc, &rcc); });
        const sr::ImageDiff d = sr::compare_images(a, b);
        std::cout << std::setprecision(6) << "size: " << w << "x" << h << "\n"
                  << "rmse: " << d.rmse << "\n"
                  << "psnr_db: " << d.psnr << "\n"
                  << "max_error: " << d.max_error << "\n"
                  << "mean_abs_error: " << d.mean_abs << "\n"
                  << "pixels_over_8_255: " << d.over << " (" << 100.0 * d.over / d.pixels << " %)\n"
                  << "softgra.seconds: " << ta << "\n"
                  << "softgra.spans: " << sgc.work[sr::softgra::Count::Spans] << "\n"
                  << "softgra.samples.depth_tested: " << sgc.work[sr::softgra::Count::SamplesTested] << "\n"
                  << "softgra.shade.evaluations: " << sgc.shade[sr::ShadeCount::Evaluations] << "\n"
                  << "raca.seconds: " << tb << "\n"
                  << "raca.rays.primary: " << rcc.work[sr::raca::Count::PrimaryRays] << "\n"
                  << "raca.rays.shadow: " << rcc.work[sr::raca::Count::ShadowRays] << "\n"
                  << "raca.tests.polygon: " << rcc.trace[sr::raca::TraceCount::PolygonTests] << "\n"
                  << "raca.shade.evaluations: " << rcc.shade[sr::ShadeCount::Evaluations] << "\n";
        if (!heatmap.empty()) sr::write_image(heatmap, sr::difference_heatmap(a, b), {});
        if (!out_softgra.empty()) sr::write_image(out_softgra, a, {});
        if (!out_raca.empty()) sr::write_image(out_raca, b, {});
        return sr::cli::stdout_checked(app.get_name(), 0);
    } catch (const sr::InputError& e) {
        std::cerr << e.report() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "compare-renderers: error: " << e.what() << "\n";
        return 1;
    }
}
