#include "views.h"

#include <algorithm>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "convex.h"
#include "sr/geometry/interpolate.h"
#include "sr/util/numerics.h"
#include "sr/util/parallel.h"

namespace sr::raca {

namespace {

/// The sphere about a box's centre through its corners, rounded up.
Sphere sphere_of(const Box& b) {
    return {0.5 * (b.lo + b.hi), 0.5 * glm::length(b.hi - b.lo) * (1 + numerics::kSphereMargin) + numerics::kTinyLength};
}

/// The shadow analysis places the vertices again up to this many (some 0.05 s); past it,
/// it works from the copies' boxes.
constexpr std::uint64_t kPlaceAgainLimit = 10'000'000;

}  // namespace

// The flattened scene.

glm::dvec3 FlatView::smooth_normal(const Hit& hit, const glm::dvec3& point, Scratch&, glm::dvec3* shadow_point,
                                   double side) const {
    return interpolated_normal(scene_, polygon(hit), point, shadow_point, side);
}

bool FlatView::convex_scene(double tol) const {
    const std::vector<Polygon>& ps = scene_.polygons;
    return convex(
        ps.size(), scene_.positions.size(),
        [&](auto&& f) {
            for (const Polygon& p : ps)
                if (!p.degenerate() && !f(p.normal, p.offset)) return;
        },
        [&](auto&& f) {
            for (const glm::dvec3& v : scene_.positions)
                if (!f(v)) return;
        },
        tol, 1e8);
}

Sphere FlatView::own_sphere(std::size_t k) const {
    // About the corners' box centre, as far as the farthest corner: a ball's own size.
    const Node& n = scene_.nodes[k];
    Sphere s;
    if (n.polygon_count == 0) return s;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    auto each_corner = [&](auto&& f) {
        for (std::uint32_t i = n.first_polygon; i < n.first_polygon + n.polygon_count; ++i) {
            const Polygon& p = scene_.polygons[i];
            for (std::uint32_t c = 0; c < p.count; ++c) f(scene_.corner_position(p, c));
        }
    };
    each_corner([&](const glm::dvec3& v) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    });
    s.center = 0.5 * (lo + hi);
    each_corner([&](const glm::dvec3& v) { s.radius = std::max(s.radius, glm::length(v - s.center)); });
    s.radius *= 1 + numerics::kSphereMargin;  // the rounding of the lengths
    return s;
}

bool FlatView::own_polygons_convex(std::size_t k, double tol) const {
    const Node& n = scene_.nodes[k];
    std::vector<std::uint32_t> verts;
    for (std::uint32_t i = n.first_polygon; i < n.first_polygon + n.polygon_count; ++i) {
        const Polygon& p = scene_.polygons[i];
        verts.insert(verts.end(), scene_.corners.begin() + p.first, scene_.corners.begin() + p.first + p.count);
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    return convex(
        n.polygon_count, verts.size(),
        [&](auto&& f) {
            for (std::uint32_t i = n.first_polygon; i < n.first_polygon + n.polygon_count; ++i) {
                const Polygon& p = scene_.polygons[i];
                if (!p.degenerate() && !f(p.normal, p.offset)) return;
            }
        },
        [&](auto&& f) {
            for (std::uint32_t v : verts)
                if (!f(scene_.positions[v])) return;
        },
        tol, 1e7);
}

// The placed scene.

PlacedView::PlacedView(const PlacedScene& scene, const Crease& crease, int threads)
    : scene_(scene), tracer_(scene, threads), crease_(crease) {
    const std::vector<StoredObject>& objects = scene.objects();
    adjacency_.resize(objects.size());
    for (std::size_t oi = 0; oi < objects.size(); ++oi) {
        const StoredObject& o = objects[oi];
        Adjacency& a = adjacency_[oi];
        a.polygons = VertexPolygons(o);
        a.used.reserve(o.positions.size());
        for (std::uint32_t v = 0; v < o.positions.size(); ++v)
            if (a.polygons.count(v) > 0) a.used.push_back(v);
    }
    // Each copy's sphere encloses its own world box and its descendants' spheres; the
    // copies come parent first, so children are done before their parent here.
    const std::vector<Placement>& pl = scene.placements();
    tree_.resize(pl.size());
    std::vector<Box> boxes(pl.size());
    for (std::size_t k = pl.size(); k-- > 0;) {
        Box b = scene.objects()[pl[k].object].polygon_count() ? scene.world_box(k)
                                                              : Box{glm::dvec3(std::numeric_limits<double>::max()),
                                                                    glm::dvec3(-std::numeric_limits<double>::max())};
        children(k, [&](std::size_t c) {
            if (boxes[c].empty()) return;
            b.lo = glm::min(b.lo, boxes[c].lo);
            b.hi = glm::max(b.hi, boxes[c].hi);
        });
        boxes[k] = b;
        tree_[k] = b.empty() ? Sphere{} : sphere_of(b);
    }
}

PolygonShape PlacedView::placed_shape(std::size_t placement, std::uint32_t local, CornerBuffer& buf, bool sphere) const {
    glm::dvec3* pts;
    const std::uint32_t n = tracer_.place_corners(static_cast<std::uint32_t>(placement), local, buf, pts);
    return polygon_shape(pts, n, sphere);
}

Surface PlacedView::surface(const Hit& hit, Scratch& s) const {
    const glm::dvec3 normal = tracer_.placed(hit.placement, hit.local, true, s.placed).normal;  // the hit's, made
    const StoredObject& o = scene_.objects()[scene_.placements()[hit.placement].object];
    return {normal, o.colors[hit.local], hit.placement};
}

glm::dvec3 PlacedView::vertex_normal(std::uint32_t placement, std::uint32_t local, std::uint32_t corner,
                                     const glm::dvec3& own, Scratch& s) const {
    // A direct-mapped cache of the last normals made, by (copy, vertex), or with a crease
    // by (copy, corner): there a vertex's polygons may see different normals.
    const Placement& pl = scene_.placements()[placement];
    const std::uint32_t v = scene_.objects()[pl.object].corners[corner];
    const std::uint64_t key = (static_cast<std::uint64_t>(placement) << 32) | (crease_.none() ? v : corner);
    Scratch::CachedNormal& slot = s.normals[(key * 0x9E3779B97F4A7C15ull) >> 54];
    if (slot.key == key) return slot.normal;
    // flatten's rule, on the copy's polygons placed again.
    const VertexPolygons& a = adjacency_[pl.object].polygons;
    slot = {key, corner_normal(a.at(v), a.count(v), local, own, crease_, [&](std::uint32_t q) {
                return placed_shape(placement, q, s.other, false).normal;
            })};
    return slot.normal;
}

glm::dvec3 PlacedView::smooth_normal(const Hit& hit, const glm::dvec3& point, Scratch& s, glm::dvec3* shadow_point,
                                     double side) const {
    if (shadow_point) *shadow_point = point;
    glm::dvec3* pts;
    const std::uint32_t n = tracer_.place_corners(hit.placement, hit.local, s.corners, pts);
    glm::dvec3* copy = s.other.reserve(n);  // polygon_shape may scale the points it is given
    std::copy(pts, pts + n, copy);
    const PolygonShape shape = polygon_shape(copy, n, true);
    if (n < 3 || shape.degenerate()) return shape.normal;
    const Placement& pl = scene_.placements()[hit.placement];
    const StoredObject& o = scene_.objects()[pl.object];
    const std::uint32_t b = o.starts[hit.local], e = o.starts[hit.local + 1];
    s.corner_normals.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const glm::dvec3 vn = vertex_normal(hit.placement, hit.local, pl.mirrored ? e - 1 - i : b + i, shape.normal, s);
        s.corner_normals[i] = vn == glm::dvec3(0.0) ? shape.normal : vn;
    }
    return interpolated_normal(pts, s.corner_normals.data(), n, shape.normal, shape.sphere.radius, point, shadow_point,
                               side);
}

Box PlacedView::bounds() const { return scene_.enclosing_box(kPlaceAgainLimit); }

bool PlacedView::convex_scene(double tol) const {
    // As for the flattened scene, on the placed corners; a scene too large to place twice
    // over is not examined (nothing is lost: its shadow rays are cast).
    if (scene_.placed_vertices() > kPlaceAgainLimit) return false;
    const std::vector<Placement>& pls = scene_.placements();
    CornerBuffer buf;
    BigArray<glm::dvec3> placed;
    return convex(
        scene_.placed_polygons(), scene_.placed_vertices(),
        [&](auto&& f) {
            for (std::size_t k = 0; k < pls.size(); ++k)
                for (std::uint32_t i = 0; i < scene_.objects()[pls[k].object].polygon_count(); ++i) {
                    const PolygonShape shape = placed_shape(k, i, buf, false);
                    if (!shape.degenerate() && !f(shape.normal, shape.offset)) return;
                }
        },
        [&](auto&& f) {
            for (std::size_t k = 0; k < pls.size(); ++k) {
                scene_.place_vertices(k, placed);
                for (const glm::dvec3& v : placed)
                    if (!f(v)) return;
            }
        },
        tol, 1e8);
}

Sphere PlacedView::own_sphere(std::size_t k) const {
    const Placement& pl = scene_.placements()[k];
    const StoredObject& o = scene_.objects()[pl.object];
    if (o.polygon_count() == 0) return {};
    // As the flattened scene's: about the placed corners' box centre, through the farthest
    // (the order of the corners does not matter to either). A scene too large to place its
    // corners once more takes the sphere about the copy's placed box.
    if (scene_.placed_vertices() > kPlaceAgainLimit) return sphere_of(scene_.world_box(k));
    // Two passes, each placing the corners again (the same bits), rather than an array of
    // them: a copy can have millions.
    Box b = box_of({});
    for (std::uint32_t v : adjacency_[pl.object].used) {
        const glm::dvec3 p = place_point(pl.matrix, o.positions[v]);
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    Sphere s;
    s.center = 0.5 * (b.lo + b.hi);
    for (std::uint32_t v : adjacency_[pl.object].used)
        s.radius = std::max(s.radius, glm::length(place_point(pl.matrix, o.positions[v]) - s.center));
    s.radius *= 1 + numerics::kSphereMargin;  // the rounding of the lengths
    return s;
}

bool PlacedView::own_polygons_convex(std::size_t k, double tol) const {
    const Placement& pl = scene_.placements()[k];
    const StoredObject& o = scene_.objects()[pl.object];
    // The vertices are placed once: the check may visit each for every plane.
    BigArray<glm::dvec3> verts;
    verts.reserve(adjacency_[pl.object].used.size());
    for (std::uint32_t v : adjacency_[pl.object].used) verts.push_back(place_point(pl.matrix, o.positions[v]));
    CornerBuffer buf;
    return convex(
        o.polygon_count(), verts.size(),
        [&](auto&& f) {
            for (std::uint32_t i = 0; i < o.polygon_count(); ++i) {
                const PolygonShape shape = placed_shape(k, i, buf, false);
                if (!shape.degenerate() && !f(shape.normal, shape.offset)) return;
            }
        },
        [&](auto&& f) {
            for (const glm::dvec3& v : verts)
                if (!f(v)) return;
        },
        tol, 1e7);
}

std::uint64_t PlacedView::degenerate_polygons(int threads) const {
    // Each object's polygons in chunks on `threads`, the chunks' counts summed.
    const std::vector<StoredObject>& objects = scene_.objects();
    std::vector<std::uint64_t> own(objects.size(), 0);
    constexpr std::size_t kChunk = 1 << 14;
    for (std::size_t oi = 0; oi < objects.size(); ++oi) {
        const StoredObject& o = objects[oi];
        std::vector<std::uint64_t> part((o.polygon_count() + kChunk - 1) / kChunk, 0);
        parallel_chunks(o.polygon_count(), kChunk, threads, [&](std::size_t b, std::size_t e, int c, int) {
            std::vector<glm::dvec3> pts;
            for (std::size_t k = b; k < e; ++k) {
                pts.clear();
                for (std::uint32_t i = o.starts[k]; i < o.starts[k + 1]; ++i) pts.push_back(o.positions[o.corners[i]]);
                if (polygon_shape(pts.data(), pts.size(), false).degenerate()) ++part[static_cast<std::size_t>(c)];
            }
        });
        for (std::uint64_t p : part) own[oi] += p;
    }
    std::uint64_t n = 0;
    for (const Placement& p : scene_.placements()) n += own[p.object];
    return n;
}

}  // namespace sr::raca
