#pragma once
/// The normals that smooth shading interpolates, by one rule for flatten and both
/// renderers: at a polygon's corner, the normalized sum of the unit normals of the polygons
/// around its vertex, in polygon order — all of them (the paper's rule: one normal per
/// vertex), or, with a crease angle, those within the angle of the corner's own polygon, so
/// that an edge sharper than the angle stays sharp (one normal per corner).
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "sr/geometry/placed_scene.h"
#include "sr/util/numerics.h"

namespace sr {

/// The crease angle, or none.
class Crease {
public:
    /// None: every polygon at a vertex counts.
    Crease() = default;
    /// An angle in degrees, 0..180 (std::invalid_argument otherwise); 180 is none, as every
    /// two normals lie within it.
    explicit Crease(std::optional<double> degrees);
    bool none() const { return none_; }
    /// Whether a polygon of unit normal `other` counts at a corner of one of unit normal `own`.
    bool joins(const glm::dvec3& own, const glm::dvec3& other) const {
        return none_ || glm::dot(own, other) >= min_cos_;
    }

private:
    bool none_ = true;
    double min_cos_ = -1;  ///< the cosine of the angle
};

/// A sum of unit normals made unit; zero where they cancel.
inline glm::dvec3 unit_normal(const glm::dvec3& sum) {
    const double len = glm::length(sum);
    return len > numerics::kVertexNormalCancel ? sum / len : glm::dvec3(0.0);
}

/// The normal at a corner of polygon `own`, of unit normal `own_normal`, whose vertex has
/// the polygons around[0 .. count) (in polygon order, `own` among them): the unit sum of
/// normal_of(q) over those that `crease` lets in (`own` always), skipping zero normals
/// (zero-area polygons). With no crease it is the vertex's normal, the same at each of its
/// corners; adding each polygon's normal to its vertices' sums, polygon after polygon, and
/// then unit_normal makes the same bits.
template <class NormalOf>
glm::dvec3 corner_normal(const std::uint32_t* around, std::uint32_t count, std::uint32_t own,
                         const glm::dvec3& own_normal, const Crease& crease, NormalOf&& normal_of) {
    glm::dvec3 sum(0.0);
    for (std::uint32_t i = 0; i < count; ++i) {
        const glm::dvec3 n = normal_of(around[i]);
        if (n != glm::dvec3(0.0) && (around[i] == own || crease.joins(own_normal, n))) sum += n;
    }
    return unit_normal(sum);
}

/// The polygons at each vertex of an object, in polygon order (a polygon twice where it
/// has the vertex twice).
struct VertexPolygons {
    BigArray<std::uint32_t> first;   ///< vertex v's polygons are around[first[v] .. first[v + 1])
    BigArray<std::uint32_t> around;
    explicit VertexPolygons(const StoredObject& o);
    VertexPolygons() = default;
    const std::uint32_t* at(std::uint32_t v) const { return around.data() + first[v]; }
    std::uint32_t count(std::uint32_t v) const { return first[v + 1] - first[v]; }
};

}  // namespace sr
