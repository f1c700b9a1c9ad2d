#pragma once
/// Meshes from other tools (Wavefront OBJ, PLY, STL, and whatever else Assimp reads),
/// recognised by content and fed to an ObjectBuilder as one object. Optional: without
/// Assimp at build time, mesh_import_available() is false and only the paper's format reads.
#include <string>
#include <string_view>

#include "sr/file/builder.h"

namespace sr {

/// Whether this build can read meshes.
bool mesh_import_available();

/// Whether `text` is in the paper's object-file format: its first word (after a byte-order
/// mark, white space and `//` comments) is `define` or `include`. Fills `first_word`.
bool looks_like_object_file(std::string_view text, std::string* first_word = nullptr);

/// Reads the mesh at `path` as one object called `name`: vertices at the same position
/// within one mesh are shared (so Gouraud and Phong stay smooth), faces keep their
/// winding, each face takes its material's diffuse colour (white without one); faces of
/// fewer than 3 vertices (points, lines) are skipped. Throws InputError at FILE:1:1.
void import_mesh(const std::string& path, const std::string& name, ObjectBuilder& builder);

}  // namespace sr
