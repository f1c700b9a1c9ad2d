#pragma once
// What the mesh readers (ours and the Assimp path, mesh_import.cpp) say alike: the errors of
// a face, and the check of a PLY header before either reads its body.
#include <cstdint>
#include <string>

#include "sr/file/input.h"

namespace sr::mesh_errors {

/// Face `face` (from 1) names vertex `vertex` of a mesh of `count`.
inline InputError missing_vertex(const FileLoc& at, std::uint64_t face, std::uint64_t vertex, std::uint64_t count) {
    return InputError(at, "face " + std::to_string(face) + " names vertex " + std::to_string(vertex) +
                              ", but the mesh has " + std::to_string(count) + " vertices (numbered from 0)");
}

/// Face `face` (from 1) has a coordinate that is not finite.
inline InputError not_finite(const FileLoc& at, std::uint64_t face) {
    return InputError(at, "face " + std::to_string(face) + " has a vertex coordinate that is not a finite number");
}

/// Checks the header of what Assimp's PLY reader takes for PLY (an input starting "ply",
/// in any case): it must end (an `end_header` line), and no element
/// may announce more instances than there are bytes after the header. Throws InputError at
/// the place; returns for what is no PLY.
void check_ply_header(const InputFile& in);

}  // namespace sr::mesh_errors
