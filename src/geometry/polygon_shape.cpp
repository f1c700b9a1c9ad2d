#include "sr/geometry/polygon_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sr/geometry/corner_buffer.h"
#include "sr/util/numerics.h"

namespace sr {

namespace {

/// The index after i around a loop of n (no division: this runs for every placed polygon).
inline std::size_t next(std::size_t i, std::size_t n) { return i + 1 == n ? 0 : i + 1; }

/// The points' mean, summed in order (the same bits wherever it is taken).
glm::dvec3 mean_of(const glm::dvec3* p, std::size_t n) {
    glm::dvec3 mean(0.0);
    for (std::size_t i = 0; i < n; ++i) mean += p[i];
    return mean / static_cast<double>(n);
}

/// Newell's sum about `mean`.
glm::dvec3 newell_about(const glm::dvec3* p, std::size_t n, const glm::dvec3& mean) {
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < n; ++i) sum += glm::cross(p[i] - mean, p[next(i, n)] - mean);
    return sum;
}

}  // namespace

PolygonShape polygon_shape(glm::dvec3* pts, std::size_t count, bool with_sphere) {
    PolygonShape out;
    // Area and perimeter are measured on the points scaled by a power of two (exact)
    // where the polygon's extent is so large or small that its square or fourth power
    // would overflow or underflow: the zero-area rule is the same at every scale.
    int exponent = 0;
    double extent = 0;
    if (count > 0) {
        for (std::size_t i = 0; i < count; ++i) extent = std::max(extent, numerics::max_abs(pts[i] - pts[0]));
        if (extent > numerics::kRescaleAbove || (extent > 0 && extent < numerics::kRescaleBelow)) {
            exponent = std::ilogb(extent);
            extent = std::ldexp(extent, -exponent);
            for (std::size_t i = 0; i < count; ++i)
                pts[i] = glm::dvec3(std::ldexp(pts[i].x, -exponent), std::ldexp(pts[i].y, -exponent),
                                    std::ldexp(pts[i].z, -exponent));
        }
    }
    const glm::dvec3 mean = count > 0 ? mean_of(pts, count) : glm::dvec3(0.0);
    glm::dvec3 centre = mean;
    if (exponent != 0) centre = glm::dvec3(std::ldexp(mean.x, exponent), std::ldexp(mean.y, exponent), std::ldexp(mean.z, exponent));
    out.sphere.center = centre;
    // The perimeter (a square root an edge) decides the zero-area rule, and only where the
    // Newell normal is near it: each edge is at most 2 extents along any axis, so at most
    // 2·sqrt(3)·extent long, and `bound` is above the perimeter as summed below (the margin
    // far exceeds the rounding of a sum of fewer than 2^20 terms). A normal longer than the
    // rule allows for `bound` passes it for the perimeter too (the rounded products are
    // monotonic), without the perimeter taken.
    const glm::dvec3 n = count >= 3 ? newell_about(pts, count, mean) : glm::dvec3(0.0);
    const double len = glm::length(n);
    const double bound = static_cast<double>(count) * 2 * 1.7320508075688773 * extent * (1 + 0x1p-20);
    const bool sure = !with_sphere && count >= 3 && count < (std::size_t(1) << 20) &&
                      len > numerics::kZeroArea * bound * bound;
    double perimeter = 0, radius = 0;
    if (!sure)
        for (std::size_t i = 0; i < count; ++i) {
            perimeter += glm::length(pts[next(i, count)] - pts[i]);
            if (with_sphere) radius = std::max(radius, glm::length(pts[i] - mean));
        }
    if (exponent != 0) radius = std::ldexp(radius, exponent);
    if (with_sphere) out.sphere.radius = radius * (1.0 + numerics::kSphereMargin) + numerics::kTinyLength;
    // Zero area, relative to the polygon's own size: draws nothing (docs/scene-format.md).
    if (count >= 3 && (sure || len > numerics::kZeroArea * perimeter * perimeter)) {
        out.normal = n / len;
        out.offset = glm::dot(out.normal, centre);
    }
    return out;
}

bool bent(const glm::dvec3* points, std::size_t count) {
    if (count <= 3) return false;
    CornerBuffer buf;  // polygon_shape may scale what it is given
    glm::dvec3* copy = buf.reserve(static_cast<std::uint32_t>(count));
    std::copy(points, points + count, copy);
    const PolygonShape shape = polygon_shape(copy, count, false);
    if (shape.degenerate()) return false;
    double far = 0, size = 0;
    for (std::size_t i = 0; i < count; ++i) {
        far = std::max(far, std::abs(glm::dot(shape.normal, points[i] - shape.sphere.center)));
        size = std::max(size, numerics::max_abs(points[i]));
    }
    return far > 0x1p-40 * size;
}

glm::dvec3 newell_normal(const glm::dvec3* p, std::size_t n) { return newell_about(p, n, mean_of(p, n)); }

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
