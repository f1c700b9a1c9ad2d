// The checks of one polygon: its measures, then one function per warning, each at the P
// statement.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_set>

#include <glm/geometric.hpp>

#include "checks.h"
#include "message.h"
#include "sr/geometry/scene.h"

namespace sr::lint {

PolygonShape measure(const Definition& d, std::size_t p, const Thresholds& t) {
    PolygonShape s;
    const std::span<const std::uint32_t> vs = d.vertices(p);
    for (std::uint32_t v : vs) s.points.push_back(d.positions[v]);
    const std::size_t n = s.points.size();
    if (n == 0) return s;
    glm::dvec3 lo = s.points[0], hi = s.points[0];
    s.shortest_edge = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const double len = glm::length(s.points[(i + 1) % n] - s.points[i]);
        s.perimeter += len;
        s.longest_edge = std::max(s.longest_edge, len);
        if (len > 0) s.shortest_edge = std::min(s.shortest_edge, len);
        lo = glm::min(lo, s.points[i]);
        hi = glm::max(hi, s.points[i]);
    }
    if (!std::isfinite(s.shortest_edge)) s.shortest_edge = 0;
    s.size = glm::length(hi - lo);
    if (n >= 3) {
        s.newell = newell_normal(s.points.data(), n);
        const double len = glm::length(s.newell);
        s.area = len / 2;
        s.zero_area = !(len > t.zero_area * s.perimeter * s.perimeter);  // flatten's rule
    }
    return s;
}

std::string polygon_name(const Definition& d, std::size_t p) {
    return "polygon " + std::to_string(p + 1) + " of " + quoted(d.name);
}

// ---- per polygon ----

void check_repeated_vertices(const Definition& d, std::size_t p, const std::vector<std::uint32_t>& raw,
                             std::vector<Diagnostic>& out) {
    // Each vertex listed more than once, in the order first listed, with its count.
    std::vector<std::uint32_t> sorted(raw);
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) return;  // all distinct
    std::string list;
    int repeated = 0;
    std::unordered_set<std::uint32_t> listed;
    for (std::uint32_t v : raw) {
        const auto [first, last] = std::equal_range(sorted.begin(), sorted.end(), v);
        if (last - first < 2 || !listed.insert(v).second) continue;
        list += (repeated++ ? ", " : "") + quoted(vname(d, v)) + " (" + std::to_string(last - first) + " times)";
    }
    if (repeated > 0)
        warn(out, d.polygon_loc(p),
             std::string(repeated > 1 ? "repeated vertices" : "repeated vertex") + " in " + polygon_name(d, p) +
                 ": " + list);
}

void check_zero_area(const Definition& d, std::size_t p, const PolygonShape& s, std::vector<Diagnostic>& out) {
    if (!s.zero_area) return;
    const std::size_t distinct = s.points.size();
    warn(out, d.polygon_loc(p),
         polygon_name(d, p) + " has zero area" +
             (distinct < 3 ? " (" + std::to_string(distinct) + " distinct vertices)" : "") + " and draws nothing");
}

void check_sliver(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                  std::vector<Diagnostic>& out) {
    if (s.zero_area || s.longest_edge <= 0) return;
    const double thinness = s.area / (s.longest_edge * s.longest_edge);
    if (thinness < t.sliver)
        warn(out, d.polygon_loc(p),
             polygon_name(d, p) + " is a sliver (area / longest edge^2 = " + num(thinness) + " < " + num(t.sliver) +
                 ")");
}

void check_non_planar(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                      std::vector<Diagnostic>& out) {
    if (s.zero_area || s.points.size() < 4) return;  // a triangle is planar
    const glm::dvec3 n = glm::normalize(s.newell);
    glm::dvec3 mean(0.0);
    for (const glm::dvec3& q : s.points) mean += q;
    mean /= static_cast<double>(s.points.size());
    double worst = 0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        const double dist = std::abs(glm::dot(n, s.points[i] - mean));
        if (dist > worst) worst = dist, at = i;
    }
    if (worst > t.planarity * s.size)
        warn(out, d.polygon_loc(p),
             polygon_name(d, p) + " is not planar: vertex " + quoted(vname(d, d.vertices(p)[at])) +
                 " lies " + num(worst) + " from its plane (" + num(worst / s.size) + " of its size)");
}

void check_concave(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                   std::vector<Diagnostic>& out) {
    const std::size_t n = s.points.size();
    if (s.zero_area || n < 4) return;  // a triangle is convex
    const glm::dvec3 normal = glm::normalize(s.newell);
    double turning = 0;  // total signed turn of the outline about the normal
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 e1 = s.points[i] - s.points[(i + n - 1) % n];
        const glm::dvec3 e2 = s.points[(i + 1) % n] - s.points[i];
        const double l1 = glm::length(e1), l2 = glm::length(e2);
        if (l1 == 0 || l2 == 0) continue;
        const double sine = glm::dot(glm::cross(e1, e2), normal);
        if (sine < -t.reflex * l1 * l2) {
            warn(out, d.polygon_loc(p),
                 polygon_name(d, p) + " is concave at vertex " + quoted(vname(d, d.vertices(p)[i])));
            return;
        }
        turning += std::atan2(sine, glm::dot(e1, e2));
    }
    const long winds = std::lround(turning / (2 * std::numbers::pi));
    if (winds >= 2)
        warn(out, d.polygon_loc(p),
             polygon_name(d, p) + " crosses itself (its outline winds " + std::to_string(winds) + " times)");
}

void check_large_coordinates(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                             std::vector<Diagnostic>& out) {
    if (s.zero_area || s.shortest_edge <= 0) return;
    double magnitude = 0;
    for (const glm::dvec3& q : s.points)
        magnitude = std::max({magnitude, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    if (magnitude / s.shortest_edge > t.float_detail)
        warn(out, d.polygon_loc(p),
             polygon_name(d, p) + " has coordinates up to " + num(magnitude) + " but an edge of " +
                 num(s.shortest_edge) + ": single precision (24 bits) would lose its shape");
}

}  // namespace sr::lint
