// Binary STL, read in one pass over the bytes already in memory (mesh_import.h): an 80-byte
// header, a little-endian 32-bit triangle count, then 50 bytes a triangle (a normal, three
// corners as 32-bit floats, two attribute bytes). ASCII STL goes to Assimp.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "sr/file/mesh_import.h"
#include "vertex_merge.h"

namespace sr {

namespace {
constexpr std::size_t kHeader = 84, kTriangle = 50;
}  // namespace

bool looks_like_binary_stl(std::string_view bytes) {
    if (bytes.size() < kHeader) return false;
    std::uint32_t count;
    std::memcpy(&count, bytes.data() + 80, 4);  // little-endian, as x86 and STL are
    return count > 0 && bytes.size() == kHeader + kTriangle * std::uint64_t(count);
}

MeshData read_binary_stl(const InputFile& in) {
    const std::string_view b = in.bytes;
    std::uint32_t count;
    std::memcpy(&count, b.data() + 80, 4);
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
                throw InputError(FileLoc{in.name, 1, 1}, "face " + std::to_string(std::uint64_t(t) + 1) +
                                                             " has a vertex coordinate that is not a finite number");
            mesh.corners[3 * std::size_t(t) + k] = merge.add(p);
        }
        mesh.starts[t + 1] = 3 * (t + 1);
    }
    mesh.positions = merge.take();
    return mesh;
}

}  // namespace sr
