#pragma once
/// Smooth normals inside a polygon from its vertex normals, for ray casting: mean value
/// coordinates (Floater 2003), which reduce to barycentric coordinates on a triangle and
/// are defined for any polygon, convex or not, seen from a point in its plane.
#include <cstdint>

#include <glm/vec3.hpp>

#include "sr/geometry/scene.h"

namespace sr {

/// The unit vertex-normal interpolation at `point` (on or near the polygon's plane), on
/// the polygon's front side; the plane normal where the weights degenerate. With
/// `shadow_point`, also the point a shadow ray should leave from, for the polygon seen
/// from `side` (+1 its front, −1 its back): terminator_point with the same weights
/// (`point` itself where they degenerate).
glm::dvec3 interpolated_normal(const Scene& scene, const Polygon& polygon, const glm::dvec3& point,
                               glm::dvec3* shadow_point = nullptr, double side = 1);

/// The same for a polygon of `count` (>= 3) world corners with their vertex normals
/// (`normals[i]`: the plane normal where the vertex's own cancelled), its unit plane normal
/// and its size `scale` (its bounding sphere's radius).
glm::dvec3 interpolated_normal(const glm::dvec3* corners, const glm::dvec3* normals, std::uint32_t count,
                               const glm::dvec3& plane_normal, double scale, const glm::dvec3& point,
                               glm::dvec3* shadow_point = nullptr, double side = 1);

/// Hanika's shading point ("Hacking the Shadow Terminator", Ray Tracing Gems II, 2021):
/// `point` on the flat polygon lifted toward the smooth surface its vertex normals stand
/// for, p' = p − Σ b_i · min(0, (p − p_i)·n_i) · n_i, with corners p_i, normals n_i (each
/// times `side`) and interpolation weights b_i summing to 1. Where p lies below corner i's
/// tangent plane, that corner's share of it is pushed up onto the plane; so near the
/// terminator a shadow ray does not start inside the surface the shading normal describes.
glm::dvec3 terminator_point(const glm::dvec3* corners, const glm::dvec3* normals, const double* weights,
                            std::uint32_t count, const glm::dvec3& point, double side);

}  // namespace sr
