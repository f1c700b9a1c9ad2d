#include "sr/app/cli.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>

#include <glm/common.hpp>

#include "sr/app/command_line.h"
#include "sr/geometry/hash.h"
#include "sr/util/atomic_file.h"
#include "sr/util/memory.h"
#include "sr/util/fp_flags.h"
#include "sr/util/parallel.h"

namespace sr {

namespace {

constexpr int kMaxSide = 1 << 20;     // pixels a side: what the sample grids can address
constexpr int kMaxThreads = 1024;

}  // namespace

void add_common_options(CLI::App& app, RenderOptions& opt) {
    cli::set_conventions(app);
    app.add_option("SCENE", opt.scene_path,
                   "Object file (the paper's hierarchical format, or a Wavefront OBJ, PLY or STL mesh); - reads "
                   "standard input")
        ->required();
    app.add_option("USER", opt.user_path, "User file: eye, look, lights, material; - reads standard input")->required();
    const std::string io = "Output", image = "Image", limits = "Limits", info = "Information";
    app.add_option("-o,--output", opt.output,
                   "Output image; the format follows the extension: " + output_format_list() +
                       " (.img: the paper's binary PNM; .exr, .hdr: floats; .pgm: grey)")
        ->required()
        ->type_name("FILE")
        ->group(io);
    app.add_flag("--mono", opt.mono, "Write one grey channel (luminance 0.2126 R + 0.7152 G + 0.0722 B)")->group(io);
    app.add_option("--gamma", opt.gamma, "Encode 8-bit output as I^(1/G) (1: the paper's linear intensities)")
        ->check(cli::number(0, 100, true))
        ->type_name("G")
        ->capture_default_str()
        ->group(io);
    app.add_option("--size", opt.size, "Image width and height in pixels (overrides the user file)")
        ->expected(2)
        ->allow_extra_args(false)  // else a vector option swallows the positionals that follow
        ->type_name("W H")
        ->transform(cli::whole(1, kMaxSide))
        ->group(image);
    app.add_option("--crop", opt.crop,
                   "Render and write only pixels [X0, X1) x [Y0, Y1) of the image (0 0 at the top left): the "
                   "same values as those pixels of a full render, for tiles rendered apart")
        ->expected(4)
        ->allow_extra_args(false)
        ->type_name("X0 Y0 X1 Y1")
        ->transform(cli::whole(0, kMaxSide))
        ->group(image);
    app.add_option("--threads", opt.threads, "Worker threads (0: all cores)")
        ->transform(cli::whole(0, kMaxThreads))
        ->type_name("N")
        ->capture_default_str()
        ->group(image);
    app.add_option("--max-depth", opt.limits.max_depth, "Largest instance nesting depth")
        ->transform(cli::whole(1, 1'000'000))
        ->type_name("N")
        ->capture_default_str()
        ->group(limits);
    app.add_option("--max-polygons", opt.limits.max_polygons, "Largest polygon count after flattening (or stored, where copies are kept as matrices)")
        ->transform(cli::whole(0, std::numeric_limits<long long>::max()))
        ->type_name("N")
        ->capture_default_str()
        ->group(limits);
    app.add_option("--max-file-bytes", opt.limits.max_file_bytes,
                   "Largest input file (object, user, included or mesh file) in bytes; an input that never "
                   "ends stops here")
        ->transform(cli::whole(1, std::numeric_limits<long long>::max()))
        ->type_name("N")
        ->capture_default_str()
        ->group(limits);
    app.add_flag("--quiet", opt.quiet, "No progress line on stderr")->group(info);
    app.add_flag("--stats", opt.stats, "Print what was done (key: value lines on stdout)")->group(info);
    app.add_option("--stats-json", opt.stats_json, "Also write the statistics as a JSON object to FILE")
        ->type_name("FILE")
        ->group(info);
}

namespace {

/// Every argument checked before any work: a message and exit status 2 for a usage error,
/// 1 for an output that cannot be written (docs/cli.md).
std::optional<int> check_arguments(const CLI::App& app, const RenderOptions& opt, const RendererProgram& renderer) {
    const std::string name = app.get_name();
    std::string why;
    auto fail = [&](int status) {
        std::cerr << name << ": error: " << why << "\n";
        return status;
    };
    if (opt.scene_path == "-" && opt.user_path == "-") {
        why = "standard input ('-') can be the object file or the user file, not both";
        return fail(2);
    }
    if (!opt.crop.empty() && (opt.crop[0] >= opt.crop[2] || opt.crop[1] >= opt.crop[3])) {
        why = "--crop " + std::to_string(opt.crop[0]) + " " + std::to_string(opt.crop[1]) + " " +
              std::to_string(opt.crop[2]) + " " + std::to_string(opt.crop[3]) +
              " is an empty window (need X0 < X1 and Y0 < Y1)";
        return fail(2);
    }
    if (!check_output_name(opt.output, why)) return fail(1);
    if (const int status = renderer.check ? renderer.check(opt, why) : 0; status != 0) return fail(status);
    if (!opt.stats_json.empty() && !AtomicFile::can_write(opt.stats_json, why)) return fail(1);
    why = cli::output_clash({{"-o", &opt.output}, {"--stats-json", &opt.stats_json}});
    if (!why.empty()) return fail(2);
    const OutputFormat& f = *output_format(opt.output);
    if (std::string(f.extension) == ".pgm" && !opt.mono)
        cli::warn(app, ".pgm holds grey: writing the luminance, as --mono does");
    if (f.float_samples && opt.gamma != 1.0)
        cli::warn(app, std::string("--gamma does nothing for ") + f.extension + " (floats are stored linear)");
    return std::nullopt;
}

/// The image size and window of the job, checked against the machine's memory and the
/// output format's limits (exit status 1, located at the user file's `size` when it set it).
std::optional<int> frame(const CLI::App& app, const RenderOptions& opt, RenderJob& job) {
    job.width = opt.size.empty() ? job.input.user.width : opt.size[0];
    job.height = opt.size.empty() ? job.input.user.height : opt.size[1];
    const std::string size_text = std::to_string(job.width) + "x" + std::to_string(job.height);
    job.window = PixelWindow{0, 0, job.width, job.height};
    if (!opt.crop.empty()) {
        job.window = PixelWindow{opt.crop[0], opt.crop[1], opt.crop[2], opt.crop[3]};
        if (job.window.x1 > job.width || job.window.y1 > job.height) {
            std::cerr << app.get_name() << ": error: --crop " << opt.crop[0] << " " << opt.crop[1] << " "
                      << opt.crop[2] << " " << opt.crop[3] << " is not a window of the " << size_text
                      << " image (need X1 <= width, Y1 <= height)\n";
            return 2;
        }
    }
    std::string why;
    const std::uint64_t pixels = static_cast<std::uint64_t>(job.window.width()) * job.window.height();
    const bool fits = pixels <= (std::uint64_t(1) << 31) && pixels * 48 <= memory_budget();
    if (!fits)
        why = "image size " + size_text + (opt.crop.empty() ? "" : " (cropped)") + " is too large for this machine's memory";
    if (fits && check_output_size(opt.output, job.window.width(), job.window.height(), why)) return std::nullopt;
    const bool located = opt.size.empty() && opt.crop.empty();
    std::cerr << (located ? InputError(job.input.user.size_loc, why).headline() : app.get_name() + ": error: " + why)
              << "\n";
    return 1;
}

/// What the scene holds, and (when statistics are asked for) its extent: the box of its
/// placed vertices (past 10^8 of them, the box of its copies' boxes: placing 10^9 vertices
/// would take longer than the render) and the sphere about the box's centre through its
/// corners.
void scene_stats(const PlacedScene& scene, bool extent, Stats& stats) {
    stats.set("polygons", scene.placed_polygons());
    stats.set("objects", static_cast<std::uint64_t>(scene.placements().size()));
    stats.set("objects.stored", static_cast<std::uint64_t>(scene.objects().size()));
    stats.set("polygons.stored", scene.stored_polygons());
    if (!extent) return;
    const Box b = scene.enclosing_box(100'000'000);
    if (b.empty()) return;
    auto text = [](const glm::dvec3& v) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", v.x, v.y, v.z);
        return std::string(buf);
    };
    const glm::dvec3 c = 0.5 * b.lo + 0.5 * b.hi;
    stats.set_text("scene.bounds.min", text(b.lo));
    stats.set_text("scene.bounds.max", text(b.hi));
    stats.set_text("scene.sphere.center", text(c));
    char r[32];
    std::snprintf(r, sizeof r, "%.9g", glm::length(b.hi - c));
    stats.set_text("scene.sphere.radius", r);
}

}  // namespace

int run_renderer(int argc, char** argv, CLI::App& app, RenderOptions& opt, const RendererProgram& renderer) {
    const std::string name = app.get_name();
    if (auto status = cli::parse(app, argc, argv)) return *status;
    try {
        if (auto status = check_arguments(app, opt, renderer)) return *status;
        auto t0 = std::chrono::steady_clock::now();
        if (needs_image_module(opt.output)) preload_image_io();  // on a thread of its own, while the scene loads
        RenderJob job;
        job.threads = resolve_threads(opt.threads);  // the mesh is read on them too
        job.input = load_scene(opt.scene_path, opt.user_path, opt.limits,
                               renderer.polygon_limit ? renderer.polygon_limit() : PlacedScene::PolygonLimit::Placed,
                               job.threads);
        if (auto status = frame(app, opt, job)) return *status;
        if (opt.crease) job.input.user.crease = opt.crease;
        job.options = opt;
        job.progress = !opt.quiet;
        Stats stats;
        stats.set_seconds("time.parse", job.input.parse_seconds);
        stats.set_seconds("time.place", job.input.place_seconds);
        const bool want_stats = opt.stats || !opt.stats_json.empty();
        scene_stats(job.input.scene, want_stats, stats);
        stats.set("width", job.width);
        stats.set("height", job.height);
        if (!opt.crop.empty()) {
            stats.set("crop.x0", job.window.x0);
            stats.set("crop.y0", job.window.y0);
            stats.set("crop.x1", job.window.x1);
            stats.set("crop.y1", job.window.y1);
        }
        stats.set("threads", job.threads);
        auto t1 = std::chrono::steady_clock::now();
        Image img;
        const int fp = watch_fp([&] { img = renderer.render(job, stats); });
        auto t2 = std::chrono::steady_clock::now();
        // Any NaN or infinity made anywhere in the render (docs/numerics.md).
        stats.set("fp.invalid", (fp & FE_INVALID) ? 1 : 0);
        stats.set("fp.divide_by_zero", (fp & FE_DIVBYZERO) ? 1 : 0);
        stats.set("fp.overflow", (fp & FE_OVERFLOW) ? 1 : 0);
        stats.set_seconds("time.render", std::chrono::duration<double>(t2 - t1).count());

        WriteOptions w;
        w.mono = opt.mono;
        w.gamma = opt.gamma;
        w.threads = job.threads;
        std::ostringstream secs;
        secs << std::fixed << std::setprecision(3) << std::chrono::duration<double>(t2 - t0).count();
        // How the image was made, readable with `oiiotool --info -v`.
        const std::string scene_digest = hex64(scene_hash(job.input.scene));
        std::string crop;
        if (!opt.crop.empty())
            for (int v : opt.crop) crop.append(crop.empty() ? " --crop " : " ").append(std::to_string(v));
        const std::string options = renderer.settings() + " --size " + std::to_string(job.width) + " " +
                                    std::to_string(job.height) + crop + (opt.mono ? " --mono" : "") +
                                    (opt.gamma != 1.0 ? " --gamma " + std::to_string(opt.gamma) : "") +
                                    (opt.crease ? " --crease " + std::to_string(*opt.crease) : "");
        w.attributes = {{"Software", name + " " SR_VERSION},
                        {"ImageDescription", name + " " + opt.scene_path + " " + opt.user_path + " " + options},
                        {"sr:Renderer", name},
                        {"sr:Options", options},
                        {"sr:RenderSeconds", secs.str()},
                        {"sr:SceneHash", scene_digest},
                        {"sr:SettingsHash", hex64(settings_hash(job.input.user, options))}};
        stats.set_text("hash.scene", scene_digest);
        if (want_stats) stats.set_text("hash.image", hex64(image_hash(img)));
        write_image(opt.output, img, w);
        auto t3 = std::chrono::steady_clock::now();
        stats.set_seconds("time.write", std::chrono::duration<double>(t3 - t2).count());
        stats.set_seconds("time.total", std::chrono::duration<double>(t3 - t0).count());
        if (opt.stats) stats.print(std::cout);
        if (!opt.stats_json.empty()) {
            std::ostringstream js;
            stats.print_json(js);
            write_file_atomically(opt.stats_json, js.str());
        }
        return cli::stdout_checked(name, 0);
    } catch (const InputError& e) {
        std::cerr << e.report() << "\n";
        return 2;
    } catch (const RuntimeFailure& e) {
        std::cerr << name << ": error: " << e.what() << "\n";
        return 1;
    } catch (const std::bad_alloc&) {
        std::cerr << name << ": error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << name << ": error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace sr
