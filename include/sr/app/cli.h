#pragma once
/// Option parsing and error handling shared by softgra and raca: the common options,
/// loading, the write, --stats, and the mapping of failures to exit codes
/// (0 success, 2 bad input or usage, 1 any other failure).
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sr/util/stats.h"
#include "sr/app/image_file.h"
#include "sr/app/load.h"

namespace sr {

struct RenderOptions {
    std::string scene_path, user_path, output;
    std::vector<int> size;  ///< --size W H, overriding the user file
    std::vector<int> crop;  ///< --crop X0 Y0 X1 Y1: render only that window of the image
    int threads = 0;        ///< 0: all cores
    bool quiet = false, stats = false, mono = false;
    std::string stats_json;  ///< --stats-json FILE
    double gamma = 1.0;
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

using RenderFn = std::function<Image(const RenderJob&, Stats&)>;

/// An option taking one word of `choices` (case-insensitive) into an enum, shown in
/// --help as `a|b|c` with its default.
template <class E>
CLI::Option* add_choice(CLI::App& app, const std::string& name, E& target,
                        const std::vector<std::pair<std::string, E>>& choices, const std::string& help,
                        const std::string& default_name) {
    std::string names;
    for (const auto& c : choices) names += (names.empty() ? "" : "|") + c.first;
    return app.add_option(name, target, help)
        ->transform(CLI::CheckedTransformer(choices, CLI::ignore_case).description(""))
        ->type_name(names)
        ->default_str(default_name);
}

/// Adds the options both renderers take to `app`.
void add_common_options(CLI::App& app, RenderOptions& opt);

/// Parses argv, loads, renders with `render`, writes OUT; returns the exit status.
/// `settings` lists the renderer's own options for the image's metadata.
int run_renderer(int argc, char** argv, CLI::App& app, RenderOptions& opt, const RenderFn& render,
                 const std::function<std::string()>& settings);

}  // namespace sr
