#pragma once
/// The object library: every `define` of the object files, as written (local coordinates,
/// names resolved to indices). Built by the parser through the ObjectBuilder interface.
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sr/file/builder.h"
#include "sr/file/vertex_index.h"
#include "sr/util/big_array.h"
#include "sr/util/limits.h"

namespace sr {

/// One `define` block.
struct Definition {
    struct Call {
        std::uint32_t object;  ///< index of the called definition
        glm::dmat4 matrix;     ///< the composed transforms: world = matrix * local
        FileLoc loc;
    };
    std::string name;
    FileLoc loc;
    // The arrays a large object fills grow in huge pages (BigArray): a fresh 4 KiB page costs
    // a fault, and a definition of a million polygons fills some 100 MB.
    BigArray<glm::dvec3> positions;  ///< vertex positions, in order of definition
    std::vector<std::string> vertex_names;  ///< as written; empty while they are V1, V2, ... in order (a mesh's)
    /// The polygons, compactly (as a mesh and the placed scene hold them): polygon k's
    /// local vertex indices, repeats removed, are corners[starts[k] .. starts[k + 1]).
    BigArray<std::uint32_t> corners;
    BigArray<std::uint32_t> starts{0};
    BigArray<glm::vec3> colors;       ///< one per polygon
    /// Where each polygon is written, in the definition's file (a definition is in one
    /// file); empty for a mesh (all at `loc`).
    BigArray<TextPos> polygon_pos;
    /// The first vertex written beyond the coordinate range the renderers compute with
    /// (numerics::kMaxCoordinate), and where: the refusal of the rendered object's own
    /// vertices points at it. None: kNoVertex.
    static constexpr std::uint32_t kNoVertex = ~std::uint32_t{0};
    std::uint32_t far_vertex = kNoVertex;
    TextPos far_vertex_pos;
    std::vector<Call> calls;
    std::uint64_t total_polygons = 0;  ///< after flattening, saturating at UINT64_MAX
    std::uint64_t total_corners = 0;   ///< polygon corners after flattening, saturating
    std::uint64_t total_nodes = 0;     ///< placed copies after flattening, saturating
    int depth = 1;                     ///< 1 + the deepest call chain below

    std::size_t polygon_count() const { return colors.size(); }
    /// Polygon k's local vertex indices.
    std::span<const std::uint32_t> vertices(std::size_t k) const {
        return {corners.data() + starts[k], corners.data() + starts[k + 1]};
    }
    FileLoc polygon_loc(std::size_t k) const {
        return polygon_pos.empty() ? loc : FileLoc{loc.file, polygon_pos[k].line, polygon_pos[k].column};
    }

    /// The name vertex `v` was given: as written, or a mesh's V1, V2, ...
    std::string vertex_name(std::uint32_t v) const {
        return vertex_names.empty() ? mesh_vertex_name(v) : vertex_names[v];
    }
};

/// The composed matrix of a transform list, applied in the order written (docs/scene-format.md).
glm::dmat4 compose(const std::vector<Transform>& transforms);

class ObjectLibrary : public ObjectBuilder {
public:
    explicit ObjectLibrary(Limits limits = {}) : limits_(limits) {}

    void define(const std::string& name, const FileLoc& loc) override;
    void vertex(std::string_view name, const glm::dvec3& p, const FileLoc& loc) override;
    void polygon(const glm::vec3& color, std::span<const VertexRef> vertices, const FileLoc& loc) override;
    void call(const std::string& name, const FileLoc& name_loc, const std::vector<Transform>& transforms,
              const FileLoc& loc) override;
    void defend(const FileLoc& loc) override;
    /// A mesh taken whole: its vertices by index (its positions kept, not copied), no names
    /// stored or looked up.
    void mesh(const std::string& name, MeshData mesh, const FileLoc& at) override;

    const std::vector<Definition>& definitions() const { return defs_; }
    /// The definitions themselves, for a user that keeps their arrays (the placed scene);
    /// the library is left without any.
    std::vector<Definition> take_definitions() && { return std::move(defs_); }
    /// The object to render: `scene` if defined, else the last one defined. Requires one.
    std::uint32_t root() const;
    /// Index of a definition by name, or -1.
    int find(const std::string& name) const;
    const Limits& limits() const { return limits_; }

private:
    /// Adds a polygon of the open definition, dropping consecutive repeats of a vertex.
    void add_polygon(const glm::vec3& color, const std::uint32_t* vertices, std::size_t count, const FileLoc& loc);

    Limits limits_;
    std::vector<Definition> defs_;
    std::unordered_map<std::string, std::uint32_t> by_name_;
    VertexIndex vertex_index_;            // of the open definition
    std::vector<std::uint32_t> corners_;  // the polygon being added, as indices
    bool open_ = false;
};

/// Parses an object file into a new library.
ObjectLibrary load_object_file(const std::string& path, Limits limits = {});

}  // namespace sr
