#include "sr/file/mesh_import.h"

#include <cctype>

#ifdef SR_HAVE_ASSIMP
#include <map>
#include <tuple>
#include <vector>

#include <glm/common.hpp>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#endif

namespace sr {

bool looks_like_object_file(std::string_view text, std::string* first_word) {
    std::size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
    for (;;) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (text.substr(i, 2) != "//") break;
        while (i < text.size() && text[i] != '\n') ++i;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != ';' && j - i < 32) ++j;
    const std::string_view word = text.substr(i, j - i);
    if (first_word) {
        first_word->clear();
        for (char c : word) first_word->push_back(std::isprint(static_cast<unsigned char>(c)) ? c : '?');
    }
    return word == "define" || word == "include" || word.empty();
}

#ifdef SR_HAVE_ASSIMP

bool mesh_import_available() { return true; }

void import_mesh(const std::string& path, const std::string& name, ObjectBuilder& b) {
    const FileLoc at{path, 1, 1};
    Assimp::Importer importer;
    // Node transforms applied; the importer's own vertex joining is not enough (it keeps
    // apart vertices whose normals differ, as STL's do), so positions are merged below.
    const aiScene* scene = importer.ReadFile(path, aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices);
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
        throw InputError(at, std::string("not a mesh Assimp can read: ") + importer.GetErrorString());
    b.define(name, at);
    std::uint64_t next_vertex = 0, faces = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* mesh = scene->mMeshes[m];
        glm::vec3 color(1.0f);
        if (mesh->mMaterialIndex < scene->mNumMaterials) {
            const aiMaterial* material = scene->mMaterials[mesh->mMaterialIndex];
            aiColor3D c;
            // Assimp invents a grey "DefaultMaterial" for files that name none: that is no colour.
            if (material->GetName() != aiString(AI_DEFAULT_MATERIAL_NAME) &&
                material->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
                color = glm::clamp(glm::vec3(c.r, c.g, c.b), 0.0f, 1.0f);
        }
        std::map<std::tuple<float, float, float>, std::string> by_position;
        std::vector<const std::string*> names(mesh->mNumVertices);
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& p = mesh->mVertices[v];
            auto [it, fresh] = by_position.emplace(std::make_tuple(p.x, p.y, p.z), std::string());
            if (fresh) {
                it->second.assign(1, 'V').append(std::to_string(++next_vertex));
                b.vertex(it->second, glm::dvec3(p.x, p.y, p.z), at);
            }
            names[v] = &it->second;
        }
        std::vector<VertexRef> refs;
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices < 3) continue;
            refs.clear();
            for (unsigned k = 0; k < face.mNumIndices; ++k) refs.push_back({*names[face.mIndices[k]], at});
            b.polygon(color, refs, at);
            ++faces;
        }
    }
    if (faces == 0) throw InputError(at, "mesh has no faces of 3 or more vertices");
    b.defend(at);
}

#else

bool mesh_import_available() { return false; }

void import_mesh(const std::string& path, const std::string&, ObjectBuilder&) {
    throw InputError(FileLoc{path, 1, 1}, "this build reads no mesh formats (built without Assimp)");
}

#endif

}  // namespace sr
