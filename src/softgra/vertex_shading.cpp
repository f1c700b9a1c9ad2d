// softgra's set-up (setup.h), the attributes at the corners: every copy's planes, the vertex
// normals (the paper's rule, or with a crease one per corner) and, for Gouraud, the
// intensity at each shared vertex, shaded once.
#include <algorithm>

#include <glm/geometric.hpp>

#include "setup.h"
#include "sr/geometry/polygon_shape.h"
#include "sr/util/parallel.h"

namespace sr::softgra {

void SetUp::attributes_set_up() {
    f_.planes.resize(plane_count_);
    f_.normals.resize(vertex_count_);
    if (shading_ == Mode::Gouraud) {
        f_.vertex_polygon.resize(vertex_count_);
        f_.vertex_value.resize(vertex_count_);
        f_.vertex_facing.resize(vertex_count_);
    }
    if (f_.crease.none()) return;
    const std::vector<StoredObject>& objects = s_.objects();
    std::vector<std::uint8_t> in_view(objects.size(), 0);
    f_.corner_base.assign(s_.placements().size(), 0);
    std::uint64_t corners = 0;
    for (std::uint32_t pi : visible_) {
        const std::uint32_t object = s_.placements()[pi].object;
        in_view[object] = 1;
        f_.corner_base[pi] = corners;
        corners += objects[object].corners.size();
    }
    f_.corner_normals.resize(corners);
    std::vector<std::uint32_t> needed;
    for (std::uint32_t i = 0; i < objects.size(); ++i)
        if (in_view[i]) needed.push_back(i);
    around_.resize(objects.size());
    parallel_for(static_cast<int>(needed.size()), f_.opt.threads,
                 [&](int k, int) { around_[needed[k]] = VertexPolygons(objects[needed[k]]); });
}

void SetUp::planes_of(const Range& r) {
    const Placement& pl = s_.placements()[r.placement];
    const StoredObject& o = s_.objects()[pl.object];
    std::vector<glm::dvec3> pts;
    for (std::uint32_t p = r.begin; p < r.end; ++p) {
        corners_of(pl, o, p, f_.vertex_base[r.placement], pts);
        const PolygonShape shape = polygon_shape(pts.data(), pts.size(), false);
        f_.planes[f_.plane_base[r.placement] + p] = {shape.normal, shape.offset};
    }
}

void SetUp::normals_of(std::uint32_t pi) {
    const bool gouraud = shading_ == Mode::Gouraud;
    const Placement& pl = s_.placements()[pi];
    const StoredObject& o = s_.objects()[pl.object];
    const std::uint64_t vb = f_.vertex_base[pi], pb = f_.plane_base[pi];
    std::fill_n(f_.normals.begin() + static_cast<std::ptrdiff_t>(vb), o.positions.size(), glm::dvec3(0.0));
    if (gouraud) std::fill_n(f_.vertex_polygon.begin() + static_cast<std::ptrdiff_t>(vb), o.positions.size(), kNone);
    for (std::uint32_t p = 0; p < o.polygon_count(); ++p) {
        const Plane& pp = f_.planes[pb + p];
        if (pp.normal == glm::dvec3(0.0)) continue;
        for (std::uint32_t i = o.starts[p]; i < o.starts[p + 1]; ++i) {
            f_.normals[vb + o.corners[i]] += pp.normal;
            if (gouraud && f_.vertex_polygon[vb + o.corners[i]] == kNone) f_.vertex_polygon[vb + o.corners[i]] = p;
        }
    }
    for (std::uint64_t v = vb; v < vb + o.positions.size(); ++v) f_.normals[v] = unit_normal(f_.normals[v]);
    if (!f_.crease.none()) crease_normals(pi, around_[pl.object]);
}

void SetUp::values_of(const Range& r, ShadeCounts& c) {
    const StoredObject& o = s_.objects()[s_.placements()[r.placement].object];
    const std::uint64_t vb = f_.vertex_base[r.placement], pb = f_.plane_base[r.placement];
    for (std::uint32_t v = r.begin; v < r.end; ++v) {
        const std::uint32_t first = f_.vertex_polygon[vb + v];
        f_.vertex_facing[vb + v] = 0;  // no value kept
        if (first == kNone || f_.normals[vb + v] == glm::dvec3(0.0)) continue;
        const double facing = facing_of(f_.planes[pb + first]);
        f_.vertex_value[vb + v] = f_.shade_point(world_[vb + v], facing * f_.normals[vb + v], o.colors[first], c);
        f_.vertex_facing[vb + v] = static_cast<std::int8_t>(facing);
    }
}

/// With a crease: the normal at each corner of copy `pi` from its planes; for Gouraud,
/// each vertex's normal becomes the one at its first polygon's corner.
void SetUp::crease_normals(std::uint32_t pi, const VertexPolygons& around) {
    const StoredObject& o = s_.objects()[s_.placements()[pi].object];
    const std::uint64_t vb = f_.vertex_base[pi], pb = f_.plane_base[pi], cb = f_.corner_base[pi];
    auto normal_of = [&](std::uint32_t q) { return f_.planes[pb + q].normal; };
    for (std::uint32_t p = 0; p < o.polygon_count(); ++p) {
        const glm::dvec3& own = f_.planes[pb + p].normal;
        for (std::uint32_t i = o.starts[p]; i < o.starts[p + 1]; ++i) {
            const std::uint32_t v = o.corners[i];
            f_.corner_normals[cb + i] = own == glm::dvec3(0.0) ? own
                                      : corner_normal(around.at(v), around.count(v), p, own, f_.crease, normal_of);
        }
    }
    if (shading_ != Mode::Gouraud) return;
    for (std::uint32_t v = 0; v < o.positions.size(); ++v) {
        const std::uint32_t first = f_.vertex_polygon[vb + v];
        if (first == kNone) continue;
        std::uint32_t i = o.starts[first];
        while (o.corners[i] != v) ++i;
        f_.normals[vb + v] = f_.corner_normals[cb + i];
    }
}

/// Gouraud: the intensity at placed vertex `v`, normal `n` (Frame::smooth_normal), for a
/// polygon of `color`, plane `p`, seen from side `facing` (shaded here where the vertex
/// keeps no value for it).
glm::vec3 SetUp::corner_value(std::uint64_t v, const glm::dvec3& n, const glm::vec3& color, double facing, const Plane& p,
                          const StoredObject& o, ShadeCounts& c) const {
    if (n == glm::dvec3(0.0)) return f_.shade_point(world_[v], facing * p.normal, color, c);
    if (n == f_.normals[v] && keeps_value(v, color, facing, o)) return f_.vertex_value[v];
    return f_.shade_point(world_[v], facing * n, color, c);
}

}  // namespace sr::softgra
