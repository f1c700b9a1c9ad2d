// softgra: the scan-line renderer's command line (spec §4).
#include <map>

#include "sr/render/cli.h"
#include "sr/softgra/scanline.h"

/// N for an `--aa NxN` value, 0 if it is not one.
static int supersample_of(const std::string& v) {
    for (int n = 1; n <= 16; ++n)
        if (v == std::to_string(n) + "x" + std::to_string(n)) return n;
    return 0;
}

int main(int argc, char** argv) {
    CLI::App app{"softgra: scan-line renderer (flat, Gouraud, Phong; 3x3 super sampling; wire frame)", "softgra"};
    sr::RenderOptions common;
    sr::add_common_options(app, common);
    sr::softgra::Options opt;
    std::string aa = "3x3";
    const std::map<std::string, sr::softgra::Shading> shadings{
        {"flat", sr::softgra::Shading::Flat}, {"gouraud", sr::softgra::Shading::Gouraud},
        {"phong", sr::softgra::Shading::Phong}};
    app.add_option("--shading", opt.shading, "Shading: flat, gouraud or phong")
        ->transform(CLI::CheckedTransformer(shadings, CLI::ignore_case))
        ->default_str("gouraud");
    app.add_option("--aa", aa, "Antialiasing: 3x3 (the paper's super sampling), none, or NxN for N in 1..16")
        ->check([](const std::string& v) -> std::string {
            return v == "none" || supersample_of(v) > 0 ? "" : "expected none or NxN with N in 1..16, found " + v;
        })
        ->capture_default_str();
    app.add_flag("--wireframe", opt.wireframe, "Draw the visible polygon edges, in each polygon's colour");

    auto render = [&](const sr::RenderJob& job, sr::Stats& stats) {
        opt.supersample = aa == "none" ? 1 : supersample_of(aa);
        opt.threads = job.threads;
        opt.progress = job.progress;
        sr::softgra::Counts counts;
        sr::Image img = sr::softgra::render(job.input.scene, job.input.user, job.width, job.height, opt, &counts);
        sr::softgra::report(counts, stats);
        return img;
    };
    auto settings = [&] {
        const char* names[] = {"flat", "gouraud", "phong"};
        return std::string("--shading ") + names[static_cast<int>(opt.shading)] + " --aa " + aa +
               (opt.wireframe ? " --wireframe" : "");
    };
    return sr::run_renderer(argc, argv, app, common, render, settings);
}
