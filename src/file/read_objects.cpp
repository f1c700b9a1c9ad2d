#include "sr/file/read_objects.h"

#include <cctype>
#include <cstring>
#include <filesystem>
#include <utility>

#include "sr/file/mesh_import.h"
#include "sr/file/parser.h"
#include "sr/file/user_file.h"
#include "sr/util/suggest.h"

namespace sr {

namespace {

/// How to read an object input, from its first bytes. The paper's format and OBJ are text,
/// so that an endless or binary stream stops at its first control byte; any other regular
/// file is bytes for the mesh readers (its size is known). Another stream is read as bytes
/// only if it starts like PLY or binary STL (whose 84-byte header announces its length),
/// else as text (ASCII STL, or the first control byte ends it).
Reading object_reading(std::string_view head, bool regular, std::uint64_t max_bytes) {
    if (looks_like_object_file(head) || looks_like_obj(head)) return {};
    if (regular) return {Content::Binary};
    if (head.substr(0, 4) == "ply\n" || head.substr(0, 5) == "ply\r\n") return {Content::Binary};
    if (head.substr(0, 5) != "solid" && head.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, head.data() + 80, 4);  // little-endian, as x86 and STL are
        const std::uint64_t length = 84 + 50 * std::uint64_t(count);
        if (count > 0 && length <= max_bytes) return {Content::BinaryStl, length};
    }
    return {};
}

/// An object name from a file name: its stem, with what names cannot hold turned into '_'.
std::string object_name_of(const std::string& file) {
    std::string name = std::filesystem::path(file).stem().string();
    for (char& c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) c = '_';
    if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) name = "mesh_" + name;
    return name;
}

}  // namespace

void read_objects(const std::string& path, ObjectBuilder& builder, std::uint64_t max_file_bytes, int threads) {
    // A Wavefront OBJ is read as its lines arrive: a large mesh is never held as text.
    ObjReader obj(input_name(path), input_folder(path), max_file_bytes, threads);
    bool streamed = false;
    const InputFile in = read_input(path, max_file_bytes, [&](std::string_view head, bool regular) {
        Reading r = object_reading(head, regular, max_file_bytes);
        if (r.content == Content::Text && looks_like_obj(head)) {
            r.sink = &obj;
            streamed = true;
        }
        return r;
    });
    if (streamed) return builder.mesh(object_name_of(in.name), obj.finish(), FileLoc{in.name, 1, 1});
    try {
        read_objects(in, builder, max_file_bytes);
    } catch (const InputError& e) {
        if (e.loc().file != in.name || !looks_like_user_file(in.bytes)) throw;
        throw e.reworded(e.message() + " (this looks like a user file: the object file comes first, then the user "
                                       "file)");
    }
}

void read_objects(const InputFile& in, ObjectBuilder& builder, std::uint64_t max_file_bytes) {
    // The paper's format, or what is plainly meant as it: a misspelled first keyword, or a
    // '#' comment (in a file that is not OBJ): its own error then says what to fix.
    std::string first;
    const bool object_file = looks_like_object_file(in.bytes, &first);
    const bool meant_as_one = !first.empty() && !looks_like_obj(in.bytes) &&
                              (first[0] == '#' || !nearest_word(first, {"define", "include"}).empty());
    if (object_file || meant_as_one) return parse_object_input(in, builder, max_file_bytes);
    MeshData mesh;
    try {
        mesh = read_mesh(in, max_file_bytes);
    } catch (const NotAMesh& mesh_error) {
        // Not a mesh either: say what the object-file parser finds, at the offending token
        // (FILE:LINE:COL of it, not 1:1), with the importer's reason added.
        try {
            parse_object_input(in, builder, max_file_bytes);
        } catch (const InputError& e) {
            const char* tried = mesh_import_available() ? "Wavefront OBJ, PLY, STL and the other formats Assimp reads"
                                                        : "Wavefront OBJ, binary STL and binary PLY (this build has no Assimp for other formats)";
            throw e.reworded(e.message() + " (and not a mesh: tried " + tried + "; " + mesh_error.message() + ")");
        }
        throw;
    }
    builder.mesh(object_name_of(in.name), std::move(mesh), FileLoc{in.name, 1, 1});
}

ObjectLibrary read_objects(const std::string& path, const Limits& limits, int threads) {
    ObjectLibrary lib(limits);
    read_objects(path, lib, limits.max_file_bytes, threads);
    return lib;
}

}  // namespace sr
