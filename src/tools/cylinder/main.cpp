// cylinder r h [N [COLOR]] [--open]: a cylinder standing on y = 0 (docs/tools.md).
#include "shapes.h"
#include "tool_cli.h"

int main(int argc, char** argv) {
    CLI::App app{"cylinder: a cylinder of radius r about the y axis from y = 0 to y = h with N sides,\n"
                 "closed by two N-gon caps unless --open. Writes an object file to stdout (or -o FILE).",
                 "cylinder"};
    sr::tools::GeneratorOptions gen;
    std::string radius, height, n = "24", color = "white";
    bool open = false;
    sr::tools::add_generator_options(app, gen);
    sr::cli::set_usage(app, "cylinder r h [N [COLOR]] [--open] [OPTIONS]");
    app.add_option("r", radius, "Radius (> 0)")->required();
    app.add_option("h", height, "Height (> 0)")->required();
    app.add_option("N", n, "Sides (>= 3)")->capture_default_str();
    app.add_option("COLOR", color, "Colour name or #RRGGBB")->capture_default_str();
    app.add_flag("--open", open, "Leave out the two caps (a tube)");
    app.footer("Facets: N side quads, plus 2 caps unless --open; vertices: 2*N, shared.\n"
               "Example: cylinder 0.5 2 32 red > pillar.obj");
    return sr::tools::run_generator(argc, argv, app, gen, [&] {
        const double r = sr::tools::positive_number("r", radius), h = sr::tools::positive_number("h", height);
        const int sides = sr::tools::count("N", n, 3);
        sr::tools::check_facets(sides + 2.0);
        sr::tools::Mesh m = sr::tools::cylinder(r, h, sides, open, sr::tools::color("COLOR", color));
        m.comments = {"cylinder " + radius + " " + height + " " + n + " " + color + (open ? " --open" : "") + ": " +
                      std::to_string(sides) + " sides" + (open ? ", open" : " and 2 caps")};
        return m;
    });
}
