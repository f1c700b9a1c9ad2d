// lathe PROFILE [N [COLOR]]: a surface of revolution about the y axis from a profile file.
#include <iostream>
#include <iterator>

#include "profile.h"
#include "shapes.h"
#include "sr/file/input.h"
#include "sr/file/parser.h"
#include "tool_cli.h"

int main(int argc, char** argv) {
    CLI::App app{"lathe: turns a profile of 'radius height' lines (a file, or - for stdin) about the y axis\n"
                 "in N steps. Walking along the profile (radius to the right, height up), the surface faces\n"
                 "to the right: list a solid's outline counter-clockwise, e.g. bottom to top on its outer wall.",
                 "lathe"};
    sr::tools::GeneratorOptions gen;
    std::string path, n = "24", color = "white";
    bool closed = false, loop = false;
    sr::tools::add_generator_options(app, gen);
    sr::cli::set_usage(app, "lathe PROFILE [N [COLOR]] [OPTIONS]");
    app.add_option("PROFILE", path, "Profile file, or - to read standard input")->required();
    app.add_option("N", n, "Steps about the y axis (>= 3)")->capture_default_str();
    app.add_option("COLOR", color, "Colour name or #RRGGBB")->capture_default_str();
    auto* closed_flag = app.add_flag("--closed", closed, "Cap an end off the axis with one N-gon");
    app.add_flag("--loop", loop, "Join the last point to the first (a ring, like a torus)")->excludes(closed_flag);
    app.footer("Facets: N per profile segment that is not on the axis (triangles where one end has radius 0),\n"
               "plus one cap per end off the axis with --closed. See docs/tools.md.\n"
               "Example: lathe goblet.txt 48 '#C8E0FF' > goblet.obj");
    return sr::tools::run_generator(argc, argv, app, gen, [&] {
        const int steps = sr::tools::count("N", n, 3);
        const std::string c = sr::tools::color("COLOR", color);
        std::string text;
        if (path == "-")
            text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
        else
            text = std::string(sr::read_text_input(path, sr::Limits{}.max_file_bytes).bytes);
        const std::vector<sr::tools::ProfilePoint> profile = sr::tools::parse_profile(text, path == "-" ? "<stdin>" : path);
        sr::tools::check_facets(static_cast<double>(steps) * (profile.size() + 2));
        sr::tools::Mesh m = sr::tools::revolve(profile, {steps, loop, closed, c});
        if (m.faces.empty()) throw sr::tools::BadArguments("the profile sweeps no surface (every segment lies on the axis)");
        m.comments = {"lathe " + path + " " + n + " " + color + (closed ? " --closed" : "") + (loop ? " --loop" : "") +
                      ": " + std::to_string(m.faces.size()) + " facets about the y axis"};
        return m;
    });
}
