#pragma once
/// The scene as the renderers draw it: each object stored once, compactly, in its own
/// coordinates, and every placed copy of it as a matrix (the paper's objects and calls,
/// kept). Nothing is copied into world space here: the renderers place the corners they
/// need as they go, with the same arithmetic as flatten (polygon_shape.h), so a scene of a
/// billion polygons placed from a few thousand takes memory for the few thousand.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sr/file/library.h"
#include "sr/geometry/scene.h"
#include "sr/util/big_array.h"

namespace sr {

/// An axis-aligned box.
struct Box {
    glm::dvec3 lo{0.0}, hi{0.0};
    bool empty() const { return hi.x < lo.x; }
};

/// The box of `points` (empty for none).
Box box_of(std::span<const glm::dvec3> points);

/// One object of the library, as the renderers read it.
struct StoredObject {
    BigArray<glm::dvec3> positions;   ///< its vertices, in its own coordinates
    BigArray<std::uint32_t> corners;  ///< every polygon's vertex indices, polygon after polygon
    BigArray<std::uint32_t> starts;   ///< polygon k is corners[starts[k] .. starts[k + 1])
    BigArray<glm::vec3> colors;       ///< per polygon, 0..1
    Box box;                             ///< of all its vertices (empty without any)
    std::uint32_t polygon_count() const { return static_cast<std::uint32_t>(colors.size()); }
};

/// Whether polygon k of `o` is bent (polygon_shape.h, bent), decided on the object's own
/// corners: once for all its copies, and alike wherever it is asked (flatten, raca's copies).
bool bent(const StoredObject& o, std::uint32_t k);

/// One placed copy of an object.
struct Placement {
    glm::dmat4 matrix{1.0};          ///< world = matrix · local: the calls' transforms, composed as flatten does
    std::uint64_t first_polygon = 0;  ///< the index of its first polygon among all placed ones (flatten's order)
    std::uint32_t object = 0;         ///< the object placed
    std::uint32_t parent = 0;         ///< the copy whose object called it (the root: itself)
    std::uint32_t end = 0;            ///< one past its last descendant: its subtree is [this, end)
    bool mirrored = false;            ///< a reflection: polygons' corners are taken in reverse, to face outward
};

class PlacedScene {
public:
    /// Which polygons --max-polygons counts: a renderer that makes every copy's polygons
    /// counts the placed ones; one that keeps copies as matrices counts those it stores.
    /// --max-placed bounds the placed ones in either.
    enum class PolygonLimit { Placed, Stored };

    /// Walks the library's calls from its root. Throws InputError for a limit exceeded, a
    /// placement whose transforms overflow, or a copy whose coordinates leave the range the
    /// renderers compute with (docs/scene-format.md) — at the call concerned. A library
    /// given as an rvalue has its objects' arrays moved here, not copied.
    PlacedScene(ObjectLibrary&& library, PolygonLimit limit);
    PlacedScene(const ObjectLibrary& library, PolygonLimit limit) : PlacedScene(ObjectLibrary(library), limit) {}
    PlacedScene() = default;

    const std::vector<StoredObject>& objects() const { return objects_; }
    /// In depth-first order, the root first: each copy's polygons follow the ones before it.
    const std::vector<Placement>& placements() const { return placements_; }
    std::uint64_t placed_polygons() const { return placed_polygons_; }
    std::uint64_t placed_vertices() const { return placed_vertices_; }
    std::uint64_t stored_polygons() const { return stored_polygons_; }

    /// A box around placement `i`'s own polygons in world space (the object's box,
    /// transformed: it may be larger than the polygons' own).
    Box world_box(std::size_t i) const;
    /// The world positions of placement `i`'s vertices, into `out`.
    void place_vertices(std::size_t i, BigArray<glm::dvec3>& out) const;
    /// The box of every placed vertex, each copy's vertices placed as flatten places them
    /// (time in proportion to the placed vertices: for --stats and lint --bounds).
    Box bounds() const;
    /// bounds() where there are at most `exact_up_to` placed vertices; past that, in time in
    /// proportion to the copies, the box of the copies' world boxes (it encloses bounds(),
    /// and may be a little larger).
    Box enclosing_box(std::uint64_t exact_up_to) const;
    /// The placement holding placed polygon `polygon` (binary search).
    std::uint32_t placement_of(std::uint64_t polygon) const;

    /// The rendered object's name and `define`, for messages about the whole scene.
    const std::string& root_name() const { return root_name_; }
    const FileLoc& root_loc() const { return root_loc_; }
    /// The bytes the scene's arrays may take (--max-bytes, or half the memory budget).
    std::uint64_t memory_allowed() const { return budget_; }

private:
    std::vector<StoredObject> objects_;
    std::vector<Placement> placements_;
    std::uint64_t placed_polygons_ = 0, placed_vertices_ = 0, stored_polygons_ = 0;
    std::uint64_t budget_ = 0;
    std::string root_name_;
    FileLoc root_loc_;
};

/// The box of a box's 8 corners placed with `m`.
Box place_box(const glm::dmat4& m, const Box& local);

}  // namespace sr
