// libFuzzer target: arbitrary bytes through the object-file parser and flatten, and
// through the user-file parser. sr::InputError is the normal answer to bad input;
// anything else (a crash, a sanitizer report, another exception, a huge allocation)
// is a finding. Built by fuzz/build.sh, not by the CMake build.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sr/util/error.h"
#include "sr/geometry/flatten.h"
#include "sr/file/library.h"
#include "sr/file/parser.h"
#include "sr/geometry/scene.h"
#include "sr/file/user_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // `include` resolves paths against the working folder (run the fuzzer in an empty
    // one, see README.md); a '/' could reach any file on the machine (/dev/zero,
    // /dev/stdin), so such inputs are not tried.
    if (text.find("include") != std::string_view::npos && text.find('/') != std::string_view::npos) return 0;

    sr::Limits limits;
    limits.max_depth = 16;
    limits.max_polygons = 100000;
    limits.max_bytes = 64u << 20;  // far below the fuzzer's 2 GB memory limit
    try {
        sr::ObjectLibrary lib(limits);
        sr::parse_object_text(text, "fuzz.obj", lib);
        sr::Scene scene = sr::flatten(lib);
        // Touch the result so that the work cannot be skipped.
        volatile std::size_t n = scene.polygons.size() + scene.nodes.size();
        (void)n;
    } catch (const sr::InputError& e) {
        volatile std::size_t n = e.report().size();  // formatting the report must not crash either
        (void)n;
    }
    try {
        sr::UserSettings u = sr::parse_user_text(text, "fuzz.txt");
        volatile double f = u.fov;
        (void)f;
    } catch (const sr::InputError& e) {
        volatile std::size_t n = e.report().size();
        (void)n;
    }
    return 0;
}
