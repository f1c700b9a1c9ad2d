// lint: warns, as a compiler does, about what in an object file (and a user file) renders
// badly. The checks are declared in checks.h; docs/lint.md explains each warning.
#include <iostream>

#include <CLI/CLI.hpp>

#include "checks.h"
#include "sr/app/command_line.h"
#include "sr/file/input.h"
#include "sr/file/parser.h"
#include "sr/geometry/flatten.h"
#include "sr/file/user_file.h"

int main(int argc, char** argv) {
    CLI::App app{"lint: warns about what renders badly in an object file (and a user file)", "lint"};
    sr::cli::set_conventions(app);
    std::string scene, user;
    bool werror = false, bounds = false;
    app.add_option("SCENE", scene, "Object file (the paper's format, or a mesh); - reads standard input")->required();
    app.add_option("USER", user, "User file (optional): its glossiness is checked too");
    app.add_flag("--werror", werror, "Exit with status 1 when there is any warning");
    app.add_flag("--bounds", bounds, "Also print the extent of the scene as rendered: its box and a sphere around it");
    app.footer(
        "Checks: non-planar, concave, zero-area and sliver polygons; repeated vertices; T-junctions;\n"
        "inconsistent winding between neighbours; coordinates too large for single precision; gloss 0 or\n"
        "above 10^4; notes (which do not count) for mirrored calls. Warnings go to stdout as\n"
        "FILE:LINE:COL: warning: WHAT, the count to stderr. Exit status: 0 (also with warnings),\n"
        "1 warnings with --werror, 2 bad input or usage.\n"
        "Example:\n  lint scene.obj user.txt --werror\nWhat each warning means: docs/lint.md");
    if (auto status = sr::cli::parse(app, argc, argv)) return *status;
    try {
        sr::lint::RecordingLibrary rec;
        sr::lint::read_objects(scene, rec);
        std::string user_text;
        if (!user.empty()) {
            user_text = std::string(sr::read_text_input(user, sr::Limits{}.max_file_bytes).bytes);
            sr::parse_user_text(user_text, user);  // bad input is an error, as in the renderers
        }
        // What the renderers refuse as placed (a vertex beyond the range they compute with,
        // transforms that overflow), refused here too, before any warning.
        const sr::PlacedScene placed(rec.library(), sr::PlacedScene::PolygonLimit::Stored);
        std::vector<sr::lint::Diagnostic> found = sr::lint::lint_objects(rec);
        if (!user.empty()) sr::lint::check_gloss(user_text, user, {}, found);
        std::size_t warnings = 0;
        for (const sr::lint::Diagnostic& d : found) {
            std::cout << sr::lint::format(d) << "\n";
            warnings += d.kind == sr::lint::Diagnostic::Kind::Warning;
        }
        if (bounds) std::cout << "bounds: " << sr::cli::describe_bounds(placed.bounds()) << "\n";
        const int status = sr::cli::stdout_checked("lint", werror && warnings > 0 ? 1 : 0);  // before the count
        std::cerr << warnings << (warnings == 1 ? " warning" : " warnings") << "\n";
        return status;
    } catch (const sr::InputError& e) {
        std::cerr << e.report() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "lint: error: " << e.what() << "\n";
        return 1;
    }
}
