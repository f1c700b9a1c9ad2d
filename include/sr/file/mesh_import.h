#pragma once
/// Meshes from other tools, recognised by content and fed to an ObjectBuilder as one object:
/// Wavefront OBJ, binary STL and binary PLY by readers of our own (OBJ's errors located at
/// line and column), other PLY, ASCII STL and whatever else Assimp reads through Assimp
/// (optional: without it at build time, only the paper's format and our readers' read).
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/file/builder.h"
#include "sr/file/input.h"
#include "sr/util/big_array.h"

namespace sr {

/// A polygon mesh as read, before it becomes an object.
struct MeshData {
    // BigArrays (huge pages): a large mesh's arrays are tens of MB, written once.
    BigArray<glm::dvec3> positions;
    BigArray<std::uint32_t> corners;  ///< every polygon's vertex indices, polygon after polygon
    BigArray<std::uint32_t> starts{0};  ///< polygon k is corners[starts[k] .. starts[k + 1])
    BigArray<glm::vec3> colors;       ///< one per polygon, 0..1
    std::size_t polygon_count() const { return colors.size(); }
};

/// Whether this build reads the mesh formats of Assimp (ASCII PLY, ASCII STL, ...); OBJ,
/// binary STL and binary PLY always read.
bool mesh_import_available();

/// Whether `text` is in the paper's object-file format: its first word (after a byte-order
/// mark, white space and `//` comments) is `define` or `include`. Fills `first_word`.
bool looks_like_object_file(std::string_view text, std::string* first_word = nullptr);

/// Whether `text` starts like a Wavefront OBJ file: its first statement (after white space
/// and `#` comments) is one of OBJ's (v, vn, vt, f, o, g, s, mtllib, usemtl, ...).
bool looks_like_obj(std::string_view text);

/// Reads a Wavefront OBJ file: positions in double precision, faces with their vertex
/// indices (v, v/vt, v/vt/vn, v//vn; negative ones count back), each face coloured by its
/// material's diffuse colour `Kd` (white without one) from the `mtllib` files in the OBJ's
/// folder; points and lines are skipped. Throws InputError at the offending line and
/// column (a number that is not finite, an index that names no vertex).
MeshData read_obj(const InputFile& in, std::uint64_t max_file_bytes);

/// The same reader taking the OBJ's lines as they arrive (read_input's LineSink), so that
/// a large mesh is never held as text: `take` each run of lines in turn, then `finish`.
/// On several threads a long run is cut into parts read at once, the later ones into
/// parts of their own, appended in order: the same mesh and the same errors as on one.
class ObjReader : public LineSink {
public:
    /// What a mesh holds, as room reserved for it beforehand (none: its arrays grow).
    struct Room {
        std::size_t vertices = 0, faces = 0, corners = 0;
    };
    /// `name` as messages give the file, `folder` where its material files are; `threads`
    /// to read on.
    ObjReader(std::string name, std::string folder, std::uint64_t max_file_bytes, int threads = 1);
    ~ObjReader() override;
    void reserve(const Room& room);
    /// Reserves room from samples of the file, spread over it.
    void plan(std::uint64_t size, const std::function<std::string(std::uint64_t, std::size_t)>& sample) override;
    void take(std::string_view lines, int first_line) override;
    /// The mesh read; throws InputError (at 1:1) if it has no faces.
    MeshData finish();

private:
    struct Part;
    /// Reads `lines` into the mesh, on this thread.
    void read(std::string_view lines, int first_line);
    /// Reads a later part apart; false where it needs read() (obj_reader.cpp).
    static bool read_part(Part& part);
    /// Appends a part read apart; false where it cannot be (the mesh unchanged).
    bool append(const Part& part);

    std::string name_, folder_;
    std::uint64_t max_file_bytes_;
    int threads_;
    MeshData mesh_;
    std::unordered_map<std::string, glm::vec3> materials_;
    glm::vec3 color_{1.0f};  ///< the faces' colour: the material in use
    std::vector<Part> parts_;  ///< the later parts of a run, their room kept for the next
};

/// Whether `bytes` are a binary STL file: at least one triangle, and exactly the size its
/// header's triangle count announces (84 + 50 a triangle), whatever its header says.
bool looks_like_binary_stl(std::string_view bytes);

/// Reads a binary STL file (stl_reader.cpp, with or without Assimp): its triangles, white,
/// the corners at the same position (the same floats; -0 is 0) one vertex, numbered in the
/// order they first appear. Throws InputError (at FILE:1:1) for a coordinate that is not
/// finite, naming the face; NotAMesh for bytes that are not binary STL.
MeshData read_binary_stl(const InputFile& in);

/// Reads a binary PLY file (ply_reader.cpp, with or without Assimp) into `mesh` where its
/// header is one this reader takes: little- or big-endian, a `vertex` element with x, y and
/// z, a `face` element with a list `vertex_indices` (or `vertex_index`), no colour or
/// material properties (Assimp makes materials of those); other elements and properties
/// are skipped. As the Assimp path reads it: coordinates in single precision, white, the
/// vertices at the same position one (in the file's order), faces of fewer than 3 corners
/// skipped. False (nothing read) for any other header; throws InputError for a header that
/// does not end or announces more instances than the file holds (at the place), and at
/// FILE:1:1 for an index that names no vertex, a coordinate a face uses that is not finite,
/// a negative list length, or a file that ends inside an element.
bool read_binary_ply(const InputFile& in, MeshData& mesh);

/// What no mesh reader recognises (as opposed to a mesh with an error in it).
class NotAMesh : public InputError {
public:
    using InputError::InputError;
};

/// Reads a mesh through Assimp (in a build with it), whatever its format: what read_mesh
/// does for the formats our own readers leave.
MeshData read_with_assimp(const InputFile& in);

/// Reads any mesh: OBJ, binary STL and binary PLY as above, else through Assimp (vertices
/// at the same position within one of its meshes shared). A coordinate that is not finite
/// is an error naming the face. Throws NotAMesh (at FILE:1:1) for what no reader
/// recognises, InputError for a bad mesh.
MeshData read_mesh(const InputFile& in, std::uint64_t max_file_bytes);


}  // namespace sr
