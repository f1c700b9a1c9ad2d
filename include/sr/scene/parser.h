#pragma once
/// The object-file grammar (spec §1). The parser reads tokens and drives an ObjectBuilder;
/// it knows nothing of how objects are stored.
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/scene/error.h"

namespace sr {

/// One transform of a `call` statement, as written.
struct Transform {
    enum class Kind { Translate, Rotate, Scale, Mirror };
    Kind kind;
    glm::dvec3 value{0.0};  ///< translate: offset; scale: factors; rotate: (degrees, 0, 0)
    int axis = 0;           ///< rotate / mirror: 0 = x, 1 = y, 2 = z
    FileLoc loc;            ///< where the transform's keyword stands
};

/// A vertex name as written in a `P` statement.
struct VertexRef {
    std::string name;
    FileLoc loc;
};

/// What the parser calls, statement by statement. Implementations throw InputError on
/// semantic errors (undefined names, duplicates); the parser adds the source line.
class ObjectBuilder {
public:
    virtual ~ObjectBuilder() = default;
    virtual void define(const std::string& name, const FileLoc& loc) = 0;
    virtual void vertex(const std::string& name, const glm::dvec3& p, const FileLoc& loc) = 0;
    virtual void polygon(const glm::vec3& color, const std::vector<VertexRef>& vertices,
                         const FileLoc& loc) = 0;
    virtual void call(const std::string& name, const FileLoc& name_loc,
                      const std::vector<Transform>& transforms, const FileLoc& loc) = 0;
    virtual void defend(const FileLoc& loc) = 0;
};

/// Parses the object file at `path` (and the files it includes) into `builder`.
void parse_object_file(const std::string& path, ObjectBuilder& builder);
/// Parses object-file text; `file_name` names it in messages, includes resolve from the
/// current folder.
void parse_object_text(std::string_view text, const std::string& file_name, ObjectBuilder& builder);

/// A colour name of spec §1 or `#RRGGBB`, components 0..1; false if it is neither.
bool parse_color(std::string_view word, glm::vec3& out);

/// Whether `s` is an object name: `[A-Za-z_][A-Za-z0-9_.-]*`.
bool is_object_name(std::string_view s);

/// Reads a whole file; throws InputError at FILE:1:1 if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace sr
