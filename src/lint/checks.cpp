#include "checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <unordered_set>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "sr/file/lexer.h"
#include "sr/file/mesh_import.h"
#include "sr/file/parser.h"
#include "sr/file/read_objects.h"
#include "sr/geometry/scene.h"

namespace sr::lint {

namespace {

/// A number for messages: 3 significant digits.
std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

const std::string& vname(const Definition& d, std::uint32_t v) { return d.vertex_names[v]; }

void warn(std::vector<Diagnostic>& out, const FileLoc& loc, std::string what) {
    out.push_back({Diagnostic::Kind::Warning, loc, std::move(what)});
}

}  // namespace

std::string format(const Diagnostic& d) {
    return d.loc.file + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) +
           (d.kind == Diagnostic::Kind::Warning ? ": warning: " : ": note: ") + d.what;
}

// ---- the recording builder ----

void RecordingLibrary::saw(const FileLoc& loc) {
    if (files_.empty() || files_.back() != loc.file)
        if (std::find(files_.begin(), files_.end(), loc.file) == files_.end()) files_.push_back(loc.file);
}

void RecordingLibrary::define(const std::string& name, const FileLoc& loc) {
    library_.define(name, loc);
    saw(loc);
    raw_.emplace_back();
    names_.clear();
}

void RecordingLibrary::vertex(const std::string& name, const glm::dvec3& p, const FileLoc& loc) {
    library_.vertex(name, p, loc);  // throws on a duplicate name
    names_[name] = static_cast<std::uint32_t>(library_.definitions().back().positions.size() - 1);
}

void RecordingLibrary::polygon(const glm::vec3& color, const std::vector<VertexRef>& refs, const FileLoc& loc) {
    library_.polygon(color, refs, loc);  // throws on an undefined vertex
    saw(loc);
    std::vector<std::uint32_t> as_written;
    as_written.reserve(refs.size());
    for (const VertexRef& r : refs) as_written.push_back(names_.at(r.name));
    raw_.back().push_back(std::move(as_written));
}

void RecordingLibrary::call(const std::string& name, const FileLoc& name_loc, const std::vector<Transform>& ts,
                            const FileLoc& loc) {
    library_.call(name, name_loc, ts, loc);
    saw(loc);
}

void RecordingLibrary::defend(const FileLoc& loc) {
    library_.defend(loc);
    names_.clear();
}

void read_objects(const std::string& path, RecordingLibrary& rec) {
    // As the renderers do: the paper's format, or a mesh by its content.
    sr::read_objects(path, rec, Limits{}.max_file_bytes);
}

// ---- measuring a polygon ----

PolygonShape measure(const Definition& d, std::size_t p, const Thresholds& t) {
    PolygonShape s;
    const std::vector<std::uint32_t>& vs = d.polygons[p].vertices;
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
        warn(out, d.polygons[p].loc,
             std::string(repeated > 1 ? "repeated vertices" : "repeated vertex") + " in " + polygon_name(d, p) +
                 ": " + list);
}

void check_zero_area(const Definition& d, std::size_t p, const PolygonShape& s, std::vector<Diagnostic>& out) {
    if (!s.zero_area) return;
    const std::size_t distinct = s.points.size();
    warn(out, d.polygons[p].loc,
         polygon_name(d, p) + " has zero area" +
             (distinct < 3 ? " (" + std::to_string(distinct) + " distinct vertices)" : "") + " and draws nothing");
}

void check_sliver(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                  std::vector<Diagnostic>& out) {
    if (s.zero_area || s.longest_edge <= 0) return;
    const double thinness = s.area / (s.longest_edge * s.longest_edge);
    if (thinness < t.sliver)
        warn(out, d.polygons[p].loc,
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
        warn(out, d.polygons[p].loc,
             polygon_name(d, p) + " is not planar: vertex " + quoted(vname(d, d.polygons[p].vertices[at])) +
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
            warn(out, d.polygons[p].loc,
                 polygon_name(d, p) + " is concave at vertex " + quoted(vname(d, d.polygons[p].vertices[i])));
            return;
        }
        turning += std::atan2(sine, glm::dot(e1, e2));
    }
    const long winds = std::lround(turning / (2 * std::numbers::pi));
    if (winds >= 2)
        warn(out, d.polygons[p].loc,
             polygon_name(d, p) + " crosses itself (its outline winds " + std::to_string(winds) + " times)");
}

void check_large_coordinates(const Definition& d, std::size_t p, const PolygonShape& s, const Thresholds& t,
                             std::vector<Diagnostic>& out) {
    if (s.zero_area || s.shortest_edge <= 0) return;
    double magnitude = 0;
    for (const glm::dvec3& q : s.points)
        magnitude = std::max({magnitude, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    if (magnitude / s.shortest_edge > t.float_detail)
        warn(out, d.polygons[p].loc,
             polygon_name(d, p) + " has coordinates up to " + num(magnitude) + " but an edge of " +
                 num(s.shortest_edge) + ": single precision (24 bits) would lose its shape");
}

// ---- per object ----

namespace {

struct Cell {
    long long x, y, z;
    bool operator==(const Cell&) const = default;
};
struct CellHash {
    std::size_t operator()(const Cell& c) const {
        std::uint64_t h = static_cast<std::uint64_t>(c.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(c.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<std::uint64_t>(c.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

/// Vertices hashed into a uniform grid of cubes of side `h` from `origin`.
class VertexGrid {
public:
    VertexGrid(glm::dvec3 origin, double h) : origin_(origin), h_(h) {}
    Cell cell(const glm::dvec3& p) const {
        const glm::dvec3 q = glm::floor((p - origin_) / h_);
        return {static_cast<long long>(q.x), static_cast<long long>(q.y), static_cast<long long>(q.z)};
    }
    void insert(std::uint32_t v, const glm::dvec3& p) { cells_[cell(p)].push_back(v); }
    /// Calls f(v) for each vertex in the cells within `r` of `c` (a cube of cells).
    template <class F>
    void around(const Cell& c, long long r, F&& f) const {
        for (long long x = c.x - r; x <= c.x + r; ++x)
            for (long long y = c.y - r; y <= c.y + r; ++y)
                for (long long z = c.z - r; z <= c.z + r; ++z)
                    if (auto it = cells_.find({x, y, z}); it != cells_.end())
                        for (std::uint32_t v : it->second) f(v);
    }
    /// Calls f(v) for each vertex in the cells that the box [lo, hi] touches.
    template <class F>
    void in_box(const glm::dvec3& lo, const glm::dvec3& hi, F&& f) const {
        const Cell a = cell(lo), b = cell(hi);
        for (long long x = a.x; x <= b.x; ++x)
            for (long long y = a.y; y <= b.y; ++y)
                for (long long z = a.z; z <= b.z; ++z)
                    if (auto it = cells_.find({x, y, z}); it != cells_.end())
                        for (std::uint32_t v : it->second) f(v);
    }
private:
    glm::dvec3 origin_;
    double h_;
    std::unordered_map<Cell, std::vector<std::uint32_t>, CellHash> cells_;
};

}  // namespace

void check_t_junctions(const Definition& d, const std::vector<char>& draws, const Thresholds& t,
                       std::vector<Diagnostic>& out) {
    // The vertices of the drawing polygons, and their edge lengths (for the grid's cell size).
    std::vector<char> used(d.positions.size(), 0);
    std::vector<double> lengths;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::size_t p = 0; p < d.polygons.size(); ++p) {
        if (!draws[p]) continue;
        const auto& vs = d.polygons[p].vertices;
        for (std::size_t i = 0; i < vs.size(); ++i) {
            used[vs[i]] = 1;
            lo = glm::min(lo, d.positions[vs[i]]);
            hi = glm::max(hi, d.positions[vs[i]]);
            const double len = glm::length(d.positions[vs[(i + 1) % vs.size()]] - d.positions[vs[i]]);
            if (len > 0 && std::isfinite(len)) lengths.push_back(len);
        }
    }
    if (lengths.empty()) return;
    // Cells of about the median edge (so an edge touches a few cells), but never so small
    // that cell indices run out of range, nor that walking all edges takes more than 16
    // steps per edge in all (a few very long edges among short ones).
    double total = 0;
    for (double len : lengths) total += len;
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const double h = std::max({lengths[lengths.size() / 2], extent * 1e-9, total / (16.0 * lengths.size())});
    if (!std::isfinite(h)) return;  // coordinates whose differences overflow a double
    VertexGrid grid(lo, h);
    for (std::uint32_t v = 0; v < d.positions.size(); ++v)
        if (used[v]) grid.insert(v, d.positions[v]);

    std::vector<std::uint32_t> in_polygon(d.positions.size(), 0), seen(d.positions.size(), 0);
    std::uint32_t edge_id = 0;
    std::uint64_t work = 0;
    std::vector<std::pair<double, std::uint32_t>> hits;  // (position along the edge, vertex)
    for (std::size_t p = 0; p < d.polygons.size(); ++p) {
        if (!draws[p]) continue;
        const auto& vs = d.polygons[p].vertices;
        for (std::uint32_t v : vs) in_polygon[v] = static_cast<std::uint32_t>(p + 1);
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const std::uint32_t ia = vs[i], ib = vs[(i + 1) % vs.size()];
            const glm::dvec3 a = d.positions[ia], b = d.positions[ib], e = b - a;
            const double len = glm::length(e);
            if (len == 0 || !std::isfinite(len)) continue;
            const double tol = t.on_edge * len;
            ++edge_id;
            auto test = [&](std::uint32_t v) {
                if (seen[v] == edge_id) return;
                seen[v] = edge_id;
                ++work;
                if (in_polygon[v] == p + 1) return;  // its own corner
                const glm::dvec3 w = d.positions[v] - a;
                const double along = glm::dot(w, e) / (len * len);
                if (!(along > 0 && along < 1)) return;
                if (glm::length(w - e * along) > tol) return;
                if (glm::length(w) <= tol || glm::length(d.positions[v] - b) <= tol) return;  // at an end
                hits.emplace_back(along, v);
            };
            hits.clear();
            const glm::dvec3 blo = glm::min(a, b) - tol, bhi = glm::max(a, b) + tol;
            const glm::dvec3 cells = glm::floor((bhi - lo) / h) - glm::floor((blo - lo) / h) + 1.0;
            if (cells.x * cells.y * cells.z <= 27) {
                grid.in_box(blo, bhi, test);
            } else {
                // A long edge: walk it in steps of at most h; a point within tol of the edge
                // is within h/2 + tol of a step, so within r cells of that step's cell.
                const double steps = std::ceil(len / h);
                const long long r = static_cast<long long>(std::ceil(0.5 + tol / h));
                for (double k = 0; k <= steps && work <= t.t_junction_work; ++k) {
                    grid.around(grid.cell(a + e * (k / steps)), r, test);
                    work += static_cast<std::uint64_t>((2 * r + 1) * (2 * r + 1) * (2 * r + 1));  // cells looked up
                }
            }
            std::sort(hits.begin(), hits.end());  // in order along the edge
            for (const auto& [along, v] : hits)
                warn(out, d.polygons[p].loc,
                     "T-junction: vertex " + quoted(vname(d, v)) + " lies inside edge " + vname(d, ia) + "-" +
                         vname(d, ib) + " of " + polygon_name(d, p));
            if (work > t.t_junction_work) {
                out.push_back({Diagnostic::Kind::Note, d.loc,
                               "T-junction check of " + quoted(d.name) + " stopped after " + std::to_string(work) +
                                   " tests, at polygon " + std::to_string(p + 1) + " of " +
                                   std::to_string(d.polygons.size()) + ": the rest is not checked for T-junctions"});
                return;
            }
        }
    }
}

void check_winding(const Definition& d, const std::vector<char>& draws, std::vector<Diagnostic>& out) {
    std::unordered_map<std::uint64_t, std::uint32_t> first_use;  // directed edge (a, b) -> polygon
    for (std::size_t p = 0; p < d.polygons.size(); ++p) {
        if (!draws[p]) continue;
        const auto& vs = d.polygons[p].vertices;
        bool reported = false;
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const std::uint32_t a = vs[i], b = vs[(i + 1) % vs.size()];
            const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
            auto [it, fresh] = first_use.emplace(key, static_cast<std::uint32_t>(p));
            if (fresh || it->second == p || reported) continue;
            const FileLoc& other = d.polygons[it->second].loc;
            warn(out, d.polygons[p].loc,
                 polygon_name(d, p) + " runs edge " + vname(d, a) + "->" + vname(d, b) + " the same way as polygon " +
                     std::to_string(it->second + 1) + " (" + std::to_string(other.line) + ":" +
                     std::to_string(other.column) + "): neighbours wound inconsistently");
            reported = true;  // one warning per polygon
        }
    }
}

// ---- per call ----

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
        for (std::size_t p = 0; p < d.polygons.size(); ++p) {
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

// ---- user file ----

void check_gloss(std::string_view text, const std::string& file_name, const Thresholds& t,
                 std::vector<Diagnostic>& out) {
    Lexer lex(text, file_name, /*newlines=*/true);
    bool line_start = true;
    for (Token tok = lex.next(); tok.kind != TokenKind::End; tok = lex.next()) {
        const bool is_key = line_start && tok.kind == TokenKind::Word;
        line_start = tok.kind == TokenKind::Newline;
        if (!is_key || tok.text != "gloss") continue;
        const Token value = lex.next();
        const double n = lex.number(value);  // the parser has accepted this file
        if (n == 0)
            warn(out, tok.loc,
                 "gloss 0: the specular term is ks wherever R.V > 0, a flat brightening of half of each lit "
                 "surface instead of a highlight");
        else if (n > t.gloss_max)
            warn(out, tok.loc,
                 "gloss " + value.text + " is above 10^4: the highlight is a spot " +
                     num(std::acos(std::pow(0.5, 1.0 / n)) * 2 * 180 / std::numbers::pi) +
                     " degrees wide at half height, easily missed between vertices and samples");
    }
}

// ---- all of it ----

void sort_diagnostics(std::vector<Diagnostic>& ds, const std::vector<std::string>& files) {
    auto rank = [&](const std::string& f) {
        return static_cast<std::size_t>(std::find(files.begin(), files.end(), f) - files.begin());
    };
    std::stable_sort(ds.begin(), ds.end(), [&](const Diagnostic& a, const Diagnostic& b) {
        const std::size_t ra = rank(a.loc.file), rb = rank(b.loc.file);
        if (ra != rb) return ra < rb;
        if (a.loc.line != b.loc.line) return a.loc.line < b.loc.line;
        return a.loc.column < b.loc.column;
    });
}

std::vector<Diagnostic> lint_objects(const RecordingLibrary& rec, const Thresholds& t) {
    std::vector<Diagnostic> out;
    const ObjectLibrary& lib = rec.library();
    const auto& defs = lib.definitions();
    for (std::size_t di = 0; di < defs.size(); ++di) {
        const Definition& d = defs[di];
        std::vector<char> draws(d.polygons.size(), 0);
        for (std::size_t p = 0; p < d.polygons.size(); ++p) {
            check_repeated_vertices(d, p, rec.raw()[di][p], out);
            const PolygonShape s = measure(d, p, t);
            check_zero_area(d, p, s, out);
            check_sliver(d, p, s, t, out);
            check_non_planar(d, p, s, t, out);
            check_concave(d, p, s, t, out);
            check_large_coordinates(d, p, s, t, out);
            draws[p] = !s.zero_area;
        }
        check_winding(d, draws, out);
        check_t_junctions(d, draws, t, out);
        for (std::size_t c = 0; c < d.calls.size(); ++c) check_mirrored_call(lib, d, c, out);
    }
    check_large_placements(lib, t, out);
    sort_diagnostics(out, rec.files());
    return out;
}

}  // namespace sr::lint
