#include "sr/geometry/polygon_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sr/util/numerics.h"

namespace sr {

PolygonShape polygon_shape(glm::dvec3* pts, std::size_t count, bool with_sphere) {
    PolygonShape out;
    // Area and perimeter are measured on the points scaled by a power of two (exact)
    // where the polygon's extent is so large or small that its square or fourth power
    // would overflow or underflow: the zero-area rule is the same at every scale.
    int exponent = 0;
    if (count > 0) {
        double extent = 0;
        for (std::size_t i = 0; i < count; ++i) extent = std::max(extent, numerics::max_abs(pts[i] - pts[0]));
        if (extent > numerics::kRescaleAbove || (extent > 0 && extent < numerics::kRescaleBelow)) {
            exponent = std::ilogb(extent);
            for (std::size_t i = 0; i < count; ++i)
                pts[i] = glm::dvec3(std::ldexp(pts[i].x, -exponent), std::ldexp(pts[i].y, -exponent),
                                    std::ldexp(pts[i].z, -exponent));
        }
    }
    glm::dvec3 mean(0.0);
    for (std::size_t i = 0; i < count; ++i) mean += pts[i];
    if (count > 0) mean /= static_cast<double>(count);
    double perimeter = 0, radius = 0;
    for (std::size_t i = 0; i < count; ++i) {
        perimeter += glm::length(pts[(i + 1) % count] - pts[i]);
        if (with_sphere) radius = std::max(radius, glm::length(pts[i] - mean));
    }
    if (exponent != 0) {
        mean = glm::dvec3(std::ldexp(mean.x, exponent), std::ldexp(mean.y, exponent), std::ldexp(mean.z, exponent));
        radius = std::ldexp(radius, exponent);
    }
    out.sphere.center = mean;
    if (with_sphere) out.sphere.radius = radius * (1.0 + numerics::kSphereMargin) + numerics::kTinyLength;
    if (count >= 3) {
        const glm::dvec3 n = newell_normal(pts, count);
        const double len = glm::length(n);
        // Zero area, relative to the polygon's own size: draws nothing (docs/scene-format.md).
        if (len > numerics::kZeroArea * perimeter * perimeter) {
            out.normal = n / len;
            out.offset = glm::dot(out.normal, mean);
        }
    }
    return out;
}

glm::dvec3 newell_normal(const glm::dvec3* p, std::size_t n) {
    glm::dvec3 mean(0.0);
    for (std::size_t i = 0; i < n; ++i) mean += p[i];
    mean /= static_cast<double>(n);
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < n; ++i) sum += glm::cross(p[i] - mean, p[(i + 1) % n] - mean);
    return sum;
}

Sphere enclose(const Sphere* s, std::size_t n) {
    if (n == 0) return {};
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::size_t i = 0; i < n; ++i) {
        lo = glm::min(lo, s[i].center - s[i].radius);
        hi = glm::max(hi, s[i].center + s[i].radius);
    }
    Sphere out{(lo + hi) * 0.5, 0.0};
    for (std::size_t i = 0; i < n; ++i)
        out.radius = std::max(out.radius, glm::length(s[i].center - out.center) + s[i].radius);
    // Round the radius up so that rounding in the distance never leaves a point outside.
    out.radius = out.radius * (1.0 + numerics::kSphereMargin) + numerics::kTinyLength;
    return out;
}

}  // namespace sr
