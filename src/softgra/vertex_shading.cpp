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

void SetUp::planes_of(const Range& r, const CopyArrays& a) {
    const Placement& pl = s_.placements()[r.placement];
    const StoredObject& o = s_.objects()[pl.object];
    std::vector<glm::dvec3> pts;
    for (std::uint32_t p = r.begin; p < r.end; ++p) {
        corners_of(pl, o, p, a.world, pts);
        const PolygonShape shape = polygon_shape(pts.data(), pts.size(), false);
        a.planes[p] = {shape.normal, shape.offset};
    }
}

void SetUp::normals_of(std::uint32_t pi, const CopyArrays& a) {
    const bool gouraud = shading_ == Mode::Gouraud;
    const Placement& pl = s_.placements()[pi];
    const StoredObject& o = s_.objects()[pl.object];
    const std::uint32_t nv = static_cast<std::uint32_t>(o.positions.size());
    std::fill_n(a.normals, nv, glm::dvec3(0.0));
    if (gouraud) std::fill_n(a.vertex_polygon, nv, kNone);
    for (std::uint32_t p = 0; p < o.polygon_count(); ++p) {
        const Plane& pp = a.planes[p];
        if (pp.normal == glm::dvec3(0.0)) continue;
        for (std::uint32_t i = o.starts[p]; i < o.starts[p + 1]; ++i) {
            a.normals[o.corners[i]] += pp.normal;
            if (gouraud && a.vertex_polygon[o.corners[i]] == kNone) a.vertex_polygon[o.corners[i]] = p;
        }
    }
    for (std::uint32_t v = 0; v < nv; ++v) a.normals[v] = unit_normal(a.normals[v]);
    if (!f_.crease.none()) crease_normals(pi, around_[pl.object], a);
}

void SetUp::values_of(const Range& r, const CopyArrays& a, ShadeCounts& c) {
    const StoredObject& o = s_.objects()[s_.placements()[r.placement].object];
    const std::uint64_t vb = f_.vertex_base[r.placement];
    for (std::uint32_t v = r.begin; v < r.end; ++v) {
        const std::uint32_t first = a.vertex_polygon[v];
        a.vertex_facing[v] = 0;  // no value kept
        if (first == kNone || a.normals[v] == glm::dvec3(0.0)) continue;
        const double facing = facing_of(a.planes[first]);
        f_.vertex_value[vb + v] = f_.shade_point(a.world[v], facing * a.normals[v], o.colors[first], c);
        a.vertex_facing[v] = static_cast<std::int8_t>(facing);
    }
}

/// With a crease: the normal at each corner of copy `pi` from its planes; for Gouraud,
/// each vertex's normal becomes the one at its first polygon's corner.
void SetUp::crease_normals(std::uint32_t pi, const VertexPolygons& around, const CopyArrays& a) {
    const StoredObject& o = s_.objects()[s_.placements()[pi].object];
    const std::uint64_t cb = f_.corner_base[pi];
    auto normal_of = [&](std::uint32_t q) { return a.planes[q].normal; };
    for (std::uint32_t p = 0; p < o.polygon_count(); ++p) {
        const glm::dvec3& own = a.planes[p].normal;
        for (std::uint32_t i = o.starts[p]; i < o.starts[p + 1]; ++i) {
            const std::uint32_t v = o.corners[i];
            f_.corner_normals[cb + i] = own == glm::dvec3(0.0) ? own
                                      : corner_normal(around.at(v), around.count(v), p, own, f_.crease, normal_of);
        }
    }
    if (shading_ != Mode::Gouraud) return;
    for (std::uint32_t v = 0; v < o.positions.size(); ++v) {
        const std::uint32_t first = a.vertex_polygon[v];
        if (first == kNone) continue;
        std::uint32_t i = o.starts[first];
        while (o.corners[i] != v) ++i;
        a.normals[v] = f_.corner_normals[cb + i];
    }
}

/// Gouraud: the intensity at vertex `v` of a copy whose first vertex is `vb`, normal `n`
/// (Frame::smooth_normal), for a polygon of `color`, plane `p`, seen from side `facing`
/// (shaded here where the vertex keeps no value for it).
glm::vec3 SetUp::corner_value(const CopyArrays& a, std::uint32_t v, std::uint64_t vb, const glm::dvec3& n,
                              const glm::vec3& color, double facing, const Plane& p, const StoredObject& o,
                              ShadeCounts& c) const {
    if (n == glm::dvec3(0.0)) return f_.shade_point(a.world[v], facing * p.normal, color, c);
    if (n == a.normals[v] && keeps_value(a, v, color, facing, o)) return f_.vertex_value[vb + v];
    return f_.shade_point(a.world[v], facing * n, color, c);
}

}  // namespace sr::softgra
