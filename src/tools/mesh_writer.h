#pragma once
/// A polygon mesh as the generators build it, and its one writer: an object file (docs/scene-format.md)
/// with a single `define` block whose vertices are shared between neighbouring polygons.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace sr::tools {

struct Mesh {
    struct Vertex {
        std::string name;  ///< `V` followed by letters, digits or `_`
        glm::dvec3 position;
    };
    struct Face {
        std::uint32_t color;                  ///< index into Mesh::colors
        std::vector<std::uint32_t> vertices;  ///< counter-clockwise seen from outside
    };
    std::string name;                 ///< the `define` name
    std::vector<std::string> comments;  ///< written as `//` lines before the define
    std::vector<std::string> colors;  ///< colour words as the object file writes them
    std::vector<Vertex> vertices;
    std::vector<Face> faces;

    /// Adds a vertex; returns its index.
    std::uint32_t add_vertex(std::string vertex_name, const glm::dvec3& p);
    /// Adds a colour word; returns its index.
    std::uint32_t add_color(std::string word);
};

/// The shortest decimal text that reads back as exactly `x` (std::to_chars); `-0` is `0`.
std::string format_number(double x);

/// Writes `mesh` as one object file: comments, `define NAME`, one `V` line per vertex,
/// one `P` line per face, `defend;`.
void write_object(std::ostream& out, const Mesh& mesh);

}  // namespace sr::tools
