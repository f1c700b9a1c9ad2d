#pragma once
/// The command-line convention every program follows (docs/cli.md): options before or
/// after the positionals; --help and --version print and exit 0; a usage error is one
/// `PROGRAM: error: WHAT` line on stderr, with a hint where one helps, and exit status 2;
/// numbers are decimal and finite, enumerations take only their names. The programs' own
/// header (CLI11 shows in it), not installed.
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>

#include "sr/geometry/placed_scene.h"

namespace sr::cli {

/// Parses argv into `app`. Returns nothing when the program should go on, else the exit
/// status it should return (0 after --help or --version, 2 after a usage error).
std::optional<int> parse(CLI::App& app, int argc, char** argv);

/// A program's last step: `status`, unless what it wrote to stdout could not all be
/// written (a full disk, a pipe closed with SIGPIPE ignored): then one line
/// `PROGRAM: error: cannot write to stdout` and status 1 (or `status` if that is a failure
/// already).
int stdout_checked(const std::string& program, int status);

/// The options only one of the two renderers has, by program: given to the other, the
/// usage error says whose an option is ("'--wireframe' is an option of softgra, not raca").
const std::vector<std::pair<std::string, std::vector<std::string>>>& renderer_only_options();

/// The outputs of one run that name one file (sr::same_file), said as "A and B name the
/// same file ('NAME'): one would overwrite the other" for the first such pair of options
/// (an empty name is no output); "" if none do.
std::string output_clash(std::initializer_list<std::pair<const char*, const std::string*>> outputs);

/// Sets the options every program has: --help, --version (PROGRAM VERSION), the layout.
void set_conventions(CLI::App& app);

/// Shows `usage` (e.g. "check NX NZ [SIZE [COLOR1 COLOR2]] [OPTIONS]") as the help's usage
/// line, where the one CLI11 writes cannot say which optional positionals go together.
void set_usage(CLI::App& app, const std::string& usage);

/// A number: decimal (not nan, inf or hexadecimal), within [lo, hi] — or (lo, hi] where
/// `above_lo`. The help shows `what`.
CLI::Validator number(double lo, double hi, bool above_lo = false);
/// A whole number: decimal digits (a '+', or a '-' only if lo < 0), within [lo, hi]. It
/// rewrites the value as plain decimal, so add it with ->transform(): CLI11 itself would
/// read 010 as octal 8.
CLI::Validator whole(long long lo, long long hi);

/// An option taking one of the words of `choices` (any case) into an enum: only those
/// words; a wrong one is "expected a, b or c, found 'x'". Help shows `a|b|c` and the default.
template <class E>
CLI::Option* add_choice(CLI::App& app, const std::string& name, E& target,
                        const std::vector<std::pair<std::string, E>>& choices, const std::string& help,
                        const std::string& default_name);

/// The extent of a box of points, for a user placing or framing them: "min X Y Z  max X Y Z
/// centre X Y Z  radius R" (the sphere about the box's centre through its corners).
std::string describe_bounds(const Box& box);

/// N for an `NxN` value with N in 1..16 (a supersampling grid), 0 for anything else.
int grid_of(const std::string& value);

/// An option that is `none` or an NxN grid (grid_of).
CLI::Validator grid_or_none();

/// The option `--crease DEG` (0..180) into `target`: smooth shading's crease angle (docs/
/// user-file.md's `crease`), which it overrides. `modes` names what uses vertex normals.
CLI::Option* add_crease(CLI::App& app, std::optional<double>& target, const std::string& modes);

/// "a, b or c".
std::string list_in_words(const std::vector<std::string>& words);

/// `PROGRAM: warning: WHAT` on stderr (an option that does nothing in the chosen mode).
void warn(const CLI::App& app, const std::string& what);

// ---- implementation of the template ----

CLI::Validator choice_validator(std::vector<std::pair<std::string, std::string>> names_to_values);

template <class E>
CLI::Option* add_choice(CLI::App& app, const std::string& name, E& target,
                        const std::vector<std::pair<std::string, E>>& choices, const std::string& help,
                        const std::string& default_name) {
    std::vector<std::pair<std::string, std::string>> map;
    std::string names;
    for (const auto& [word, value] : choices) {
        map.emplace_back(word, std::to_string(static_cast<long long>(value)));
        names += (names.empty() ? "" : "|") + word;
    }
    return app.add_option(name, target, help)->transform(choice_validator(map))->type_name(names)->default_str(default_name);
}

}  // namespace sr::cli
