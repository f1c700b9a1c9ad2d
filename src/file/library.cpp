#include "sr/file/library.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "sr/file/mesh_import.h"
#include "sr/file/parser.h"
#include "sr/util/numerics.h"

namespace sr {

namespace {
std::uint64_t sat_add(std::uint64_t a, std::uint64_t b) {
    return a > std::numeric_limits<std::uint64_t>::max() - b ? std::numeric_limits<std::uint64_t>::max() : a + b;
}
}  // namespace

glm::dmat4 compose(const std::vector<Transform>& transforms) {
    glm::dmat4 m(1.0);
    for (const Transform& t : transforms) {
        glm::dmat4 step(1.0);
        switch (t.kind) {
            case Transform::Kind::Translate: step = glm::translate(glm::dmat4(1.0), t.value); break;
            case Transform::Kind::Scale: step = glm::scale(glm::dmat4(1.0), t.value); break;
            case Transform::Kind::Mirror: {
                glm::dvec3 s(1.0);
                s[t.axis] = -1.0;
                step = glm::scale(glm::dmat4(1.0), s);
                break;
            }
            case Transform::Kind::Rotate: {
                // Exact for multiples of 90 degrees, so axis-aligned scenes stay axis-aligned.
                double deg = std::fmod(t.value.x, 360.0);
                double c, s;
                if (std::fmod(deg, 90.0) == 0.0) {
                    int q = static_cast<int>(((static_cast<long>(deg / 90.0) % 4) + 4) % 4);
                    const double cs[4] = {1, 0, -1, 0}, sn[4] = {0, 1, 0, -1};
                    c = cs[q];
                    s = sn[q];
                } else {
                    double r = glm::radians(deg);
                    c = std::cos(r);
                    s = std::sin(r);
                }
                int a = (t.axis + 1) % 3, b = (t.axis + 2) % 3;  // the plane turned: (y,z), (z,x), (x,y)
                step[a][a] = c;
                step[a][b] = s;  // column a (image of axis a) gets +s along b: counter-clockwise
                step[b][a] = -s;
                step[b][b] = c;
                break;
            }
        }
        m = step * m;  // later transforms act after earlier ones
    }
    return m;
}

void ObjectLibrary::define(const std::string& name, const FileLoc& loc) {
    if (auto it = by_name_.find(name); it != by_name_.end()) {
        const FileLoc& first = defs_[it->second].loc;
        throw InputError(loc, "object '" + name + "' defined twice (first at " + first.file + ":" +
                                  std::to_string(first.line) + ":" + std::to_string(first.column) + ")");
    }
    Definition d;
    d.name = name;
    d.loc = loc;
    defs_.push_back(std::move(d));
    vertex_index_.clear();
    open_ = true;
}

void ObjectLibrary::vertex(std::string_view name, const glm::dvec3& p, const FileLoc& loc) {
    Definition& d = defs_.back();
    const auto v = static_cast<std::uint32_t>(d.positions.size());
    if (!vertex_index_.add(name, v))
        throw InputError(loc, "vertex '" + std::string(name) + "' defined twice in object '" + d.name + "'");
    d.positions.push_back(p);
    if (d.far_vertex == Definition::kNoVertex && !numerics::within_coordinate_range(p)) {
        d.far_vertex = v;
        d.far_vertex_pos = {loc.line, loc.column};
    }
    // The names are kept from the first that is not V<v + 1>, the ones before it made then.
    if (d.vertex_names.empty() && VertexIndex::number(name) == std::uint64_t{v} + 1) return;
    for (std::uint32_t k = static_cast<std::uint32_t>(d.vertex_names.size()); k < v; ++k)
        d.vertex_names.push_back(mesh_vertex_name(k));
    d.vertex_names.emplace_back(name);
}

void ObjectLibrary::polygon(const glm::vec3& color, std::span<const VertexRef> refs, const FileLoc& loc) {
    Definition& d = defs_.back();
    corners_.clear();
    for (const VertexRef& r : refs) {
        const std::optional<std::uint32_t> v = vertex_index_.find(r.name);
        if (!v) throw InputError(r.loc, "undefined vertex '" + std::string(r.name) + "' in object '" + d.name + "'");
        corners_.push_back(*v);
    }
    add_polygon(color, corners_.data(), corners_.size(), loc);
}

namespace {
/// Drops the consecutive repeats of a vertex from polygon v[0 .. n), the last one repeating
/// the first included (docs/scene-format.md), in place; returns how many are left.
std::size_t drop_repeats(std::uint32_t* v, std::size_t n) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < n; ++k)
        if (kept == 0 || v[kept - 1] != v[k]) v[kept++] = v[k];
    while (kept > 1 && v[0] == v[kept - 1]) --kept;
    return kept;
}
}  // namespace

void ObjectLibrary::add_polygon(const glm::vec3& color, const std::uint32_t* vertices, std::size_t count,
                                const FileLoc& loc) {
    Definition& d = defs_.back();
    const std::size_t first = d.corners.size();
    d.corners.insert(d.corners.end(), vertices, vertices + count);
    d.corners.resize(first + drop_repeats(d.corners.data() + first, count));
    d.total_polygons = sat_add(d.total_polygons, 1);
    d.total_corners = sat_add(d.total_corners, d.corners.size() - first);
    d.starts.push_back(static_cast<std::uint32_t>(d.corners.size()));
    d.colors.push_back(color);
    d.polygon_pos.push_back({loc.line, loc.column});
}

void ObjectLibrary::mesh(const std::string& name, MeshData m, const FileLoc& at) {
    define(name, at);
    Definition& d = defs_.back();
    // The mesh's arrays become the definition's, repeats dropped in place (a polygon moves
    // only toward the front): nothing is copied. Its polygons are all at `at`, the
    // definition's own place.
    std::size_t read = 0, kept = 0;
    for (std::size_t k = 0; k < m.polygon_count(); ++k) {
        const std::size_t end = m.starts[k + 1];
        for (std::size_t c = read; c < end; ++c)
            if (m.corners[c] >= m.positions.size())  // the readers check this; a mesh built by hand may not
                throw InputError(at, "polygon " + std::to_string(k + 1) + " of the mesh names vertex " +
                                         std::to_string(m.corners[c] + 1) + " of " + std::to_string(m.positions.size()));
        std::copy(m.corners.begin() + static_cast<std::ptrdiff_t>(read), m.corners.begin() + static_cast<std::ptrdiff_t>(end),
                  m.corners.begin() + static_cast<std::ptrdiff_t>(kept));
        kept += drop_repeats(m.corners.data() + kept, end - read);
        m.starts[k + 1] = static_cast<std::uint32_t>(kept);
        read = end;
    }
    m.corners.resize(kept);
    d.total_polygons = m.polygon_count();
    d.total_corners = kept;
    d.positions = std::move(m.positions);
    d.corners = std::move(m.corners);
    d.starts = std::move(m.starts);
    d.colors = std::move(m.colors);
    defend(at);
}

void ObjectLibrary::call(const std::string& name, const FileLoc& name_loc, const std::vector<Transform>& ts,
                         const FileLoc& loc) {
    Definition& d = defs_.back();
    auto it = by_name_.find(name);
    if (it == by_name_.end()) {
        if (name == d.name) throw InputError(name_loc, "object '" + name + "' calls itself");
        throw InputError(name_loc, "undefined object '" + name + "' (objects may only call objects defined before them)");
    }
    const Definition& callee = defs_[it->second];
    if (callee.depth + 1 > limits_.max_depth)
        throw InputError(loc, "instances nested " + std::to_string(callee.depth + 1) + " deep, more than the limit " +
                                  std::to_string(limits_.max_depth) + " (--max-depth)");
    d.depth = std::max(d.depth, callee.depth + 1);
    d.total_polygons = sat_add(d.total_polygons, callee.total_polygons);
    d.total_corners = sat_add(d.total_corners, callee.total_corners);
    d.total_nodes = sat_add(d.total_nodes, sat_add(callee.total_nodes, 1));
    const glm::dmat4 m = compose(ts);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                throw InputError(loc, "the transforms of this call overflow a double (a factor or an offset "
                                      "reaches infinity)");
    d.calls.push_back({it->second, m, loc});
}

void ObjectLibrary::defend(const FileLoc&) {
    by_name_.emplace(defs_.back().name, static_cast<std::uint32_t>(defs_.size() - 1));
    vertex_index_.clear();
    open_ = false;
}

int ObjectLibrary::find(const std::string& name) const {
    auto it = by_name_.find(name);
    return it == by_name_.end() ? -1 : static_cast<int>(it->second);
}

std::uint32_t ObjectLibrary::root() const {
    int s = find("scene");
    return s >= 0 ? static_cast<std::uint32_t>(s) : static_cast<std::uint32_t>(defs_.size() - 1);
}

ObjectLibrary load_object_file(const std::string& path, Limits limits) {
    ObjectLibrary lib(limits);
    parse_object_file(path, lib, limits.max_file_bytes);
    return lib;
}

}  // namespace sr
