// check NX NZ [SIZE [COLOR1 COLOR2]]: a checkerboard floor (docs/tools.md).
#include "shapes.h"
#include "tool_cli.h"

int main(int argc, char** argv) {
    CLI::App app{"check: NX x NZ squares of side SIZE in the plane y = 0, centred on the origin, facing +y.\n"
                 "Writes an object file to stdout; the square at the smallest x and z has COLOR1.",
                 "check"};
    sr::tools::GeneratorOptions gen;
    std::string nx = "", nz = "", size = "1", color1 = "white", color2 = "black";
    sr::tools::add_generator_options(app, gen);
    sr::cli::set_usage(app, "check NX NZ [SIZE [COLOR1 COLOR2]] [OPTIONS]");
    app.add_option("NX", nx, "Squares along x (>= 1)")->required();
    app.add_option("NZ", nz, "Squares along z (>= 1)")->required();
    app.add_option("SIZE", size, "Side of a square (> 0)")->capture_default_str();
    app.add_option("COLOR1", color1, "Colour of the square at the smallest x and z, and every other one")
        ->capture_default_str();
    app.add_option("COLOR2", color2, "The other colour")->capture_default_str();
    app.footer("Facets: NX*NZ squares; vertices: (NX+1)*(NZ+1), shared. Example: check 8 8 0.5 > floor.obj");
    return sr::tools::run_generator(argc, argv, app, gen, [&] {
        const int x = sr::tools::count("NX", nx, 1), z = sr::tools::count("NZ", nz, 1);
        if (app.count("COLOR1") && !app.count("COLOR2"))
            throw sr::tools::BadArguments("COLOR1 given without COLOR2: give both colours or neither");
        sr::tools::check_facets(static_cast<double>(x) * z);
        sr::tools::Mesh m = sr::tools::checkerboard(x, z, sr::tools::positive_number("SIZE", size),
                                                    sr::tools::color("COLOR1", color1),
                                                    sr::tools::color("COLOR2", color2));
        m.comments = {"check " + nx + " " + nz + " " + size + " " + color1 + " " + color2 + ": " +
                      std::to_string(m.faces.size()) + " squares in y = 0, facing +y"};
        return m;
    });
}
