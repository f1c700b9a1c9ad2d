#pragma once
/// Helpers shared by the tests: a scratch folder, files from strings, running the
/// programs in build/bin, and scenes parsed from strings.
#include <string>

#include "sr/app/image_file.h"
#include "sr/geometry/placed_scene.h"
#include "sr/geometry/scene.h"
#include "sr/file/user_file.h"

/// 1 in a sanitizer build (ASan or TSan): it reserves more address space than the
/// address-space limits some tests set allow, so those tests skip there.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SRTEST_UNDER_SANITIZER 1
#else
#define SRTEST_UNDER_SANITIZER 0
#endif

namespace srtest {

/// A fresh empty folder for one test, removed when the object goes away.
class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::string& path() const { return path_; }
    /// Writes `text` to `name` inside the folder; returns the full path.
    std::string write(const std::string& name, const std::string& text) const;
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

struct RunResult {
    int status = -1;  ///< exit status (or 128 + signal)
    std::string out, err;
};

/// `s` quoted for the shell: in single quotes, each single quote inside written '\''.
std::string shell_quote(const std::string& s);

/// Runs `build/bin/PROGRAM ARGS` (ARGS is a shell-quoted string) and captures its output.
RunResult run_program(const std::string& program, const std::string& args, const std::string& stdin_text = "");

/// Runs a shell command line and captures its output.
RunResult run_command(const std::string& command, const std::string& stdin_text = "");

/// The full path of a program in build/bin.
std::string program_path(const std::string& program);

/// Parses object-file text and flattens it (throws sr::InputError on bad input).
sr::Scene scene_from_text(const std::string& object_text);
/// Parses object-file text into the placed scene softgra draws (throws sr::InputError).
sr::PlacedScene placed_from_text(const std::string& object_text);
/// Parses user-file text (throws sr::InputError on bad input).
sr::UserSettings user_from_text(const std::string& user_text);

/// Reads an image through OpenImageIO as linear floats (channels 1 or 3, others dropped).
sr::Image read_image(const std::string& path, int* channels = nullptr);

bool file_exists(const std::string& path);
std::string read_text(const std::string& path);

}  // namespace srtest
