#pragma once
/// The command line every generator shares (docs/tools.md): `--name NAME` anywhere, `-o FILE`, `--help`,
/// `--version`, argument checks, and the mapping of failures to exit codes — 0 success,
/// 2 bad arguments or input (one message on stderr, nothing on stdout), 1 a failed write.
#include <functional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "mesh_writer.h"
#include "sr/app/command_line.h"

namespace sr::tools {

/// A bad argument: exit status 2 with this message.
class BadArguments : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The most facets a generator writes: the renderers' default polygon limit.
inline constexpr double max_facets = 20'000'000;

/// The options every generator has.
struct GeneratorOptions {
    std::string name;    ///< --name: the define name (default: the tool's name)
    std::string output;  ///< -o FILE, or empty or "-" for stdout
};

/// Adds `--name`, `-o`, `--help` and `--version` to a generator's app.
void add_generator_options(CLI::App& app, GeneratorOptions& opt);

/// `text` as a finite number > 0, else BadArguments naming `what`.
double positive_number(const std::string& what, const std::string& text);
/// `text` as an integer ≥ `min` (and ≤ 1,000,000), else BadArguments naming `what`.
int count(const std::string& what, const std::string& text, int min);
/// `text` if it is a colour of docs/scene-format.md (a name or #RRGGBB), else BadArguments.
std::string color(const std::string& what, const std::string& text);
/// BadArguments unless `facets` ≤ max_facets.
void check_facets(double facets);

/// Parses argv with `app`, builds the mesh, names it, checks it (finite coordinates, no
/// zero-area facet) and writes it to stdout in one piece, or to -o FILE; returns the exit
/// status.
int run_generator(int argc, char** argv, CLI::App& app, const GeneratorOptions& opt, const std::function<Mesh()>& build);

}  // namespace sr::tools
