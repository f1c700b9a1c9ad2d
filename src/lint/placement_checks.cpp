// The checks of calls: mirrored placements, and placements that push an object's
// coordinates beyond what single precision keeps of its edges.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "checks.h"
#include "message.h"

namespace sr::lint {

void check_mirrored_call(const ObjectLibrary& lib, const Definition& d, std::size_t c, std::vector<Diagnostic>& out) {
    const Definition::Call& call = d.calls[c];
    const double det = glm::determinant(glm::dmat3(call.matrix));
    // A note, not a warning: the renderers reverse the winding themselves, so nothing goes
    // wrong; only a mirror image (a left hand made right) may surprise.
    if (det < 0)
        out.push_back({Diagnostic::Kind::Note, call.loc,
                       "call of " + quoted(lib.definitions()[call.object].name) + " mirrors it (determinant " + num(det) +
                           "): its winding is reversed automatically, so it still faces outward"});
}

double min_singular_value(const glm::dmat3& m) {
    // The smallest eigenvalue of the symmetric matrix A = MᵀM, by the closed form for 3×3
    // symmetric matrices (Smith 1961), then its square root; M is first divided by its
    // largest entry, so that MᵀM neither overflows nor underflows.
    double scale = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) scale = std::max(scale, std::abs(m[c][r]));
    if (!(scale > 0) || !std::isfinite(scale)) return 0;
    const glm::dmat3 ms = m / scale;
    const glm::dmat3 a = glm::transpose(ms) * ms;
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    double lowest;
    if (off == 0) {
        lowest = std::min({a[0][0], a[1][1], a[2][2]});
    } else {
        const double q = (a[0][0] + a[1][1] + a[2][2]) / 3;
        const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) +
                          (a[2][2] - q) * (a[2][2] - q) + 2 * off;
        const double p = std::sqrt(p2 / 6);
        const glm::dmat3 b = (a - q * glm::dmat3(1.0)) / p;
        const double r = std::clamp(glm::determinant(b) / 2, -1.0, 1.0);
        const double phi = std::acos(r) / 3;
        lowest = q + 2 * p * std::cos(phi + 2 * std::numbers::pi / 3);
    }
    return scale * std::sqrt(std::max(lowest, 0.0));
}

std::vector<Extent> check_large_placements(const ObjectLibrary& lib, const Thresholds& t,
                                           std::vector<Diagnostic>& out) {
    const auto& defs = lib.definitions();
    std::vector<Extent> ext(defs.size());
    auto max_abs = [](const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); };
    for (std::size_t di = 0; di < defs.size(); ++di) {
        const Definition& d = defs[di];
        Extent& e = ext[di];
        e.lo = glm::dvec3(std::numeric_limits<double>::max());
        e.hi = -e.lo;
        auto add_box = [&](const glm::dvec3& lo, const glm::dvec3& hi) {
            e.lo = glm::min(e.lo, lo);
            e.hi = glm::max(e.hi, hi);
            e.empty = false;
        };
        for (std::size_t p = 0; p < d.polygon_count(); ++p) {
            const PolygonShape s = measure(d, p, t);
            if (s.points.empty()) continue;
            glm::dvec3 lo = s.points[0], hi = s.points[0];
            double magnitude = 0;
            for (const glm::dvec3& q : s.points) {
                lo = glm::min(lo, q);
                hi = glm::max(hi, q);
                magnitude = std::max(magnitude, max_abs(q));
            }
            add_box(lo, hi);
            if (s.shortest_edge > 0) {
                e.worst_ratio = std::max(e.worst_ratio, magnitude / s.shortest_edge);
                e.inverse_edge = std::max(e.inverse_edge, 1 / s.shortest_edge);
            }
        }
        for (const Definition::Call& c : d.calls) {
            const Extent& callee = ext[c.object];
            if (callee.empty) continue;
            const glm::dmat3 a(c.matrix);
            const glm::dvec3 shift(c.matrix[3]);
            double norm_inf = 0;  // the largest row sum of |a|: bounds |A x|∞ / |x|∞
            for (int row = 0; row < 3; ++row)
                norm_inf = std::max(norm_inf, std::abs(a[0][row]) + std::abs(a[1][row]) + std::abs(a[2][row]));
            const double shrink = std::max(min_singular_value(a), std::numeric_limits<double>::min());
            Extent placed;
            placed.lo = glm::dvec3(std::numeric_limits<double>::max());
            placed.hi = -placed.lo;
            for (int k = 0; k < 8; ++k) {  // the corners of the callee's box, placed
                const glm::dvec3 corner((k & 1) ? callee.hi.x : callee.lo.x, (k & 2) ? callee.hi.y : callee.lo.y,
                                        (k & 4) ? callee.hi.z : callee.lo.z);
                const glm::dvec3 w(c.matrix * glm::dvec4(corner, 1.0));
                placed.lo = glm::min(placed.lo, w);
                placed.hi = glm::max(placed.hi, w);
            }
            placed.inverse_edge = callee.inverse_edge / shrink;
            placed.worst_ratio = (norm_inf * callee.worst_ratio + max_abs(shift) * callee.inverse_edge) / shrink;
            if (placed.worst_ratio > t.float_detail && callee.worst_ratio <= t.float_detail &&
                callee.inverse_edge > 0)
                warn(out, c.loc,
                     "this copy of " + quoted(defs[c.object].name) + " reaches coordinates up to " +
                         num(std::max(max_abs(placed.lo), max_abs(placed.hi))) + " with edges as short as " +
                         num(1 / placed.inverse_edge) + ": single precision (24 bits) would lose its shape");
            add_box(placed.lo, placed.hi);
            e.worst_ratio = std::max(e.worst_ratio, placed.worst_ratio);
            e.inverse_edge = std::max(e.inverse_edge, placed.inverse_edge);
        }
        if (e.empty) e.lo = e.hi = glm::dvec3(0.0);
    }
    return ext;
}

}  // namespace sr::lint
