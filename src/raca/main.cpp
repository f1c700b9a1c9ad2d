// raca: the ray caster's command line (spec §4).
#include <map>

#include "sr/raca/raycast.h"
#include "sr/render/cli.h"

int main(int argc, char** argv) {
    CLI::App app{"raca: ray caster (depth 1) with shadows and adaptive corner antialiasing", "raca"};
    sr::RenderOptions common;
    sr::add_common_options(app, common);
    sr::raca::Options opt;
    bool no_shadows = false;
    std::string aa_map;
    const std::map<std::string, sr::raca::Antialias> aas{{"none", sr::raca::Antialias::None},
                                                          {"corners", sr::raca::Antialias::Corners},
                                                          {"adaptive", sr::raca::Antialias::Adaptive},
                                                          {"grid", sr::raca::Antialias::Grid}};
    const std::map<std::string, sr::raca::Accel> accels{{"spheres", sr::raca::Accel::Spheres},
                                                         {"bvh", sr::raca::Accel::Bvh}};
    app.add_option("--aa", opt.aa,
                   "Antialiasing: none (pixel centres), corners (mean of the 4 corner rays), adaptive "
                   "(corners, subdivided where they differ), grid (--aa-samples squared rays per pixel: a "
                   "reference)")
        ->transform(CLI::CheckedTransformer(aas, CLI::ignore_case))
        ->default_str("adaptive");
    app.add_option("--aa-threshold", opt.threshold,
                   "Subdivide where two corners differ by more than this in any channel (0..1 scale)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--aa-depth", opt.depth, "Subdivision levels for --aa adaptive (1: the paper's)")
        ->check(CLI::Range(1, 8))
        ->capture_default_str();
    app.add_option("--aa-samples", opt.samples, "Rays per pixel along each axis for --aa grid")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    app.add_option("--aa-map", aa_map, "Also write an image of how deep each pixel was subdivided");
    app.add_flag("--no-shadows", no_shadows, "Cast no shadow rays");
    std::string normals = "plane";
    app.add_option("--normals", normals,
                   "Shading normal: plane (the paper's) or interpolated (vertex normals, mean value coordinates)")
        ->check(CLI::IsMember({"plane", "interpolated"}))
        ->capture_default_str();
    app.add_option("--accel", opt.accel,
                   "Ray culling: spheres (the paper's bounding-sphere tree) or bvh (a bounding-volume "
                   "hierarchy; same image, faster)")
        ->transform(CLI::CheckedTransformer(accels, CLI::ignore_case))
        ->default_str("bvh");

    auto render = [&](const sr::RenderJob& job, sr::Stats& stats) {
        opt.shadows = !no_shadows;
        opt.smooth = normals == "interpolated";
        opt.threads = job.threads;
        opt.progress = job.progress;
        sr::raca::Counts counts;
        std::vector<int> depths;
        sr::Image img = sr::raca::render(job.input.scene, job.input.user, job.width, job.height, opt, &counts,
                                         aa_map.empty() ? nullptr : &depths);
        sr::raca::report(counts, job.input.scene.polygons.size(), stats);
        if (!aa_map.empty()) {
            sr::Image map(job.width, job.height);
            for (std::size_t i = 0; i < depths.size(); ++i)
                map.pixels[i] = glm::vec3(static_cast<float>(depths[i]) / static_cast<float>(opt.depth));
            sr::write_image(aa_map, map, sr::WriteOptions{});
        }
        return img;
    };
    auto settings = [&] {
        const char* aa_names[] = {"none", "corners", "adaptive", "grid"};
        return std::string("--aa ") + aa_names[static_cast<int>(opt.aa)] +
               " --aa-threshold " + std::to_string(opt.threshold) + " --aa-depth " + std::to_string(opt.depth) +
               (no_shadows ? " --no-shadows" : "") + " --normals " + normals + (opt.accel == sr::raca::Accel::Spheres ? " --accel spheres" : "");
    };
    return sr::run_renderer(argc, argv, app, common, render, settings);
}
