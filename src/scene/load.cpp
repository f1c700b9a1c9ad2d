#include "sr/scene/load.h"

#include <chrono>
#include <filesystem>
#include <fstream>

#include "sr/scene/mesh_import.h"

namespace sr {

ObjectLibrary load_objects(const std::string& path, const Limits& limits) {
    std::string head(4096, '\0');
    {
        std::ifstream in(path, std::ios::binary);
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(in.gcount()));
    }
    // The paper's format, or a file that cannot be opened (its parser says so).
    if (looks_like_object_file(head) || !std::filesystem::is_regular_file(path))
        return load_object_file(path, limits);
    ObjectLibrary lib(limits);
    try {
        import_mesh(path, std::filesystem::path(path).stem().string(), lib);
    } catch (const InputError& mesh_error) {
        // Not a mesh either: say what the object-file parser finds, at the offending token
        // (spec §1: FILE:LINE:COL of it, not 1:1), with the importer's reason added.
        try {
            return load_object_file(path, limits);
        } catch (const InputError& e) {
            throw InputError(e.loc(),
                             e.message() + " (and not a mesh: tried Wavefront OBJ, PLY, STL and the other formats "
                                           "Assimp reads; " + mesh_error.message() + ")",
                             e.source_line());
        }
    }
    return lib;
}

SceneInput load_scene(const std::string& object_path, const std::string& user_path, const Limits& limits) {
    using clock = std::chrono::steady_clock;
    auto t0 = clock::now();
    SceneInput in;
    in.user = parse_user_file(user_path);
    ObjectLibrary lib = load_objects(object_path, limits);
    auto t1 = clock::now();
    in.scene = flatten(lib);
    auto t2 = clock::now();
    in.parse_seconds = std::chrono::duration<double>(t1 - t0).count();
    in.flatten_seconds = std::chrono::duration<double>(t2 - t1).count();
    return in;
}

}  // namespace sr
