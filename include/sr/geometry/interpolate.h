#pragma once
/// Smooth normals inside a polygon from its vertex normals, for ray casting: mean value
/// coordinates (Floater 2003), which reduce to barycentric coordinates on a triangle and
/// are defined for any polygon, convex or not, seen from a point in its plane.
#include <cstdint>

#include <glm/vec3.hpp>

#include "sr/geometry/scene.h"

namespace sr {

/// The unit vertex-normal interpolation at `point` (on or near the polygon's plane), on
/// the polygon's front side; the plane normal where the weights degenerate.
glm::dvec3 interpolated_normal(const Scene& scene, const Polygon& polygon, const glm::dvec3& point);

/// The same for a polygon of `count` (>= 3) world corners with their vertex normals
/// (`normals[i]`: the plane normal where the vertex's own cancelled), its unit plane normal
/// and its size `scale` (its bounding sphere's radius).
glm::dvec3 interpolated_normal(const glm::dvec3* corners, const glm::dvec3* normals, std::uint32_t count,
                               const glm::dvec3& plane_normal, double scale, const glm::dvec3& point);

}  // namespace sr
