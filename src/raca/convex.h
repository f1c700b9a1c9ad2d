#pragma once
/// Whether a set of polygons is one convex solid or flat sheet, for raca's shadow shortcuts.
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace sr::raca {

/// Whether every vertex lies on or behind every polygon's plane, within `tol`: the polygons
/// are a convex solid (or a flat sheet). `planes(f)` calls f(normal, offset) for each
/// non-degenerate polygon of `polygons`, `vertices(f)` f(position) for each of `count`
/// vertices, both until f returns false. Checked in O(vertices) when every vertex lies in
/// the first plane (a floor of any size), else only where it is cheap (polygons ×
/// vertices ≤ max_pairs).
template <class Planes, class Vertices>
bool convex(std::uint64_t polygons, std::uint64_t count, Planes&& planes, Vertices&& vertices, double tol,
            double max_pairs) {
    bool any = false;
    glm::dvec3 normal(0.0);
    double offset = 0;
    planes([&](const glm::dvec3& n, double o) {
        any = true;
        normal = n;
        offset = o;
        return false;
    });
    if (!any) return true;
    bool flat = true;
    vertices([&](const glm::dvec3& v) { return flat = std::abs(glm::dot(normal, v) - offset) <= tol; });
    if (flat) return true;
    if (static_cast<double>(polygons) * static_cast<double>(count) > max_pairs) return false;
    bool ok = true;
    planes([&](const glm::dvec3& n, double o) {
        vertices([&](const glm::dvec3& v) { return ok = glm::dot(n, v) - o <= tol; });
        return ok;
    });
    return ok;
}

}  // namespace sr::raca
