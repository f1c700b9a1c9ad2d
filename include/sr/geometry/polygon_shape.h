#pragma once
/// The world-space arithmetic of placed polygons, written once: where a placed copy's point
/// lands, and a polygon's plane and bounding sphere from its world corners. flatten and both
/// renderers (which place copies as they go) call these, so they agree to the bit.
#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "sr/geometry/scene.h"

namespace sr {

/// world = m · local, for a point of a copy placed with `m`.
inline glm::dvec3 place_point(const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

/// A polygon's plane and sphere.
struct PolygonShape {
    glm::dvec3 normal{0.0};  ///< unit Newell normal (front side); zero for a zero-area polygon
    double offset = 0.0;     ///< plane: dot(normal, x) == offset
    Sphere sphere;           ///< its centre is the corners' mean; its radius (only where asked for) encloses them
    bool degenerate() const { return normal == glm::dvec3(0.0); }
};

/// The shape of the polygon whose world corners, in drawing order, are points[0..count):
/// the Newell normal about the mean, zero where its length is no more than kZeroArea times
/// the perimeter squared (no area); the plane through the mean; with `sphere`, the sphere
/// about the mean through the farthest corner. Where the polygon's extent is above 1e60 or
/// below 1e-60, the measures are taken on the points scaled by a power of two (exactly),
/// so the rule holds at every scale: `points` is then scaled in place (pass a copy).
PolygonShape polygon_shape(glm::dvec3* points, std::size_t count, bool sphere = true);

/// Whether the polygon of corners points[0..count) is bent: a corner lies farther from
/// its Newell plane than rounding explains, 2^-40 of its largest coordinate (the distance
/// is computed to a few 2^-53 of it). A triangle never is. Decided on a stored polygon's
/// own corners, once for all its copies (an affine placement keeps a flat polygon flat and
/// a bent one bent), so every raca tracer decides alike; raca then takes a ray's hit on a
/// bent polygon from its fan of triangles (raca/exact_test.h, meets_fan), not its plane.
bool bent(const glm::dvec3* points, std::size_t count);

}  // namespace sr
