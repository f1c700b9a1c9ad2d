#pragma once
/// Parsing argv with CLI11 the same way in every program: --help and --version print and
/// exit 0; a usage error prints one `PROGRAM: error: …` line and exits 2.
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace sr {

/// Parses argv into `app`. Returns nothing when the program should go on, else the exit
/// status it should return (0 after --help or --version, 2 after a usage error).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
        return std::nullopt;
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::string what = e.what();
        for (char& c : what)
            if (c == '\n' || c == '\r') c = ' ';
        while (!what.empty() && what.back() == ' ') what.pop_back();
        std::cerr << app.get_name() << ": error: " << what << " (see " << app.get_name() << " --help)\n";
        return 2;
    }
}

}  // namespace sr
