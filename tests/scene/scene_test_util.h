#pragma once
/// Helpers for the scene-library tests: the headline of the error a text provokes, and
/// running softgra on texts written to a scratch folder.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sr/file/library.h"
#include "sr/file/parser.h"
#include "sr/file/user_file.h"
#include "sr/geometry/flatten.h"
#include "sr/geometry/scene.h"
#include "sr/util/error.h"
#include "support/input_errors.h"
#include "support/test_support.h"

namespace scenetest {

/// A user file that is valid and cheap to render (used where the object file is on trial).
inline const char* const kGoodUser = "eye 0 0 10\nlook 0 0 0\nsize 8 6\nlight 5 5 5 1\n";
/// An object file that is valid (used where the user file is on trial).
inline const char* const kGoodObject =
    "define tri\n  V1 -1 -1 0;\n  V2 1 -1 0;\n  V3 0 1 0;\n  P white V1 V2 V3;\ndefend;\n";

// The error headlines of texts and files (support/input_errors.h).
using srtest::object_error;
using srtest::object_file_error;
using srtest::user_error;

inline std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// The names of the entries of a folder, sorted.
inline std::vector<std::string> folder_entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// Runs softgra on `object_text` and `user_text` (written to scene.obj and user.txt in a
/// fresh folder) and checks that it fails as bad input: status 2, stderr's first line is
/// `expected` with "{obj}" / "{user}" standing for the files' paths, and no output (nor
/// a temporary file) was written. With `mesh_note`, the line may go on with
/// " (and <why it is not a mesh either>)": the programs also read mesh files, and say so
/// for a file whose first word is neither `define` nor `include`.
inline void expect_softgra_input_error(const std::string& object_text, const std::string& user_text,
                                       std::string expected, const std::string& extra_args = "",
                                       bool mesh_note = false) {
    srtest::TempDir dir;
    const std::string obj = dir.write("scene.obj", object_text);
    const std::string user = dir.write("user.txt", user_text);
    for (auto [key, value] : {std::pair<std::string, std::string>{"{obj}", obj}, {"{user}", user}})
        for (std::size_t at; (at = expected.find(key)) != std::string::npos;) expected.replace(at, key.size(), value);
    const std::string out = dir.file("out.png");
    srtest::RunResult r = srtest::run_program("softgra", obj + " " + user + " -o " + out + " --quiet " + extra_args);
    EXPECT_EQ(r.status, 2) << r.err;
    const std::string line = first_line(r.err);
    if (mesh_note && line != expected) {
        EXPECT_TRUE(line.starts_with(expected + " (and ")) << line << "\nexpected: " << expected;
    } else {
        EXPECT_EQ(line, expected);
    }
    EXPECT_FALSE(srtest::file_exists(out));
    EXPECT_EQ(folder_entries(dir.path()), (std::vector<std::string>{"scene.obj", "user.txt"}));
}

}  // namespace scenetest
