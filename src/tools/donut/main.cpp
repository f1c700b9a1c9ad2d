// donut R r [NU NV [COLOR]]: a torus about the y axis (docs/tools.md).
#include "shapes.h"
#include "tool_cli.h"

int main(int argc, char** argv) {
    CLI::App app{"donut: a torus about the y axis, centred on the origin: ring radius R, tube radius r < R,\n"
                 "NU steps about the y axis by NV steps about the tube. Writes an object file to stdout (or -o FILE).",
                 "donut"};
    sr::tools::GeneratorOptions gen;
    std::string ring, tube, nu = "24", nv = "12", color = "white";
    sr::tools::add_generator_options(app, gen);
    sr::cli::set_usage(app, "donut R r [NU NV [COLOR]] [OPTIONS]");
    app.add_option("R", ring, "Ring radius: axis to the tube's centre (> r)")->required();
    app.add_option("r", tube, "Tube radius (> 0)")->required();
    app.add_option("NU", nu, "Steps about the y axis (>= 3)")->capture_default_str();
    app.add_option("NV", nv, "Steps about the tube (>= 3)")->capture_default_str();
    app.add_option("COLOR", color, "Colour name or #RRGGBB")->capture_default_str();
    app.footer("Facets: NU*NV quads; vertices: NU*NV, shared (closed surface). Example: donut 1 0.3 > donut.obj");
    return sr::tools::run_generator(argc, argv, app, gen, [&] {
        const double big = sr::tools::positive_number("R", ring), small = sr::tools::positive_number("r", tube);
        if (app.count("NU") && !app.count("NV"))
            throw sr::tools::BadArguments("NU given without NV: give both counts or neither");
        if (!(small < big)) throw sr::tools::BadArguments("r must be < R, found r = " + tube + ", R = " + ring);
        const int u = sr::tools::count("NU", nu, 3), v = sr::tools::count("NV", nv, 3);
        sr::tools::check_facets(static_cast<double>(u) * v);
        sr::tools::Mesh m = sr::tools::donut(big, small, u, v, sr::tools::color("COLOR", color));
        m.comments = {"donut " + ring + " " + tube + " " + nu + " " + nv + " " + color + ": " +
                      std::to_string(m.faces.size()) + " quads about the y axis"};
        return m;
    });
}
