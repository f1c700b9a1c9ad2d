#include "sr/file/read_objects.h"

#include <filesystem>
#include <fstream>

#include "sr/file/mesh_import.h"
#include "sr/file/parser.h"

namespace sr {

ObjectLibrary read_objects(const std::string& path, const Limits& limits) {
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

}  // namespace sr
