// Binary STL, read in one pass over the bytes already in memory (mesh_import.h): an 80-byte
// header, a little-endian 32-bit triangle count, then 50 bytes a triangle (a normal, three
// corners as 32-bit floats, two attribute bytes). ASCII STL goes to Assimp.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "sr/file/mesh_import.h"
#include "mesh_errors.h"
#include "vertex_merge.h"

namespace sr {

namespace {
constexpr std::size_t kHeader = 84, kTriangle = 50;
// STL is little-endian; its counts and floats are copied as they lie.
static_assert(std::endian::native == std::endian::little, "the STL reader reads little-endian bytes as they lie");
}  // namespace

bool looks_like_binary_stl(std::string_view bytes) {
    if (bytes.size() < kHeader) return false;
    std::uint32_t count;
    std::memcpy(&count, bytes.data() + 80, 4);  // little-endian, as x86 and STL are
    return count > 0 && bytes.size() == kHeader + kTriangle * std::uint64_t(count);
}

MeshData read_binary_stl(const InputFile& in) {
    const std::string_view b = in.bytes;
    if (!looks_like_binary_stl(b)) throw NotAMesh(FileLoc{in.name, 1, 1}, "not a binary STL file");
    std::uint32_t count;
    std::memcpy(&count, b.data() + 80, 4);
    if (3 * std::uint64_t(count) > UINT32_MAX)  // corners are numbered in 32 bits
        throw InputError(FileLoc{in.name, 1, 1}, "binary STL of " + std::to_string(count) +
                                                     " triangles: more corners than this reader numbers");
    MeshData mesh;
    mesh.corners.resize(3 * std::size_t(count));
    mesh.starts.resize(std::size_t(count) + 1);
    mesh.colors.assign(count, glm::vec3(1.0f));  // STL names no colour
    VertexMerge merge(std::size_t(count) / 2 + 1);  // a closed mesh has about half as many vertices
    for (std::uint32_t t = 0; t < count; ++t) {
        const char* tri = b.data() + kHeader + kTriangle * std::size_t(t) + 12;  // past the normal
        for (int k = 0; k < 3; ++k) {
            glm::vec3 p;
            std::memcpy(&p, tri + 12 * k, sizeof p);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                throw mesh_errors::not_finite(FileLoc{in.name, 1, 1}, std::uint64_t(t) + 1);
            mesh.corners[3 * std::size_t(t) + k] = merge.add(p);
        }
        mesh.starts[t + 1] = 3 * (t + 1);
    }
    merge.append_to(mesh.positions);
    return mesh;
}

}  // namespace sr
