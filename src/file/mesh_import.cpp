#include "sr/file/mesh_import.h"

#include "sr/file/lexer.h"
#include "mesh_errors.h"
#include "vertex_merge.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <new>
#include <type_traits>

#ifdef SR_HAVE_ASSIMP
#include <glm/common.hpp>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "sr/util/memory.h"
#endif

namespace sr {

bool looks_like_object_file(std::string_view text, std::string* first) {
    const std::string_view word = first_word(text);
    if (first) {
        first->clear();
        for (char c : word) first->push_back(std::isprint(static_cast<unsigned char>(c)) ? c : '?');
    }
    return word == "define" || word == "include" || word.empty();
}

bool looks_like_obj(std::string_view text) {
    const std::string_view word = first_word(text, "#");
    for (const char* k : {"v", "vn", "vt", "vp", "f", "o", "g", "s", "l", "p", "mtllib", "usemtl"})
        if (word == k) return true;
    return false;
}

void ObjectBuilder::mesh(const std::string& name, MeshData mesh, const FileLoc& at) {
    define(name, at);
    std::vector<std::string> names(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        names[v] = mesh_vertex_name(static_cast<std::uint32_t>(v));
        vertex(names[v], mesh.positions[v], at);
    }
    std::vector<VertexRef> refs;
    for (std::size_t k = 0; k < mesh.polygon_count(); ++k) {
        refs.clear();
        for (std::uint32_t c = mesh.starts[k]; c < mesh.starts[k + 1]; ++c) refs.push_back({names[mesh.corners[c]], at});
        polygon(mesh.colors[k], refs, at);
    }
    defend(at);
}

namespace {

bool ply_blank(char c) { return c == ' ' || c == '\t'; }

}  // namespace

// Before Assimp reads a PLY body (and before ours does): Assimp 5.2 reads a header without
// an `end_header` line forever, and one whose `end_header` is followed by a vertical tab
// too; it allocates what an `element` line announces before it reads a byte of it. Every
// input that starts with "ply" is held to it: its `end_header` line holds that word and
// blanks only.
void mesh_errors::check_ply_header(const InputFile& in) {
    const std::string_view b = in.bytes;
    auto line_end = [&](std::size_t from) { return std::min(b.find('\n', from), b.size()); };
    auto words_at = [&](std::size_t from) {  // a line without its leading blanks and its line end
        while (from < b.size() && ply_blank(b[from])) ++from;
        if (from >= b.size()) return std::string_view();  // past the end: a first line without its end
        return b.substr(from, std::min(b.find_first_of("\r\n", from), b.size()) - from);
    };
    auto starts_with_word = [](std::string_view words, std::string_view w) {
        return words.substr(0, w.size()) == w && (words.size() == w.size() || std::isspace(static_cast<unsigned char>(words[w.size()])));
    };
    if (b.size() < 3 || std::tolower(static_cast<unsigned char>(b[0])) != 'p' ||
        std::tolower(static_cast<unsigned char>(b[1])) != 'l' || std::tolower(static_cast<unsigned char>(b[2])) != 'y')
        return;
    // Whatever follows "ply" (Assimp 5.2 also reads "ply\n\nformat ..." for ever).
    const std::size_t second = line_end(0) + 1;
    struct Element {
        std::size_t line, count_at;
        std::string_view name, count_text;
        std::uint64_t count;  ///< at most 10^18: more is as good as infinite here
    };
    std::vector<Element> elements;
    for (std::size_t line = second; line < b.size(); line = line_end(line) + 1) {
        const std::string_view words = words_at(line);
        const std::size_t words_at_offset = static_cast<std::size_t>(words.data() - b.data());
        if (starts_with_word(words, "end_header")) {
            for (std::size_t k = words_at_offset + 10; k < b.size() && b[k] != '\n'; ++k)
                if (!ply_blank(b[k]) && b[k] != '\r')
                    throw InputError(locate(b, k, in.name), "PLY header: 'end_header' must end its line",
                                     words_at(line));
            const std::uint64_t body = b.size() - std::min(line_end(line) + 1, b.size());
            for (const Element& e : elements)
                if (e.count > body)
                    throw InputError(locate(b, e.count_at, in.name),
                                     "PLY element '" + std::string(e.name) + "' announces " + std::string(e.count_text) +
                                         " instances, more than the " + std::to_string(body) +
                                         " bytes after the header can hold",
                                     words_at(e.line));
            return;
        }
        if (!starts_with_word(words, "element")) continue;
        // element NAME COUNT
        std::size_t q = 7;
        while (q < words.size() && ply_blank(words[q])) ++q;
        const std::size_t name_start = q;
        while (q < words.size() && !ply_blank(words[q])) ++q;
        const std::string_view name = words.substr(name_start, q - name_start);
        while (q < words.size() && ply_blank(words[q])) ++q;
        std::size_t d = q;
        std::uint64_t count = 0;
        for (; d < words.size() && std::isdigit(static_cast<unsigned char>(words[d])); ++d)
            count = std::min<std::uint64_t>(count * 10 + static_cast<std::uint64_t>(words[d] - '0'), 1'000'000'000'000'000'000);
        elements.push_back({line, words_at_offset + q, name, words.substr(q, d - q), count});
    }
    throw InputError(locate(b, b.size(), in.name), "PLY header does not end: no 'end_header' line before the end of the file");
}

namespace {

/// A binary STL whose triangle count, at 50 bytes each, gives the file's size only in 32
/// bits: Assimp 5.2 checks it so, and would read the count's facets past the file's end.
void refuse_wrapped_stl(const InputFile& in) {
    const std::string_view b = in.bytes;
    if (b.size() < 84 || b.substr(0, 5) == "solid") return;
    std::uint32_t count;
    std::memcpy(&count, b.data() + 80, 4);
    const std::uint64_t size = 84 + 50 * std::uint64_t(count);
    if (size != b.size() && (size & 0xFFFFFFFFu) == b.size())
        throw InputError(FileLoc{in.name, 1, 1}, "binary STL header announces " + std::to_string(count) +
                                                     " triangles, more than its " + std::to_string(b.size()) +
                                                     " bytes hold");
}

/// The readers of our own, then, where none takes the file, `otherwise`.
template <class Otherwise>
MeshData read_own_or(const InputFile& in, std::uint64_t max_file_bytes, Otherwise&& otherwise) {
    if (looks_like_obj(in.bytes)) return read_obj(in, max_file_bytes);
    if (looks_like_binary_stl(in.bytes)) return read_binary_stl(in);
    refuse_wrapped_stl(in);
    MeshData mesh;
    if (read_binary_ply(in, mesh)) return mesh;
    return otherwise();
}

}  // namespace

#ifdef SR_HAVE_ASSIMP

bool mesh_import_available() { return true; }

namespace {

/// Assimp's files: the input from the bytes already read, any file it names (a material,
/// a buffer) from disk, found from the input's own folder.
class InputIOSystem : public Assimp::DefaultIOSystem {
public:
    InputIOSystem(const InputFile& in, std::string name) : in_(in), name_(std::move(name)) {}
    bool Exists(const char* file) const override { return name_ == file || DefaultIOSystem::Exists(file); }
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (name_ == file)
            return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(in_.bytes.data()), in_.bytes.size());
        return DefaultIOSystem::Open(file, mode);
    }
    void Close(Assimp::IOStream* file) override { delete file; }

private:
    const InputFile& in_;
    std::string name_;
};

/// The name Assimp is given for `in`: the file's own (its extension chooses the reader), or
/// for a stream a name whose extension says what its bytes look like.
std::string assimp_name(const InputFile& in) {
    if (in.regular) return in.name;
    const std::string_view b = in.bytes;
    if (b.substr(0, 3) == "ply") return "stdin.ply";
    if (b.substr(0, 5) == "solid" || looks_like_binary_stl(b)) return "stdin.stl";
    return "stdin";
}

/// Assimp's error, with the name it was given for a stream ("stdin", "stdin.ply") put back
/// as the input's own.
std::string assimp_error(const Assimp::Importer& importer, const std::string& given, const std::string& name) {
    std::string e = importer.GetErrorString();
    if (given != name) {
        const std::string from = '"' + given + '"', to = "'" + name + "'";
        for (std::size_t at = e.find(from); at != std::string::npos; at = e.find(from, at + to.size())) e.replace(at, from.size(), to);
    }
    return e;
}

}  // namespace

MeshData read_with_assimp(const InputFile& in) {
    const FileLoc at{in.name, 1, 1};
    // Said plainly, not in the words of a reader Assimp could not choose.
    if (in.bytes.empty()) throw NotAMesh(at, "empty file: no mesh in it");
    mesh_errors::check_ply_header(in);
    // Assimp holds about 8 bytes for each byte of a binary mesh it reads (vertices as floats
    // per face corner, faces, its own copies): a mesh that would not fit in half of what this
    // process may use is refused here, located, rather than ending in std::bad_alloc.
    constexpr std::uint64_t kAssimpBytesPerByte = 8;
    const std::uint64_t need = kAssimpBytesPerByte * in.bytes.size(), allowed = memory_budget() / 2;
    if (need > allowed)
        throw InputError(at, "a mesh of " + std::to_string(in.bytes.size() >> 20) + " MiB needs about " +
                                 std::to_string(need >> 20) + " MiB to import, more than the " +
                                 std::to_string(allowed >> 20) +
                                 " MiB allowed (half of what this process may use: physical memory, ulimit -v, "
                                 "its control group)");
    Assimp::Importer importer;
    const std::string name = assimp_name(in);
    importer.SetIOHandler(new InputIOSystem(in, name));  // the importer owns it
    const aiScene* scene = nullptr;
    try {
        scene = importer.ReadFile(name, 0);
    } catch (const std::bad_alloc&) {
        throw InputError(at, "out of memory while importing this mesh");
    }
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
        throw NotAMesh(at, std::string("not a mesh Assimp can read: ") + assimp_error(importer, name, in.name));
    // A face with a vertex the mesh does not have (Assimp's PLY reader does not check) or a
    // coordinate that is not finite is an error, found before any of Assimp's processing
    // (which would read past its vertices, or merge such a vertex into another).
    std::uint64_t face_number = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        for (unsigned f = 0; f < am->mNumFaces; ++f, ++face_number)
            for (unsigned k = 0; k < am->mFaces[f].mNumIndices; ++k) {
                const unsigned v = am->mFaces[f].mIndices[k];
                if (v >= am->mNumVertices) throw mesh_errors::missing_vertex(at, face_number + 1, v, am->mNumVertices);
                const aiVector3D& p = am->mVertices[v];
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                    throw mesh_errors::not_finite(at, face_number + 1);
            }
    }
    // Node transforms applied; the importer's own vertex joining is not enough (it keeps
    // apart vertices whose normals differ, as STL's do), so positions are merged below.
    scene = importer.ApplyPostProcessing(aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices);
    if (!scene) throw InputError(at, std::string("not a mesh Assimp can read: ") + assimp_error(importer, name, in.name));
    MeshData mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        glm::vec3 color(1.0f);
        if (am->mMaterialIndex < scene->mNumMaterials) {
            const aiMaterial* material = scene->mMaterials[am->mMaterialIndex];
            aiColor3D c;
            // Assimp invents a grey "DefaultMaterial" for files that name none: that is no colour.
            if (material->GetName() != aiString(AI_DEFAULT_MATERIAL_NAME) &&
                material->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
                color = glm::clamp(glm::vec3(c.r, c.g, c.b), 0.0f, 1.0f);
        }
        // Vertices at the same position one, within this mesh (as our own readers merge).
        static_assert(std::is_same_v<ai_real, float>, "Assimp's coordinates are merged as floats");
        const std::uint32_t base = static_cast<std::uint32_t>(mesh.positions.size());
        VertexMerge merge(am->mNumVertices);
        std::vector<std::uint32_t> index(am->mNumVertices);
        for (unsigned v = 0; v < am->mNumVertices; ++v) {
            const aiVector3D& p = am->mVertices[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;  // a vertex no face uses
            index[v] = base + merge.add(glm::vec3(p.x, p.y, p.z));
        }
        merge.append_to(mesh.positions);
        for (unsigned f = 0; f < am->mNumFaces; ++f) {
            const aiFace& face = am->mFaces[f];
            if (face.mNumIndices < 3) continue;  // a point or a line
            for (unsigned k = 0; k < face.mNumIndices; ++k) mesh.corners.push_back(index[face.mIndices[k]]);
            mesh.starts.push_back(static_cast<std::uint32_t>(mesh.corners.size()));
            mesh.colors.push_back(color);
        }
    }
    if (mesh.polygon_count() == 0) throw NotAMesh(at, "not a mesh: it has no faces of 3 or more vertices");
    return mesh;
}

MeshData read_mesh(const InputFile& in, std::uint64_t max_file_bytes) {
    return read_own_or(in, max_file_bytes, [&] { return read_with_assimp(in); });
}

#else

bool mesh_import_available() { return false; }

MeshData read_with_assimp(const InputFile& in) {
    throw NotAMesh(FileLoc{in.name, 1, 1}, "this build reads no mesh through Assimp (built without it)");
}

MeshData read_mesh(const InputFile& in, std::uint64_t max_file_bytes) {
    return read_own_or(in, max_file_bytes, [&]() -> MeshData {
        throw NotAMesh(FileLoc{in.name, 1, 1}, "not a Wavefront OBJ, binary STL or binary PLY file, and this build "
                                               "reads no other mesh format (built without Assimp)");
    });
}

#endif

}  // namespace sr
