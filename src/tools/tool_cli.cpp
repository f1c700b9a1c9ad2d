#include "tool_cli.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include <glm/geometric.hpp>

#include "sr/util/error.h"
#include "sr/app/command_line.h"
#include "sr/util/atomic_file.h"
#include "sr/file/lexer.h"
#include "sr/file/parser.h"
#include "sr/geometry/scene.h"
#include "sr/util/numerics.h"

namespace sr::tools {

void add_generator_options(CLI::App& app, GeneratorOptions& opt) {
    cli::set_conventions(app);
    opt.name = app.get_name();
    app.add_option("--name", opt.name, "Name of the object's define block")->capture_default_str();
    app.add_option("-o,--output", opt.output,
                   "Write the object file to FILE (whole or not at all) instead of stdout ('-': stdout)")
        ->type_name("FILE");
}

double positive_number(const std::string& what, const std::string& text) {
    double v = 0;
    if (!parse_decimal(text, v)) {
        const std::string why = beyond_double(text);
        throw BadArguments(what + ": '" + text + "' " + (why.empty() ? "is not a number" : why));
    }
    if (!(v > 0)) throw BadArguments(what + " must be > 0, found '" + text + "'");
    return v;
}

int count(const std::string& what, const std::string& text, int min) {
    constexpr int max = 1'000'000;
    int v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec == std::errc::result_out_of_range || (ec == std::errc() && end == text.data() + text.size() && v > max))
        throw BadArguments(what + " must be at most " + std::to_string(max) + ", found '" + text + "'");
    if (ec != std::errc() || end != text.data() + text.size() || text.empty())
        throw BadArguments(what + ": '" + text + "' is not a whole number");
    if (v < min) throw BadArguments(what + " must be at least " + std::to_string(min) + ", found '" + text + "'");
    return v;
}

std::string color(const std::string& what, const std::string& text) {
    glm::vec3 c;
    if (!parse_color(text, c))
        throw BadArguments(what + " must be a colour name (white, black, red, ...) or #RRGGBB, found '" + text + "'" +
                           color_hint(text));
    return text;
}

void check_facets(double facets) {
    if (facets > max_facets)
        throw BadArguments("too many facets (" + format_number(facets) + "); the most is " +
                           format_number(max_facets));
}

int run_generator(int argc, char** argv, CLI::App& app, const GeneratorOptions& opt, const std::function<Mesh()>& build) {
    const std::string tool = app.get_name();
    const std::string& name = opt.name;
    if (auto status = cli::parse(app, argc, argv)) return *status;
    if (app.count("--output") > 0 && opt.output.empty()) {  // -o '': not a way to say stdout
        std::cerr << tool << ": error: -o needs a file name ('-' for stdout) (see " << tool << " --help)\n";
        return 2;
    }
    const bool to_file = !opt.output.empty() && opt.output != "-";
    std::string why;
    if (to_file && !AtomicFile::can_write(opt.output, why)) {
        std::cerr << tool << ": error: " << why << "\n";
        return 1;
    }
    std::string text;
    try {
        if (!is_object_name(name))
            throw BadArguments("--name must be an identifier ([A-Za-z_][A-Za-z0-9_.-]*), found '" + name + "'");
        Mesh mesh = build();
        mesh.name = name;
        // What the renderers refuse, refused here: a coordinate beyond the range they compute
        // with (or one that overflowed).
        for (const Mesh::Vertex& v : mesh.vertices)
            if (!numerics::within_coordinate_range(v.position)) {
                const double worst = numerics::max_abs(v.position);
                char what[120];
                std::snprintf(what, sizeof what, "sizes too large: a coordinate reaches %g, beyond %g, the largest the renderers compute with",
                              worst, numerics::kMaxCoordinate);
                throw BadArguments(std::isfinite(worst) ? what : "sizes too large: a coordinate overflows");
            }
        std::vector<glm::dvec3> corners;
        for (const Mesh::Face& f : mesh.faces) {
            corners.clear();
            for (std::uint32_t i : f.vertices) corners.push_back(mesh.vertices[i].position);
            if (newell_normal(corners.data(), corners.size()) == glm::dvec3(0.0))
                throw BadArguments("sizes too different in scale: a facet would have zero area");
        }
        std::ostringstream out;
        write_object(out, mesh);
        text = out.str();
    } catch (const BadArguments& e) {
        std::cerr << tool << ": error: " << e.what() << "\n";
        return 2;
    } catch (const InputError& e) {
        std::cerr << e.report() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        std::cerr << tool << ": error: out of memory\n";
        return 1;
    }
    if (to_file) {
        try {
            write_file_atomically(opt.output, text);
        } catch (const RuntimeFailure& e) {
            std::cerr << tool << ": error: " << e.what() << "\n";
            return 1;
        }
        return 0;
    }
    std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
    return cli::stdout_checked(tool, 0);
}

}  // namespace sr::tools
