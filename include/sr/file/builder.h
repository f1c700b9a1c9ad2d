#pragma once
/// What the object-file parser drives, statement by statement: the ObjectBuilder interface
/// and the values it passes. The grammar (parser.h) and the storage (library.h) meet here.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/util/error.h"

namespace sr {

struct MeshData;

/// The name a mesh's vertex `v` (from 0) has as a vertex of the paper's format: V1, V2, ...
inline std::string mesh_vertex_name(std::uint32_t v) {
    std::string name(1, 'V');
    return name.append(std::to_string(v + 1));
}

/// One transform of a `call` statement, as written.
struct Transform {
    enum class Kind { Translate, Rotate, Scale, Mirror };
    Kind kind;
    glm::dvec3 value{0.0};  ///< translate: offset; scale: factors; rotate: (degrees, 0, 0)
    int axis = 0;           ///< rotate / mirror: 0 = x, 1 = y, 2 = z
    FileLoc loc;            ///< where the transform's keyword stands
};

/// A vertex name as written in a `P` statement (a view into the text: valid during the
/// builder call it is passed to).
struct VertexRef {
    std::string_view name;
    FileLoc loc;
};

/// What the parser calls, statement by statement. Implementations throw InputError on
/// semantic errors (undefined names, duplicates); the parser adds the source line. Names
/// passed as views are valid during the call only.
class ObjectBuilder {
public:
    virtual ~ObjectBuilder() = default;
    virtual void define(const std::string& name, const FileLoc& loc) = 0;
    virtual void vertex(std::string_view name, const glm::dvec3& p, const FileLoc& loc) = 0;
    virtual void polygon(const glm::vec3& color, std::span<const VertexRef> vertices, const FileLoc& loc) = 0;
    virtual void call(const std::string& name, const FileLoc& name_loc,
                      const std::vector<Transform>& transforms, const FileLoc& loc) = 0;
    virtual void defend(const FileLoc& loc) = 0;
    /// A mesh (a file of another format) as one object called `name`, its vertices named
    /// V1, V2, ...: by default as define, vertex, polygon and defend calls (mesh_import.cpp);
    /// a builder that stores by index may take it whole (by value: it may keep its arrays).
    virtual void mesh(const std::string& name, MeshData mesh, const FileLoc& at);
};

}  // namespace sr
