#pragma once
/// The flattened, render-ready scene: global vertex and polygon lists in world space,
/// vertex normals, and the object hierarchy as a tree of bounding spheres (paper §4).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>


namespace sr {

/// A sphere that encloses something; it need not be minimal.
struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 0.0;
};

/// One polygon of the flattened scene.
struct Polygon {
    std::uint32_t first = 0;   ///< its first corner in Scene::corners
    std::uint32_t count = 0;   ///< number of corners (≥ 3, or 0..2 after repeats were dropped)
    std::uint32_t node = 0;    ///< the placed object it belongs to
    glm::vec3 color{1.0f};     ///< 0..1 per channel
    glm::dvec3 normal{0.0};    ///< unit Newell normal (front side); zero for a zero-area polygon
    double offset = 0.0;       ///< plane: dot(normal, x) == offset
    Sphere sphere;             ///< encloses every corner
    bool bent = false;         ///< corners off its plane (polygon_shape.h, bent): hit by its fan
    bool degenerate() const { return normal == glm::dvec3(0.0); }
};

/// One placed copy of an object: its own polygons and its placed children, contiguous.
struct Node {
    Sphere sphere;                   ///< encloses every polygon of this copy and its children
    std::uint32_t first_polygon = 0, polygon_count = 0;
    std::uint32_t first_child = 0, child_count = 0;
    std::uint32_t object = 0;        ///< the definition it is a copy of
};

struct Scene {
    std::vector<glm::dvec3> positions;  ///< world-space vertices, one per vertex of each placed copy
    std::vector<glm::dvec3> normals;    ///< unit vertex normals (zero where the adjacent normals cancel)
    std::vector<std::uint32_t> corners; ///< polygon corners: indices into positions
    /// With a crease angle: the unit normal at each corner (parallel to `corners`; zero where
    /// the normals counted cancel). Empty without one: the corners take their vertex's.
    std::vector<glm::dvec3> corner_normals;
    std::vector<Polygon> polygons;
    std::vector<Node> nodes;            ///< nodes[0] is the root
    std::uint64_t degenerate_polygons = 0;

    /// The normal at corner `c` of polygon `p` (its vertex's, or with a crease its own),
    /// falling back to the plane normal.
    glm::dvec3 corner_normal(const Polygon& p, std::uint32_t c) const {
        const glm::dvec3& n = corner_normals.empty() ? normals[corners[p.first + c]] : corner_normals[p.first + c];
        return n == glm::dvec3(0.0) ? p.normal : n;
    }
    const glm::dvec3& corner_position(const Polygon& p, std::uint32_t c) const {
        return positions[corners[p.first + c]];
    }
};

/// Newell's normal of a closed loop of points, computed about their mean (so large
/// coordinates lose no precision): its length is twice the loop's projected area.
glm::dvec3 newell_normal(const glm::dvec3* points, std::size_t count);

/// A sphere around a set of spheres (centre of their bounding box).
Sphere enclose(const Sphere* spheres, std::size_t count);

}  // namespace sr
