#include "sr/geometry/interpolate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "sr/util/numerics.h"

namespace sr {

glm::dvec3 interpolated_normal(const Scene& s, const Polygon& p, const glm::dvec3& point, glm::dvec3* shadow_point,
                               double side) {
    const std::uint32_t n = p.count;
    if (shadow_point) *shadow_point = point;
    if (n < 3 || p.degenerate()) return p.normal;
    thread_local std::vector<glm::dvec3> corners, normals;
    corners.resize(n);
    normals.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        corners[i] = s.corner_position(p, i);
        normals[i] = s.corner_normal(p, i);
    }
    return interpolated_normal(corners.data(), normals.data(), n, p.normal, p.sphere.radius, point, shadow_point, side);
}

glm::dvec3 interpolated_normal(const glm::dvec3* corners, const glm::dvec3* normals, std::uint32_t n,
                               const glm::dvec3& plane_normal, double scale, const glm::dvec3& point,
                               glm::dvec3* shadow_point, double side) {
    thread_local std::vector<glm::dvec3> d;
    thread_local std::vector<double> len, tan_half, weight;
    d.resize(n);
    len.resize(n);
    tan_half.resize(n);
    // The weights b_i behind the normal returned, for the shadow point: they sum to 1.
    weight.assign(n, 0.0);
    auto lifted = [&](const glm::dvec3& normal) {
        if (shadow_point) *shadow_point = terminator_point(corners, normals, weight.data(), n, point, side);
        return normal;
    };
    if (shadow_point) *shadow_point = point;
    for (std::uint32_t i = 0; i < n; ++i) {
        d[i] = corners[i] - point;
        len[i] = glm::length(d[i]);
        if (len[i] <= numerics::kAtCorner * scale) {  // at a vertex
            weight[i] = 1;
            return lifted(normals[i]);
        }
    }
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t j = (i + 1) % n;
        // tan(α/2) for the angle α at the point between corners i and i+1, signed by the
        // plane normal so that concave corners get negative weights; sin/(1 + cos) form.
        const double sin_a = glm::dot(glm::cross(d[i], d[j]), plane_normal) / (len[i] * len[j]);
        const double cos_a = glm::dot(d[i], d[j]) / (len[i] * len[j]);
        if (std::abs(sin_a) <= numerics::kAtCorner && cos_a < 0) {
            // On the edge from i to j: interpolate linearly along it.
            const double t = len[i] / (len[i] + len[j]);
            const glm::dvec3 m = (1 - t) * normals[i] + t * normals[j];
            const double l = glm::length(m);
            if (!(l > 0)) return plane_normal;
            weight[i] = 1 - t;
            weight[j] = t;
            return lifted(m / l);
        }
        tan_half[i] = sin_a / (1 + cos_a);
    }
    glm::dvec3 sum(0.0);
    double total = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const double w = (tan_half[(i + n - 1) % n] + tan_half[i]) / len[i];
        sum += w * normals[i];
        total += w;
        weight[i] = w;
    }
    const double l = glm::length(sum);
    if (!(std::abs(total) > 0) || !(l > 0) || !std::isfinite(l)) return plane_normal;
    glm::dvec3 m = sum / l;
    if (total < 0) m = -m;
    for (std::uint32_t i = 0; i < n; ++i) weight[i] /= total;
    return lifted(m);
}

glm::dvec3 terminator_point(const glm::dvec3* corners, const glm::dvec3* normals, const double* weights,
                            std::uint32_t n, const glm::dvec3& point, double side) {
    glm::dvec3 lift(0.0);
    for (std::uint32_t i = 0; i < n; ++i) {
        const glm::dvec3 ni = side * normals[i];
        // How far p lies below corner i's tangent plane (0 where it is on or above it).
        const double below = std::min(0.0, glm::dot(point - corners[i], ni));
        lift -= (weights[i] * below) * ni;
    }
    return point + lift;
}

}  // namespace sr
