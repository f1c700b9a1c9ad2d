#pragma once
/// softgra's clipping of a polygon in camera space (right, up, depth): at the near plane,
/// for the polygons that cross it, and at the guard band — a square frustum 2^48 samples
/// wide about the view — for those reaching so far sideways that their screen coordinates
/// would lose the precision the scan needs (docs/numerics.md). Each crossing is computed
/// from the edge's inside end, so two polygons sharing an edge get the same point.
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

namespace sr::softgra {

/// A polygon corner in camera space, with what is interpolated across the polygon.
struct CamVertex {
    glm::dvec3 cam;   ///< (right, up, depth)
    glm::dvec3 attr;  ///< Gouraud: intensity; Phong: normal turned toward the eye
};

/// The part of `in` at depth `near` or more (Sutherland–Hodgman), into `out`.
void clip_near(const std::vector<CamVertex>& in, double near, std::vector<CamVertex>& out);

/// Whether a camera-space point in front of the near plane lies beyond the guard band
/// |x| <= guard·z, |y| <= guard·z.
inline bool beyond_guard(const glm::dvec3& q, double guard) {
    return std::abs(q.x) > guard * q.z || std::abs(q.y) > guard * q.z;
}

/// `io` (in front of the near plane) clipped to the guard band; `scratch` is spare.
void clip_guard(std::vector<CamVertex>& io, double guard, std::vector<CamVertex>& scratch);

}  // namespace sr::softgra
