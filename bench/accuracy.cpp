// sr-accuracy: error against run time for every rendering method on one scene.
// Each method's image is compared (OpenImageIO's ImageBufAlgo::compare) with a dense
// reference: raca with a fixed grid of rays per pixel. Times are medians of several runs
// in this process (no start-up, no file output).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include <time.h>

#include <CLI/CLI.hpp>

#include "sr/raca/raycast.h"
#include "sr/util/parallel.h"
#include "sr/app/image_compare.h"
#include "sr/app/load.h"
#include "sr/geometry/flatten.h"
#include "sr/softgra/scanline.h"

namespace {

struct Method {
    std::string family, name;
    std::function<sr::Image()> render;
    int reference;  // 0: plane normals + shadows, 1: plane, no shadows, 2: smooth, no shadows
};

/// Seconds of the process's CPU time, every thread's summed.
double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) / 1e9;
}

/// The median over `runs` of fn's wall time, or with `cpu` of its CPU time.
double median_seconds(int runs, const std::function<sr::Image()>& fn, sr::Image& out, bool cpu) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpu ? cpu_seconds() : 0;
        out = fn();
        t.push_back(cpu ? cpu_seconds() - c0 : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"sr-accuracy: error against run time of softgra's and raca's methods on one scene", "sr-accuracy"};
    std::string label, obj, user, table, data;
    std::vector<std::string> only;
    std::vector<int> size{256, 192};
    int ref_samples = 16, runs = 3, threads = 0;
    bool check_doubling = true, cpu = false;
    app.add_option("label", label, "Scene label for the table")->required();
    app.add_option("scene", obj, "Object file")->required();
    app.add_option("user", user, "User file")->required();
    app.add_option("--size", size, "Image size")->expected(2)->capture_default_str();
    app.add_option("--ref-samples", ref_samples, "Reference rays per pixel along each axis")->capture_default_str();
    app.add_option("--runs", runs, "Timed runs per method (median)")->capture_default_str();
    app.add_flag("--cpu-time", cpu,
                 "Time by the CPU time the process used (its threads summed) instead of the wall clock: the work "
                 "done, steadier than wall times on a machine others are using");
    app.add_option("--threads", threads, "Threads (0: all cores)")->capture_default_str();
    app.add_option("--table", table, "Append markdown table rows to this file");
    app.add_option("--data", data, "Append gnuplot data rows to this file");
    app.add_flag("!--no-doubling", check_doubling, "Skip the check of the reference against twice its samples");
    app.add_option("--only", only, "Measure only the methods whose name contains one of these texts (e.g. 'raca grid 3x3')");
    CLI11_PARSE(app, argc, argv);

    const sr::SceneInput in = sr::load_scene(obj, user, sr::Limits{});
    const sr::Scene flat = sr::flatten(in.scene);  // raca's world-space copy, made once, outside the timings
    const int w = size[0], h = size[1];
    const int nt = sr::resolve_threads(threads);
    auto raca = [&](sr::raca::Options o) {
        o.threads = nt;
        return [&in, &flat, w, h, o] { return sr::raca::render(flat, in.user, w, h, o); };
    };
    auto softgra = [&](sr::softgra::Options o) {
        o.threads = nt;
        return [&in, w, h, o] { return sr::softgra::render(in.scene, in.user, w, h, o); };
    };
    auto grid = [](int n, bool shadows, bool smooth) {
        sr::raca::Options o;
        o.aa = sr::raca::Antialias::Grid;
        o.samples = n;
        o.shadows = shadows;
        o.smooth = smooth;
        return o;
    };

    // The references, and how much doubling the grid changes them.
    std::cerr << label << ": references (" << ref_samples << "x" << ref_samples << " rays per pixel)\n";
    // Each made when a method first needs it (--only may need one of them).
    sr::Image refs[3];
    auto ref = [&](int k) -> const sr::Image& {
        if (refs[k].pixels.empty()) refs[k] = raca(grid(ref_samples, k == 0, k == 2))();
        return refs[k];
    };
    double doubling = -1;
    if (check_doubling) {
        const sr::Image fine = raca(grid(2 * ref_samples, true, false))();
        doubling = sr::compare_images(ref(0), fine).rmse;
    }

    std::vector<Method> methods;
    const char* shading_names[] = {"flat", "gouraud", "phong"};
    for (int s = 0; s < 3; ++s)
        for (int n : {1, 3}) {
            sr::softgra::Options o;
            o.shading = static_cast<sr::softgra::Shading>(s);
            o.supersample = n;
            methods.push_back({std::string("softgra ") + shading_names[s],
                               std::string("softgra ") + shading_names[s] + (n == 1 ? " aa none" : " aa 3x3"),
                               softgra(o), s == 0 ? 1 : 2});
        }
    for (int s = 1; s < 3; ++s)
        for (int n : {1, 3}) {
            sr::softgra::Options o;
            o.shading = static_cast<sr::softgra::Shading>(s);
            o.supersample = n;
            o.interpolation = sr::softgra::Interpolation::Perspective;
            methods.push_back({std::string("softgra ") + shading_names[s] + " perspective",
                               std::string("softgra ") + shading_names[s] + (n == 1 ? " aa none" : " aa 3x3") +
                                   " perspective",
                               softgra(o), 2});
        }
    for (int n : {2, 4, 6, 8}) {
        sr::softgra::Options o;
        o.shading = sr::softgra::Shading::Phong;
        o.supersample = n;
        methods.push_back({"softgra phong NxN", "softgra phong aa " + std::to_string(n) + "x" + std::to_string(n),
                           softgra(o), 2});
    }
    {
        sr::raca::Options o;
        o.aa = sr::raca::Antialias::None;
        methods.push_back({"raca", "raca aa none", raca(o), 0});
        o.aa = sr::raca::Antialias::Corners;
        methods.push_back({"raca", "raca aa corners", raca(o), 0});
    }
    for (double thr : {0.3, 0.1, 0.03, 0.01, 0.0}) {
        sr::raca::Options o;
        o.threshold = thr;
        std::ostringstream name;
        name << "raca adaptive t=" << thr;
        methods.push_back({"raca adaptive", name.str(), raca(o), 0});
    }
    for (auto [depth, thr] : {std::pair{2, 0.1}, std::pair{3, 0.1}, std::pair{3, 0.03}}) {
        sr::raca::Options o;
        o.depth = depth;
        o.threshold = thr;
        std::ostringstream name;
        name << "raca adaptive depth " << depth << " t=" << thr;
        methods.push_back({"raca adaptive deep", name.str(), raca(o), 0});
    }
    for (auto [depth, thr] : {std::pair{1, 0.1}, std::pair{2, 0.1}, std::pair{3, 0.1}, std::pair{4, 0.1},
                              std::pair{5, 0.1}, std::pair{2, 0.03}, std::pair{3, 0.03}, std::pair{4, 0.03},
                              std::pair{5, 0.03}}) {
        sr::raca::Options o;
        o.aa = sr::raca::Antialias::Refine;
        o.depth = depth;
        o.threshold = thr;
        std::ostringstream name;
        name << "raca refine depth " << depth << " t=" << thr;
        methods.push_back({"raca refine", name.str(), raca(o), 0});
    }
    for (int n : {2, 3, 4, 6}) {
        methods.push_back({"raca grid", "raca grid " + std::to_string(n) + "x" + std::to_string(n),
                           raca(grid(n, true, false)), 0});
    }

    std::ofstream tab, dat;
    if (!table.empty()) tab.open(table, std::ios::app);
    if (!data.empty()) dat.open(data, std::ios::app);
    std::cout << std::setprecision(4);
    if (doubling >= 0) {
        std::cout << label << ": reference " << ref_samples << "x" << ref_samples << " vs " << 2 * ref_samples << "x"
                  << 2 * ref_samples << ": RMSE " << doubling << "\n";
        if (tab) tab << "| " << label << " | *reference " << ref_samples << "² vs " << 2 * ref_samples << "²* | | "
                     << std::setprecision(3) << doubling << " | | |\n";
    }
    const char* ref_names[] = {"plane+shadows", "plane", "smooth"};
    for (const Method& m : methods) {
        if (!only.empty() && std::none_of(only.begin(), only.end(), [&](const std::string& o) {
                return m.name.find(o) != std::string::npos;
            }))
            continue;
        sr::Image img;
        const double t = median_seconds(runs, m.render, img, cpu);
        const sr::ImageDiff d = sr::compare_images(img, ref(m.reference));
        std::cout << label << " | " << m.name << " | " << t << " s | RMSE " << d.rmse << " | PSNR " << d.psnr
                  << " | max " << d.max_error << " | vs " << ref_names[m.reference] << "\n";
        if (tab)
            tab << std::setprecision(3) << "| " << label << " | " << m.name << " | " << t * 1000 << " | " << d.rmse
                << " | " << std::setprecision(4) << d.psnr << " | " << std::setprecision(3) << d.max_error << " |\n";
        if (dat)
            dat << std::setprecision(6) << '"' << label << "\" \"" << m.family << "\" \"" << m.name << "\" " << t
                << " " << d.rmse << " " << d.max_error << "\n";
    }
    return 0;
}
