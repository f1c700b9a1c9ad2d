#include "sr/app/command_line.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sr/file/lexer.h"
#include "sr/util/atomic_file.h"
#include "sr/util/suggest.h"

namespace sr::cli {

const std::vector<std::pair<std::string, std::vector<std::string>>>& renderer_only_options() {
    static const std::vector<std::pair<std::string, std::vector<std::string>>> only = {
        {"softgra", {"--shading", "--wireframe"}},
        {"raca",
         {"--no-shadows", "--normals", "--accel", "--aa-threshold", "--aa-depth", "--aa-samples", "--aa-map",
          "--max-placed"}}};
    return only;
}

namespace {

std::string format_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

/// Every long option name of `app`, with its dashes.
std::vector<std::string> option_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* o : app.get_options())
        for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    return names;
}

/// "unknown option 'NAME'", with the nearest option `app` has, or whose option it is.
std::string unknown_option_message(const CLI::App& app, const std::string& name) {
    const std::string here = app.get_name();
    // The nearest of this program's options and, for a renderer, the other renderer's own
    // (a slip or a cut may mean either): the other's said as the other's.
    std::vector<std::string> candidates = option_names(app);
    const std::size_t own = candidates.size();
    std::string other_program;
    for (const auto& [program, options] : renderer_only_options())
        if (program != here && (here == "softgra" || here == "raca")) {
            other_program = program;
            candidates.insert(candidates.end(), options.begin(), options.end());
        }
    const std::string best = nearest_word(name, candidates);
    const auto own_end = candidates.begin() + static_cast<std::ptrdiff_t>(own);
    if (!best.empty() && std::find(candidates.begin(), own_end, best) == own_end)  // theirs
        return "unknown option '" + name + "' (" + (best == name ? "" : "'" + best + "' is ") + "an option of " +
               other_program + ", not " + here + ")";
    return "unknown option '" + name + "'" + (best.empty() ? "" : " (did you mean '" + best + "'?)");
}

/// A count of values CLI11 refused ("--size: At least 2 required but received 1", "--size: 1
/// required W H missing"), said in the programs' words; other messages as they are.
std::string reworded(const CLI::App& app, const std::string& what) {
    const std::size_t colon = what.find(": ");
    if (colon == std::string::npos) return what;
    const std::string name = what.substr(0, colon), rest = what.substr(colon + 2);
    auto values = [](int n) { return std::to_string(n) + (n == 1 ? " value" : " values"); };
    const CLI::Option* option = app.get_option_no_throw(name);
    const int takes = option ? std::max(1, option->get_expected_min()) : 1;
    int wanted = 0, got = 0;
    if (std::sscanf(rest.c_str(), "At least %d required but received %d", &wanted, &got) == 2)
        return name + " needs " + values(wanted) + ", found " + std::to_string(got);
    if (std::sscanf(rest.c_str(), "At Most %d required but received %d", &wanted, &got) == 2)
        return name + " is given more than once (it takes " + values(takes) + ")";
    if (std::sscanf(rest.c_str(), "Exactly %d required but received %d", &wanted, &got) == 2)
        return name + " takes " + values(wanted) + ", found " + std::to_string(got);
    if (rest.ends_with(" missing") && std::sscanf(rest.c_str(), "%d required", &wanted) == 1)
        return name + " needs " + values(takes) + ", found none";
    return what;
}

/// A short option written with '=' ("-o=out.png", which would name the file "=out.png"),
/// or "".
std::string short_option_with_equals(const CLI::App& app, int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        if (arg == "-h" || arg == "--help" || arg == "--version") return "";  // they come first
    }
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        if (arg.size() < 3 || arg[0] != '-' || arg[1] == '-' || arg[2] != '=') continue;
        for (const CLI::Option* o : app.get_options())
            for (const std::string& n : o->get_snames()) {
                if (n != arg.substr(1, 1) || o->get_expected_max() == 0) continue;  // a flag: CLI11 says so
                const std::string value = arg.substr(3);
                if (value.empty()) return "-" + n + " needs a value: write -" + n + " VALUE";
                const std::vector<std::string>& longs = o->get_lnames();
                return "'" + arg + "' would give -" + n + " the value '=" + value + "': write -" + n + " " + value +
                       (longs.empty() ? "" : " or --" + longs.front() + "=" + value);
            }
    }
    return "";
}

/// What an argument the parser did not take means: a misspelled option (with the nearest
/// real one), or a positional too many.
std::string unexpected(const CLI::App& app, const std::vector<std::string>& left) {
    for (const std::string& arg : left)
        if (arg.size() > 1 && arg[0] == '-') return unknown_option_message(app, arg.substr(0, arg.find('=')));
    return left.empty() ? std::string("unexpected argument") : "unexpected argument '" + left.front() + "'";
}

/// The first argument that looks like an option `app` does not have (not a negative
/// number, nothing after "--"), or "".
std::string unknown_option(const CLI::App& app, int argc, char** argv) {
    std::vector<std::string> known = option_names(app);
    for (const CLI::Option* o : app.get_options())
        for (const std::string& n : o->get_snames()) known.push_back("-" + n);
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        if (arg.size() < 2 || arg[0] != '-') continue;
        double number = 0;
        if (parse_decimal(arg, number)) continue;  // a value such as -5
        const std::string name = arg.substr(0, arg.find('='));
        if (std::find(known.begin(), known.end(), name) == known.end()) return name;
    }
    return "";
}

}  // namespace

std::optional<int> parse(CLI::App& app, int argc, char** argv) {
    std::string what = short_option_with_equals(app, argc, argv);
    try {
        if (what.empty()) {
            app.parse(argc, argv);
            return std::nullopt;
        }
    } catch (const CLI::CallForHelp& e) {
        return stdout_checked(app.get_name(), app.exit(e));
    } catch (const CLI::CallForAllHelp& e) {
        return stdout_checked(app.get_name(), app.exit(e));
    } catch (const CLI::CallForVersion& e) {
        return stdout_checked(app.get_name(), app.exit(e));
    } catch (const CLI::ExtrasError&) {
        what = unexpected(app, app.remaining());
    } catch (const CLI::RequiredError& e) {
        // A misspelled option is the mistake to name before what it left missing
        // (softgra --shadding alone says so, not "SCENE is required").
        const std::string name = unknown_option(app, argc, argv);
        what = name.empty() ? e.what() : unknown_option_message(app, name);
    } catch (const CLI::ParseError& e) {
        what = reworded(app, e.what());
    }
    for (char& c : what)
        if (c == '\n' || c == '\r') c = ' ';
    while (!what.empty() && what.back() == ' ') what.pop_back();
    std::cerr << app.get_name() << ": error: " << what << " (see " << app.get_name() << " --help)\n";
    return 2;
}

int stdout_checked(const std::string& program, int status) {
    std::cout.flush();
    const bool lost = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
    if (!lost) return status;
    std::cerr << program << ": error: cannot write to stdout\n";
    return status == 0 ? 1 : status;
}

std::string output_clash(std::initializer_list<std::pair<const char*, const std::string*>> outputs) {
    for (auto a = outputs.begin(); a != outputs.end(); ++a)
        for (auto b = a + 1; b != outputs.end(); ++b)
            if (!a->second->empty() && !b->second->empty() && same_file(*a->second, *b->second))
                return std::string(a->first) + " and " + b->first + " name the same file ('" + *b->second +
                       "'): one would overwrite the other";
    return "";
}

void set_conventions(CLI::App& app) {
    app.set_help_flag("-h,--help", "Print this help and exit");
    app.set_version_flag("--version", app.get_name() + " " SR_VERSION, "Print the version and exit");
    app.allow_windows_style_options(false);
    app.positionals_at_end(false);
}

namespace {

class UsageFormatter : public CLI::Formatter {
public:
    explicit UsageFormatter(std::string usage) : usage_(std::move(usage)) {}
    std::string make_usage(const CLI::App*, std::string) const override { return "Usage: " + usage_ + "\n"; }

private:
    std::string usage_;
};

}  // namespace

void set_usage(CLI::App& app, const std::string& usage) { app.formatter(std::make_shared<UsageFormatter>(usage)); }

CLI::Validator number(double lo, double hi, bool above_lo) {
    std::string range;
    if (std::isinf(hi)) range = (above_lo ? "> " : ">= ") + format_number(lo);
    else range = "in " + std::string(above_lo ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + "]";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double v = 0;
            if (!parse_decimal(text, v)) {
                const std::string why = beyond_double(text);
                return why.empty() ? "expected a decimal number, found '" + text + "'"
                                   : "'" + text + "' " + why + " (expected a number " + range + ")";
            }
            if (v < lo || (above_lo && v == lo) || v > hi) return "expected a number " + range + ", found " + text;
            return {};
        },
        range);
}

CLI::Validator whole(long long lo, long long hi) {
    const std::string range = hi == std::numeric_limits<long long>::max()
                                  ? ">= " + std::to_string(lo)
                                  : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            long long v = 0;
            // Decimal digits, a sign allowed ('+' as the number options take it); written
            // back as plain decimal, for CLI11 would read a leading 0 as octal (010 was 8).
            const bool plus = !text.empty() && text[0] == '+';
            const char* first = text.data() + (plus ? 1 : 0);  // at the string's terminating 0 if nothing follows
            const bool sign_ok = *first != '-' || (lo < 0 && !plus);
            const auto [end, ec] = std::from_chars(first, text.data() + text.size(), v);
            if (!sign_ok || text.size() == (plus ? 1u : 0u) || end != text.data() + text.size() ||
                ec == std::errc::invalid_argument)
                return "expected a whole number " + range + ", found '" + text + "'";
            if (ec == std::errc::result_out_of_range)  // a 64-bit integer's range: the sign says which end
                return "'" + text + "' is too " + (text[0] == '-' ? "small" : "large") + " (expected a whole number " +
                       range + (hi == std::numeric_limits<long long>::max() ? ", at most " + std::to_string(hi) : "") +
                       ")";
            if (v < lo || v > hi) return "expected a whole number " + range + ", found " + text;
            text = std::to_string(v);
            return {};
        },
        range);
}

std::string describe_bounds(const Box& b) {
    if (b.empty()) return "empty";
    const glm::dvec3 c = 0.5 * b.lo + 0.5 * b.hi;
    char buf[256];
    std::snprintf(buf, sizeof buf, "min %.9g %.9g %.9g  max %.9g %.9g %.9g  centre %.9g %.9g %.9g  radius %.9g", b.lo.x,
                  b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z, c.x, c.y, c.z, glm::length(b.hi - c));
    return buf;
}

int grid_of(const std::string& value) {
    for (int n = 1; n <= 16; ++n)
        if (value == std::to_string(n) + "x" + std::to_string(n)) return n;
    return 0;
}

CLI::Validator grid_or_none() {
    return CLI::Validator(
        [](std::string& v) -> std::string {
            const std::string given = v;
            for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));  // 3X3, NONE
            return v == "none" || grid_of(v) > 0 ? "" : "expected none or NxN with N in 1..16, found '" + given + "'";
        },
        "");
}

CLI::Option* add_crease(CLI::App& app, std::optional<double>& target, const std::string& modes) {
    return app
        .add_option_function<double>(
            "--crease", [&target](const double& degrees) { target = degrees; },
            "Crease angle in degrees for the vertex normals (" + modes +
                "): at a vertex, each polygon's corner averages only the polygons whose normals lie within DEG "
                "of its own, so sharper edges stay hard (overrides the user file's crease; default: every "
                "polygon at the vertex, as 180 gives)")
        ->check(number(0, 180, true))
        ->type_name("DEG");
}

std::string list_in_words(const std::vector<std::string>& words) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i)
        out.append(i == 0 ? "" : i + 1 == words.size() ? " or " : ", ").append(words[i]);
    return out;
}

CLI::Validator choice_validator(std::vector<std::pair<std::string, std::string>> names_to_values) {
    std::vector<std::string> names;
    for (const auto& p : names_to_values) names.push_back(p.first);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            for (const auto& [name, value] : names_to_values)
                if (text.size() == name.size() &&
                    std::equal(text.begin(), text.end(), name.begin(), [](char a, char b) {
                        return std::tolower(static_cast<unsigned char>(a)) == b;
                    })) {
                    text = value;
                    return {};
                }
            return "expected " + list_in_words(names) + ", found '" + text + "'" + did_you_mean(text, names);
        },
        "");
}

void warn(const CLI::App& app, const std::string& what) { std::cerr << app.get_name() << ": warning: " << what << "\n"; }

}  // namespace sr::cli
