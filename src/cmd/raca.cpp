// raca: the ray caster's command line (spec §4).
#include "sr/raca/raycast.h"
#include "sr/app/cli.h"

int main(int argc, char** argv) {
    CLI::App app{"raca: ray caster (depth 1) with shadows and adaptive corner antialiasing", "raca"};
    sr::RenderOptions common;
    sr::add_common_options(app, common);
    app.footer("Example:\n  raca scene.obj user.txt -o out.png --aa adaptive --aa-threshold 0.1\nFormats: docs/scene-format.md, docs/user-file.md");
    sr::raca::Options opt;
    bool no_shadows = false;
    std::string aa_map;
    const std::string aa_group = "Antialiasing", group = "Rendering";
    sr::add_choice<sr::raca::Antialias>(app, "--aa", opt.aa,
                                        {{"none", sr::raca::Antialias::None},
                                         {"corners", sr::raca::Antialias::Corners},
                                         {"adaptive", sr::raca::Antialias::Adaptive},
                                         {"grid", sr::raca::Antialias::Grid}},
                                        "none: a ray through each pixel centre; corners: the mean of the 4 corner "
                                        "rays; adaptive: corners, subdivided where they differ; grid: "
                                        "--aa-samples squared rays per pixel (a reference)",
                                        "adaptive")
        ->group(aa_group);
    app.add_option("--aa-threshold", opt.threshold,
                   "Subdivide where two corners differ by more than this in any channel (0..1 scale)")
        ->check(CLI::NonNegativeNumber)
        ->type_name("T")
        ->capture_default_str()
        ->group(aa_group);
    app.add_option("--aa-depth", opt.depth, "Subdivision levels for --aa adaptive (1: the paper's)")
        ->check(CLI::Range(1, 8))
        ->type_name("K")
        ->capture_default_str()
        ->group(aa_group);
    app.add_option("--aa-samples", opt.samples, "Rays per pixel along each axis for --aa grid")
        ->check(CLI::Range(1, 64))
        ->type_name("N")
        ->capture_default_str()
        ->group(aa_group);
    app.add_option("--aa-map", aa_map, "Also write an image of how deep each pixel was subdivided")
        ->type_name("FILE")
        ->group(aa_group);
    app.add_flag("--no-shadows", no_shadows, "Cast no shadow rays")->group(group);
    std::string normals = "plane";
    app.add_option("--normals", normals,
                   "Shading normal: plane (the paper's) or interpolated (vertex normals, mean value coordinates)")
        ->check(CLI::IsMember({"plane", "interpolated"}).description(""))
        ->type_name("plane|interpolated")
        ->capture_default_str()
        ->group(group);
    sr::add_choice<sr::raca::Accel>(app, "--accel", opt.accel,
                                    {{"spheres", sr::raca::Accel::Spheres}, {"bvh", sr::raca::Accel::Bvh}},
                                    "Ray culling: spheres (the paper's bounding-sphere tree) or bvh (a bounding-"
                                    "volume hierarchy; the same image, faster)",
                                    "bvh")
        ->group(group);

    auto render = [&](const sr::RenderJob& job, sr::Stats& stats) {
        opt.shadows = !no_shadows;
        opt.smooth = normals == "interpolated";
        opt.threads = job.threads;
        opt.window = job.window;
        opt.progress = job.progress;
        sr::raca::Counts counts;
        std::vector<int> depths;
        sr::Image img = sr::raca::render(job.input.scene, job.input.user, job.width, job.height, opt, &counts,
                                         aa_map.empty() ? nullptr : &depths);
        sr::raca::report(counts, job.input.scene.polygons.size(), stats);
        if (!aa_map.empty()) {
            sr::Image map(job.window.width(), job.window.height());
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
