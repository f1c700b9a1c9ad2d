// libFuzzer target: arbitrary bytes as an input of the renderers, read by the entry they
// use (sr::load_scene: the file read once, its format told from its first bytes, then an
// object file, our Wavefront OBJ reader or Assimp's PLY / STL readers, then the placed
// scene), as a regular file or as standard input (a pipe), and as a user file. The first
// byte chooses how (see kModes); the rest is the file. sr::InputError is the normal answer
// to bad input; anything else (a crash, a sanitizer report, another exception, a huge
// allocation, an error without a place in the file) is a finding. Built by fuzz/build.sh;
// run it in an empty working folder (fuzz/README.md).
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "sr/app/load.h"
#include "sr/file/mesh_import.h"
#include "sr/util/error.h"

namespace {

// The companions written in the working folder: a valid user file for the object modes, a
// valid object file for the user-file modes, an OBJ file that reads its materials from the
// input (the material mode) and a material file for the inputs' OBJ files to name.
const char* const kUserFile = "companion-user.txt";
const char* const kObjectFile = "companion-object.obj";
const char* const kMeshFile = "companion-mesh.obj";
const char* const kMaterialFile = "companion.mtl";
bool verbose = false;  // SR_FUZZ_VERBOSE set: say what each input gave (to reproduce a finding)

enum class Role { Object, User, Material };
struct Mode {
    Role role;
    const char* path;  ///< the file the input is written to; "-" for standard input
};
// The extension is what Assimp's reader is chosen by for a regular file (our own readers
// look at the content only): only ones whose Assimp reader opens no other file but an
// OBJ's material files (see may_name_outside).
constexpr Mode kModes[8] = {
    {Role::Object, "input.obj"}, {Role::Object, "input.ply"}, {Role::Object, "input.stl"}, {Role::Object, "-"},
    {Role::User, "input.txt"},   {Role::User, "-"},           {Role::Object, "input.ply"}, {Role::Material, "input.mtl"},
};

bool contains_nocase(std::string_view text, std::string_view word) {
    for (std::size_t i = 0; i + word.size() <= text.size(); ++i) {
        std::size_t k = 0;
        while (k < word.size() && std::tolower(static_cast<unsigned char>(text[i + k])) == word[k]) ++k;
        if (k == word.size()) return true;
    }
    return false;
}

bool has_separator(std::string_view text) {
    return text.find('/') != std::string_view::npos || text.find('\\') != std::string_view::npos;
}

/// Whether reading `text` can open a file it names outside the working folder, such as
/// /dev/zero or /dev/stdin: a path with a separator ('\\' too: Assimp turns it into '/') in
/// an `include` (object file: anywhere, as its name may follow on another line) or on a
/// line with `mtllib` (OBJ, ours and Assimp's; a line ends at LF at the latest).
bool may_name_outside(std::string_view text) {
    if (!has_separator(text)) return false;
    if (contains_nocase(text, "include")) return true;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = text.substr(start, end - start);
        if (contains_nocase(line, "mtllib") && has_separator(line)) return true;
        start = end + 1;
    }
    return false;
}

/// Whether a stream of `text` reaches one of our readers or Assimp's PLY or STL reader: a
/// stream Assimp is not told the format of (see assimp_name in src/file/mesh_import.cpp) is
/// tried against every format it reads, some of which open the files they name.
bool stream_format_known(std::string_view text) {
    if (sr::looks_like_object_file(text) || sr::looks_like_obj(text)) return true;
    if (text.substr(0, 3) == "ply" || text.substr(0, 5) == "solid") return true;
    if (text.size() < 84) return false;
    std::uint32_t count = 0;
    std::memcpy(&count, text.data() + 80, 4);
    return count > 0 && 84 + 50 * std::uint64_t(count) <= text.size();  // read_input stops there
}

void write_file(const char* path, std::string_view text) {
    FILE* f = std::fopen(path, "wb");
    if (!f || std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fclose(f) != 0) {
        std::perror(path);
        std::abort();
    }
}

/// Makes standard input a pipe that holds `text` and then ends.
void stdin_from(std::string_view text) {
    int fds[2];
    if (::pipe(fds) != 0) std::abort();
    if (text.size() > 65536 && ::fcntl(fds[1], F_SETPIPE_SZ, static_cast<int>(text.size())) < 0) std::abort();
    if (!text.empty() && ::write(fds[1], text.data(), text.size()) != static_cast<ssize_t>(text.size())) std::abort();
    ::close(fds[1]);
    if (::dup2(fds[0], 0) < 0) std::abort();
    ::close(fds[0]);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    verbose = std::getenv("SR_FUZZ_VERBOSE") != nullptr;
    write_file(kUserFile, "eye 0 0 5\nlook 0 0 0\nsize 8 8\nlight 1 2 3 1\n");
    write_file(kObjectFile, "define t\nV1 0 0 0;\nV2 1 0 0;\nV3 0 1 0;\nP white V1 V2 V3;\ndefend;\n");
    write_file(kMeshFile, "mtllib input.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 3 2 1\n");
    write_file(kMaterialFile, "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0.5\n");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const Mode mode = kModes[data[0] % 8];
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    if (may_name_outside(text)) return 0;
    const bool from_stdin = std::string_view(mode.path) == "-";
    if (from_stdin && mode.role == Role::Object && !stream_format_known(text)) return 0;
    if (from_stdin)
        stdin_from(text);
    else
        write_file(mode.path, text);

    sr::Limits limits;
    limits.max_depth = 16;
    limits.max_polygons = 100000;
    limits.max_placed = 10000000;
    limits.max_bytes = 64u << 20;          // far below the fuzzer's 2 GB memory limit
    limits.max_file_bytes = 1u << 20;
    try {
        const char* object = mode.role == Role::Object ? mode.path : mode.role == Role::Material ? kMeshFile : kObjectFile;
        sr::SceneInput in = sr::load_scene(object, mode.role == Role::User ? mode.path : kUserFile, limits);
        // Touch the result so that the work cannot be skipped.
        volatile std::size_t n = in.scene.placements().size() + in.scene.objects().size() + in.user.lights.size();
        (void)n;
        if (verbose) std::fprintf(stderr, "read: %llu polygons placed\n", (unsigned long long)in.scene.placed_polygons());
    } catch (const sr::InputError& e) {
        // Bad input is reported at a place in the file, and formatting the report must not crash.
        if (e.loc().file.empty() || e.loc().line < 1 || e.loc().column < 1) {
            std::fprintf(stderr, "InputError without a place: %s\n", e.report().c_str());
            std::abort();
        }
        volatile std::size_t n = e.report().size();
        (void)n;
        if (verbose) std::fprintf(stderr, "%s\n", e.report().c_str());
    }
    // Gone before the next input, so that each input is read alone (Assimp's OBJ reader, for
    // one, reads INPUT.mtl beside an input.obj that names no material file it finds).
    if (!from_stdin) std::remove(mode.path);
    return 0;
}
