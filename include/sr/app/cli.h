#pragma once
/// What softgra and raca share on the command line: the common options, the checks made
/// before any work, loading, the write, --stats, and the mapping of failures to exit codes
/// (0 success, 2 bad input or usage, 1 any other failure). The programs' own header (CLI11
/// shows in it), not installed.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sr/app/image_file.h"
#include "sr/app/load.h"
#include "sr/util/stats.h"

namespace sr {

struct RenderOptions {
    std::string scene_path, user_path, output;
    std::vector<int> size;  ///< --size W H, overriding the user file
    std::vector<int> crop;  ///< --crop X0 Y0 X1 Y1: render only that window of the image
    int threads = 0;        ///< 0: all cores
    bool quiet = false, stats = false, mono = false;
    std::string stats_json;  ///< --stats-json FILE
    double gamma = 1.0;
    std::optional<double> crease;  ///< --crease DEG, overriding the user file (each renderer adds the option)
    Limits limits;
};

/// What a renderer gets: the loaded scene, the resolved options and image size.
struct RenderJob {
    SceneInput input;
    RenderOptions options;
    int width = 0, height = 0;  ///< the full image
    PixelWindow window;         ///< the pixels to render and write: --crop, else the whole image
    int threads = 1;
    bool progress = false;  ///< show a progress line (stderr is a terminal and not --quiet)
};

/// One renderer, as the shared command line drives it.
struct RendererProgram {
    /// Checks the renderer's own options before any work: 0 if they are fine, else the exit
    /// status (2 a usage error, 1 an output that cannot be written) with `why`; a warning
    /// (cli::warn) for an option that does nothing in the chosen mode.
    std::function<int(const RenderOptions&, std::string& why)> check;
    /// Renders the job, adding its own statistics.
    std::function<Image(const RenderJob&, Stats&)> render;
    /// Its own options as a command line, for the image's metadata.
    std::function<std::string()> settings;
    /// What --max-polygons counts for it, once its options are read (none: the placed ones).
    std::function<PlacedScene::PolygonLimit()> polygon_limit;
};

/// Adds the options both renderers take to `app`.
void add_common_options(CLI::App& app, RenderOptions& opt);

/// Parses argv, checks every argument, loads, renders, writes OUT; returns the exit status.
int run_renderer(int argc, char** argv, CLI::App& app, RenderOptions& opt, const RendererProgram& renderer);

}  // namespace sr
