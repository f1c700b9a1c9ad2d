// softgra: the scan-line renderer's command line (docs/cli.md).
#include "sr/app/cli.h"
#include "sr/app/command_line.h"
#include "sr/softgra/scanline.h"

int main(int argc, char** argv) {
    CLI::App app{"softgra: scan-line renderer (flat, Gouraud, Phong; 3x3 super sampling; wire frame), after the paper\n"
                 "\"3-D Graphics Simulators: SOFTGRA and RACA\" (KAIST, 1987), which 'the paper' below means", "softgra"};
    sr::RenderOptions common;
    sr::add_common_options(app, common);
    app.footer("Example:\n  softgra scene.obj user.txt -o out.png --shading phong --aa 3x3\n"
               "Formats: docs/scene-format.md (object files), docs/user-file.md (user files)");
    sr::softgra::Options opt;
    std::string aa = "3x3";
    const std::string group = "Rendering";
    auto* shading = sr::cli::add_choice<sr::softgra::Shading>(
                        app, "--shading", opt.shading,
                        {{"flat", sr::softgra::Shading::Flat},
                         {"gouraud", sr::softgra::Shading::Gouraud},
                         {"phong", sr::softgra::Shading::Phong}},
                        "flat: one intensity per polygon; gouraud: vertex intensities interpolated; phong: normals "
                        "interpolated, intensity per pixel",
                        "gouraud")
                        ->group(group);
    app.add_option("--aa", aa, "Antialiasing: 3x3 (the paper's super sampling), none, or NxN for N in 1..16")
        ->transform(sr::cli::grid_or_none())
        ->type_name("none|3x3|NxN")
        ->capture_default_str()
        ->group(group);
    auto* interpolation = sr::cli::add_choice<sr::softgra::Interpolation>(
                              app, "--interpolation", opt.interpolation,
                              {{"screen", sr::softgra::Interpolation::Screen},
                               {"perspective", sr::softgra::Interpolation::Perspective}},
                              "How gouraud intensities and phong normals vary across a polygon: screen (linearly "
                              "on the image, the paper's way) or perspective (linearly on the polygon in space)",
                              "screen")
                              ->group(group);
    app.add_flag("--wireframe", opt.wireframe, "Draw the visible polygon edges, in each polygon's colour")->group(group);
    sr::cli::add_crease(app, common.crease, "gouraud, phong")->group(group);

    sr::RendererProgram program;
    program.check = [&](const sr::RenderOptions&, std::string&) {
        if (opt.wireframe && shading->count() > 0)
            sr::cli::warn(app, "--shading does nothing with --wireframe (edges take their polygon's colour)");
        if (interpolation->count() > 0 && (opt.wireframe || opt.shading == sr::softgra::Shading::Flat))
            sr::cli::warn(app, "--interpolation does nothing with flat shading or --wireframe (nothing is interpolated)");
        if (common.crease && (opt.wireframe || opt.shading == sr::softgra::Shading::Flat))
            sr::cli::warn(app, "--crease does nothing with flat shading or --wireframe (no vertex normals are used)");
        return 0;
    };
    program.render = [&](const sr::RenderJob& job, sr::Stats& stats) {
        opt.supersample = aa == "none" ? 1 : sr::cli::grid_of(aa);
        opt.threads = job.threads;
        opt.window = job.window;
        opt.progress = job.progress;
        sr::softgra::Counts counts;
        sr::Image img = sr::softgra::render(job.input.scene, job.input.user, job.width, job.height, opt, &counts);
        sr::softgra::report(counts, stats);
        return img;
    };
    program.settings = [&] {
        const char* names[] = {"flat", "gouraud", "phong"};
        return std::string("--shading ") + names[static_cast<int>(opt.shading)] + " --aa " + aa +
               (opt.interpolation == sr::softgra::Interpolation::Perspective ? " --interpolation perspective" : "") +
               (opt.wireframe ? " --wireframe" : "");
    };
    return sr::run_renderer(argc, argv, app, common, program);
}
