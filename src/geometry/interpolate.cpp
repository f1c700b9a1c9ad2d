#include "sr/geometry/interpolate.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "sr/util/numerics.h"

namespace sr {

glm::dvec3 interpolated_normal(const Scene& s, const Polygon& p, const glm::dvec3& point) {
    const std::uint32_t n = p.count;
    if (n < 3 || p.degenerate()) return p.normal;
    thread_local std::vector<glm::dvec3> corners, normals;
    corners.resize(n);
    normals.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        corners[i] = s.corner_position(p, i);
        normals[i] = s.corner_normal(p, i);
    }
    return interpolated_normal(corners.data(), normals.data(), n, p.normal, p.sphere.radius, point);
}

glm::dvec3 interpolated_normal(const glm::dvec3* corners, const glm::dvec3* normals, std::uint32_t n,
                               const glm::dvec3& plane_normal, double scale, const glm::dvec3& point) {
    thread_local std::vector<glm::dvec3> d;
    thread_local std::vector<double> len, tan_half;
    d.resize(n);
    len.resize(n);
    tan_half.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        d[i] = corners[i] - point;
        len[i] = glm::length(d[i]);
        if (len[i] <= numerics::kAtCorner * scale) return normals[i];  // at a vertex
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
            return l > 0 ? m / l : plane_normal;
        }
        tan_half[i] = sin_a / (1 + cos_a);
    }
    glm::dvec3 sum(0.0);
    double total = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const double w = (tan_half[(i + n - 1) % n] + tan_half[i]) / len[i];
        sum += w * normals[i];
        total += w;
    }
    const double l = glm::length(sum);
    if (!(std::abs(total) > 0) || !(l > 0) || !std::isfinite(l)) return plane_normal;
    glm::dvec3 m = sum / l;
    if (total < 0) m = -m;
    return m;
}

}  // namespace sr
