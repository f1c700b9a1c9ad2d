// The checks of one object's edges: T-junctions (through a grid of its vertices) and
// inconsistent winding between neighbours.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "checks.h"
#include "message.h"

namespace sr::lint {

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
    for (std::size_t p = 0; p < d.polygon_count(); ++p) {
        if (!draws[p]) continue;
        const std::span<const std::uint32_t> vs = d.vertices(p);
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
    const double h = std::max({lengths[lengths.size() / 2], extent * numerics::kLintGridFloor, total / (16.0 * lengths.size())});
    if (!std::isfinite(h)) return;  // coordinates whose differences overflow a double
    VertexGrid grid(lo, h);
    for (std::uint32_t v = 0; v < d.positions.size(); ++v)
        if (used[v]) grid.insert(v, d.positions[v]);

    std::vector<std::uint32_t> in_polygon(d.positions.size(), 0), seen(d.positions.size(), 0);
    std::uint32_t edge_id = 0;
    std::uint64_t work = 0;
    std::vector<std::pair<double, std::uint32_t>> hits;  // (position along the edge, vertex)
    for (std::size_t p = 0; p < d.polygon_count(); ++p) {
        if (!draws[p]) continue;
        const std::span<const std::uint32_t> vs = d.vertices(p);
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
                warn(out, d.polygon_loc(p),
                     "T-junction: vertex " + quoted(vname(d, v)) + " lies inside edge " + vname(d, ia) + "-" +
                         vname(d, ib) + " of " + polygon_name(d, p));
            if (work > t.t_junction_work) {
                out.push_back({Diagnostic::Kind::Note, d.loc,
                               "T-junction check of " + quoted(d.name) + " stopped after " + std::to_string(work) +
                                   " tests, at polygon " + std::to_string(p + 1) + " of " +
                                   std::to_string(d.polygon_count()) + ": the rest is not checked for T-junctions"});
                return;
            }
        }
    }
}

void check_winding(const Definition& d, const std::vector<char>& draws, std::vector<Diagnostic>& out) {
    std::unordered_map<std::uint64_t, std::uint32_t> first_use;  // directed edge (a, b) -> polygon
    for (std::size_t p = 0; p < d.polygon_count(); ++p) {
        if (!draws[p]) continue;
        const std::span<const std::uint32_t> vs = d.vertices(p);
        bool reported = false;
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const std::uint32_t a = vs[i], b = vs[(i + 1) % vs.size()];
            const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
            auto [it, fresh] = first_use.emplace(key, static_cast<std::uint32_t>(p));
            if (fresh || it->second == p || reported) continue;
            const FileLoc& other = d.polygon_loc(it->second);
            warn(out, d.polygon_loc(p),
                 polygon_name(d, p) + " runs edge " + vname(d, a) + "->" + vname(d, b) + " the same way as polygon " +
                     std::to_string(it->second + 1) + " (" + std::to_string(other.line) + ":" +
                     std::to_string(other.column) + "): neighbours wound inconsistently");
            reported = true;  // one warning per polygon
        }
    }
}

}  // namespace sr::lint
