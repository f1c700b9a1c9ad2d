// raca: the ray caster's command line (docs/cli.md).
#include "sr/app/cli.h"
#include "sr/app/command_line.h"
#include "sr/raca/raycast.h"

#include <limits>
#include <string>

namespace {
enum class Normals { Plane, Interpolated };
}

int main(int argc, char** argv) {
    using sr::raca::Antialias;
    CLI::App app{"raca: ray caster (depth 1) with shadows and adaptive corner antialiasing, after the paper\n"
                 "\"3-D Graphics Simulators: SOFTGRA and RACA\" (KAIST, 1987), which 'the paper' below means", "raca"};
    sr::RenderOptions common;
    sr::add_common_options(app, common);
    app.footer("Example:\n  raca scene.obj user.txt -o out.png --aa adaptive --aa-threshold 0.1\n"
               "Formats: docs/scene-format.md (object files), docs/user-file.md (user files)");
    sr::raca::Options opt;
    bool no_shadows = false;
    Normals normals = Normals::Plane;
    std::string aa_map;
    const char* aa_names[] = {"none", "corners", "adaptive", "grid", "refine"};  // in Antialias's order
    const std::string aa_group = "Antialiasing", group = "Rendering";
    sr::cli::add_choice<Antialias>(app, "--aa", opt.aa,
                                   {{"none", Antialias::None},
                                    {"corners", Antialias::Corners},
                                    {"adaptive", Antialias::Adaptive},
                                    {"grid", Antialias::Grid},
                                    {"refine", Antialias::Refine}},
                                   "none: a ray through each pixel centre; corners: the mean of the 4 corner rays; "
                                   "adaptive: corners, subdivided where they differ, the mean of the corners and the "
                                   "4 quarters (the paper's); grid: --aa-samples squared rays per pixel (a reference); "
                                   "refine: subdivided as adaptive, the pixel the mean of its sub-squares by area (each "
                                   "one the mean of its own corners), so it tends to the pixel's area average as "
                                   "--aa-depth grows",
                                   "adaptive")
        ->group(aa_group);
    auto* threshold = app.add_option("--aa-threshold", opt.threshold,
                                     "Subdivide where two corners differ by more than this in any channel (0..1 scale)")
                          ->check(sr::cli::number(0, 1))
                          ->type_name("T")
                          ->capture_default_str()
                          ->group(aa_group);
    auto* depth = app.add_option("--aa-depth", opt.depth,
                                 "Subdivision levels for --aa adaptive and refine (default: 1 for adaptive, the "
                                 "paper's; " + std::to_string(sr::raca::kRefineDepth) + " for refine)")
                      ->transform(sr::cli::whole(1, 8))
                      ->type_name("K")
                      ->group(aa_group);
    auto* samples = app.add_option("--aa-samples", opt.samples, "Rays per pixel along each axis for --aa grid")
                        ->transform(sr::cli::whole(1, 64))
                        ->type_name("N")
                        ->capture_default_str()
                        ->group(aa_group);
    app.add_option("--aa-map", aa_map,
                   "Also write an image of how deep each pixel was subdivided (--aa adaptive or refine)")
        ->type_name("FILE")
        ->group(aa_group);
    app.add_flag("--no-shadows", no_shadows, "Cast no shadow rays")->group(group);
    sr::cli::add_choice<Normals>(app, "--normals", normals,
                                 {{"plane", Normals::Plane}, {"interpolated", Normals::Interpolated}},
                                 "Shading normal: plane (the paper's) or interpolated (vertex normals, mean value "
                                 "coordinates; shadow rays then leave from the hit point lifted toward the smooth "
                                 "surface, so no facet-shaped shadows near the terminator)",
                                 "plane")
        ->group(group);
    sr::cli::add_crease(app, common.crease, "--normals interpolated")->group(group);
    sr::cli::add_choice<sr::raca::Accel>(app, "--accel", opt.accel,
                                         {{"spheres", sr::raca::Accel::Spheres}, {"bvh", sr::raca::Accel::Bvh}},
                                         "Ray culling: spheres (the paper's bounding-sphere tree) or bvh (a bounding-"
                                         "volume hierarchy; the same image, faster)",
                                         "bvh")
        ->group(group);

    app.add_option("--max-placed", common.limits.max_placed,
                   "Largest polygon count placed, every copy's counted (with --accel bvh, which keeps copies "
                   "as matrices, --max-polygons counts the polygons stored; with spheres both count the placed)")
        ->transform(sr::cli::whole(0, std::numeric_limits<long long>::max()))
        ->type_name("N")
        ->capture_default_str()
        ->group("Limits");

    sr::RendererProgram program;
    program.polygon_limit = [&] {
        return opt.accel == sr::raca::Accel::Bvh ? sr::PlacedScene::PolygonLimit::Stored : sr::PlacedScene::PolygonLimit::Placed;
    };
    auto subdivides = [&] { return opt.aa == Antialias::Adaptive || opt.aa == Antialias::Refine; };
    program.check = [&](const sr::RenderOptions&, std::string& why) {
        const std::string mode = std::string("--aa ") + aa_names[static_cast<int>(opt.aa)];
        if (!subdivides()) {
            const std::string only = " does nothing with " + mode + " (only adaptive and refine subdivide)";
            if (!aa_map.empty()) sr::cli::warn(app, "--aa-map" + only);
            if (depth->count() > 0) sr::cli::warn(app, "--aa-depth" + only);
            if (threshold->count() > 0) sr::cli::warn(app, "--aa-threshold" + only);
        }
        if (opt.aa == Antialias::Refine && depth->count() == 0) opt.depth = sr::raca::kRefineDepth;
        if (common.crease && normals != Normals::Interpolated)
            sr::cli::warn(app, "--crease does nothing with --normals plane (only interpolated normals use vertex normals)");
        if (opt.aa != Antialias::Grid && samples->count() > 0)
            sr::cli::warn(app, "--aa-samples does nothing with " + mode + " (only grid takes it)");
        if (!aa_map.empty() && subdivides()) {
            if (!sr::check_output_name(aa_map, why)) return 1;
            why = sr::cli::output_clash({{"-o", &common.output}, {"--stats-json", &common.stats_json}, {"--aa-map", &aa_map}});
            if (!why.empty()) return 2;
        }
        return 0;
    };
    program.render = [&](const sr::RenderJob& job, sr::Stats& stats) {
        opt.shadows = !no_shadows;
        opt.smooth = normals == Normals::Interpolated;
        opt.threads = job.threads;
        opt.window = job.window;
        opt.progress = job.progress;
        opt.timing = job.options.stats || !job.options.stats_json.empty();
        const bool map = !aa_map.empty() && subdivides();
        sr::raca::Counts counts;
        std::vector<int> depths;
        sr::Image img = sr::raca::render(job.input.scene, job.input.user, job.width, job.height, opt, &counts,
                                         map ? &depths : nullptr);
        sr::raca::report(counts, job.input.scene.placed_polygons(), stats);
        if (map) {
            sr::Image levels(job.window.width(), job.window.height());
            for (std::size_t i = 0; i < depths.size(); ++i)
                levels.pixels[i] = glm::vec3(static_cast<float>(depths[i]) / static_cast<float>(opt.depth));
            sr::write_image(aa_map, levels, sr::WriteOptions{});
        }
        return img;
    };
    program.settings = [&] {
        return std::string("--aa ") + aa_names[static_cast<int>(opt.aa)] + " --aa-threshold " +
               std::to_string(opt.threshold) + " --aa-depth " + std::to_string(opt.depth) +
               (no_shadows ? " --no-shadows" : "") + " --normals " +
               (normals == Normals::Interpolated ? "interpolated" : "plane") +
               (opt.accel == sr::raca::Accel::Spheres ? " --accel spheres" : "");
    };
    return sr::run_renderer(argc, argv, app, common, program);
}
