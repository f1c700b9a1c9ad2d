#pragma once
/// What raca's caster asks of a scene, for its two forms: the flattened scene (world-space
/// lists and the paper's tree of spheres) and the placed scene (objects stored once, copies
/// as matrices). Both answer with the same bits: the placed view computes each world-space
/// value it needs with flatten's own arithmetic.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/geometry/placed_scene.h"
#include "sr/geometry/polygon_shape.h"
#include "sr/geometry/scene.h"
#include "sr/geometry/vertex_normals.h"
#include "sr/raca/instances.h"
#include "sr/raca/tracer.h"

namespace sr::raca {

/// The surface at a hit: the polygon's unit plane normal (its front side), its colour, and
/// the group (placed copy) it belongs to.
struct Surface {
    glm::dvec3 normal;
    glm::vec3 color;
    std::uint32_t group;
};

/// The flattened scene, traced by the paper's spheres or a hierarchy over its polygons.
class FlatView {
public:
    struct Scratch {};
    FlatView(const Scene& scene, Accel accel, int threads = 1) : scene_(scene), tracer_(scene, accel, threads) {}

    Hit nearest(const Ray& ray, Scratch&, TraceCounts& c) const { return tracer_.nearest(ray, 0.0, c); }
    /// nearest() for each of rays[0..n), n <= kPacketRays, into hits.
    void nearest(const Ray* rays, unsigned n, Hit* hits, Scratch&, TraceCounts& c) const {
        for (unsigned k = 0; k < n; ++k) hits[k] = tracer_.nearest(rays[k], 0.0, c);
    }
    bool blocked(const Ray& ray, double tmax, std::int64_t skip, Scratch&, TraceCounts& c) const {
        return tracer_.blocked(ray, 0.0, tmax, skip, c);
    }
    /// blocked() for each of rays[0..n), n <= kPacketRays, into out.
    void blocked(const Ray* rays, unsigned n, const double* tmax, const std::int64_t* skip, bool* out, Scratch& s,
                 TraceCounts& c) const {
        for (unsigned k = 0; k < n; ++k) out[k] = blocked(rays[k], tmax[k], skip[k], s, c);
    }
    Surface surface(const Hit& hit, Scratch&) const {
        const Polygon& p = polygon(hit);
        return {p.normal, p.color, p.node};
    }
    /// The interpolated normal at `point` of the hit polygon; with `shadow_point`, also
    /// where a shadow ray starts, seen from `side` (terminator_point, interpolate.h).
    glm::dvec3 smooth_normal(const Hit& hit, const glm::dvec3& point, Scratch&, glm::dvec3* shadow_point = nullptr,
                             double side = 1) const;

    /// The box of every vertex.
    Box bounds() const { return box_of(scene_.positions); }
    /// Whether the whole scene is one convex solid or flat sheet (within `tol`).
    bool convex_scene(double tol) const;

    // The groups (placed copies) for the shadow analysis: group 0 is the root.
    std::size_t groups() const { return scene_.nodes.size(); }
    Sphere own_sphere(std::size_t k) const;  ///< around the group's own polygons (radius 0: none)
    const Sphere& tree_sphere(std::size_t k) const { return scene_.nodes[k].sphere; }
    bool own_polygons_convex(std::size_t k, double tol) const;
    std::uint32_t object_of(std::size_t k) const { return scene_.nodes[k].object; }
    template <class F>
    void children(std::size_t k, F&& f) const {
        const Node& n = scene_.nodes[k];
        for (std::uint32_t c = 0; c < n.child_count; ++c) f(n.first_child + c);
    }
    /// Calls f(sphere) for each of the group's non-degenerate polygons until it returns false.
    template <class F>
    void polygon_spheres(std::size_t k, F&& f) const {
        const Node& n = scene_.nodes[k];
        for (std::uint32_t i = n.first_polygon; i < n.first_polygon + n.polygon_count; ++i)
            if (!scene_.polygons[i].degenerate() && !f(scene_.polygons[i].sphere)) return;
    }

private:
    const Polygon& polygon(const Hit& hit) const { return scene_.polygons[static_cast<std::size_t>(hit.polygon)]; }
    const Scene& scene_;
    Tracer tracer_;
};

/// The placed scene, copies kept, traced by InstanceTracer.
class PlacedView {
public:
    /// A worker's own: the placed polygons it tested last, room for placed corners, and the
    /// vertex normals it made last (a ray next to the last one mostly meets the same
    /// vertices), by copy and vertex — by copy and corner with a crease angle.
    struct Scratch {
        PlacedPolygons placed;
        CornerBuffer corners, other;
        struct CachedNormal {
            std::uint64_t key = ~std::uint64_t(0);
            glm::dvec3 normal;
        };
        std::vector<CachedNormal> normals = std::vector<CachedNormal>(1024);
        std::vector<glm::dvec3> corner_normals;
    };
    /// `crease`: the rule of the smooth normals (vertex_normals.h).
    /// Builds the tracer's hierarchies on `threads`.
    explicit PlacedView(const PlacedScene& scene, const Crease& crease = {}, int threads = 1);

    Hit nearest(const Ray& ray, Scratch& s, TraceCounts& c) const { return tracer_.nearest(ray, 0.0, s.placed, c); }
    /// nearest() for each of rays[0..n), n <= kPacketRays, into hits: walked as a packet.
    void nearest(const Ray* rays, unsigned n, Hit* hits, Scratch& s, TraceCounts& c) const {
        tracer_.nearest(rays, n, 0.0, hits, s.placed, c);
    }
    bool blocked(const Ray& ray, double tmax, std::int64_t skip, Scratch& s, TraceCounts& c) const {
        return tracer_.blocked(ray, 0.0, tmax, skip, s.placed, c);
    }
    /// blocked() for each of rays[0..n), n <= kPacketRays, into out: walked as a packet.
    void blocked(const Ray* rays, unsigned n, const double* tmax, const std::int64_t* skip, bool* out, Scratch& s,
                 TraceCounts& c) const {
        tracer_.blocked(rays, n, 0.0, tmax, skip, out, s.placed, c);
    }
    Surface surface(const Hit& hit, Scratch& s) const;
    /// As FlatView's.
    glm::dvec3 smooth_normal(const Hit& hit, const glm::dvec3& point, Scratch& s, glm::dvec3* shadow_point = nullptr,
                             double side = 1) const;

    /// The box of every placed vertex (for a scene too large to place again, of the copies' boxes).
    Box bounds() const;
    bool convex_scene(double tol) const;

    std::size_t groups() const { return scene_.placements().size(); }
    Sphere own_sphere(std::size_t k) const;
    const Sphere& tree_sphere(std::size_t k) const { return tree_[k]; }
    bool own_polygons_convex(std::size_t k, double tol) const;
    std::uint32_t object_of(std::size_t k) const { return scene_.placements()[k].object; }
    template <class F>
    void children(std::size_t k, F&& f) const {
        const std::vector<Placement>& pl = scene_.placements();
        for (std::size_t c = k + 1; c < pl[k].end; c = pl[c].end) f(c);
    }
    template <class F>
    void polygon_spheres(std::size_t k, F&& f) const {
        const std::uint32_t n = scene_.objects()[scene_.placements()[k].object].polygon_count();
        CornerBuffer buf;
        for (std::uint32_t i = 0; i < n; ++i) {
            const PolygonShape shape = placed_shape(k, i, buf, true);
            if (!shape.degenerate() && !f(shape.sphere)) return;
        }
    }
    /// The zero-area polygons: each object's own (counted on `threads`), once per copy of it.
    std::uint64_t degenerate_polygons(int threads = 1) const;

private:
    /// The shape (plane, and sphere where asked) of polygon `local` of copy `placement`.
    PolygonShape placed_shape(std::size_t placement, std::uint32_t local, CornerBuffer& buf, bool sphere) const;
    /// The unit normal at stored corner `corner` of polygon `local` (unit normal `own`) of
    /// copy `placement`, as flatten makes it.
    glm::dvec3 vertex_normal(std::uint32_t placement, std::uint32_t local, std::uint32_t corner, const glm::dvec3& own,
                             Scratch& s) const;

    const PlacedScene& scene_;
    InstanceTracer tracer_;
    /// Per object, the polygons at each vertex (in their order).
    struct Adjacency {
        VertexPolygons polygons;
        BigArray<std::uint32_t> used;  ///< the vertices some polygon has, in order
    };
    std::vector<Adjacency> adjacency_;
    Crease crease_;
    std::vector<Sphere> tree_;  ///< per placement: around its world box and its descendants'
};

}  // namespace sr::raca
