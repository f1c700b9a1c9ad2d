// sphere r [NLAT NLON [COLOR]]: a sphere about the origin (docs/tools.md).
#include "shapes.h"
#include "tool_cli.h"

int main(int argc, char** argv) {
    CLI::App app{"sphere: a sphere of radius r centred on the origin: NLAT bands from pole to pole by NLON\n"
                 "steps about the y axis; triangles next to the poles. Writes an object file to stdout (or -o FILE).",
                 "sphere"};
    sr::tools::GeneratorOptions gen;
    std::string radius, nlat = "12", nlon = "24", color = "white";
    sr::tools::add_generator_options(app, gen);
    sr::cli::set_usage(app, "sphere r [NLAT NLON [COLOR]] [OPTIONS]");
    app.add_option("r", radius, "Radius (> 0)")->required();
    app.add_option("NLAT", nlat, "Bands from pole to pole (>= 2)")->capture_default_str();
    app.add_option("NLON", nlon, "Steps about the y axis (>= 3)")->capture_default_str();
    app.add_option("COLOR", color, "Colour name or #RRGGBB")->capture_default_str();
    app.footer("Facets: NLAT*NLON (2*NLON triangles, (NLAT-2)*NLON quads); vertices: (NLAT-1)*NLON + 2,\n"
               "shared (closed surface). Example: sphere 1 16 32 cyan > ball.obj");
    return sr::tools::run_generator(argc, argv, app, gen, [&] {
        const double r = sr::tools::positive_number("r", radius);
        if (app.count("NLAT") && !app.count("NLON"))
            throw sr::tools::BadArguments("NLAT given without NLON: give both counts or neither");
        const int lat = sr::tools::count("NLAT", nlat, 2), lon = sr::tools::count("NLON", nlon, 3);
        sr::tools::check_facets(static_cast<double>(lat) * lon);
        sr::tools::Mesh m = sr::tools::sphere(r, lat, lon, sr::tools::color("COLOR", color));
        m.comments = {"sphere " + radius + " " + nlat + " " + nlon + " " + color + ": " +
                      std::to_string(m.faces.size()) + " facets, triangles at the poles"};
        return m;
    });
}
