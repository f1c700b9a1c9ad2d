#pragma once
/// raca's tracer for a placed scene, with its copies kept: one hierarchy per stored object
/// in the object's own coordinates, and one over the placed copies' world boxes (the
/// paper's two levels, objects then polygons, as Embree's instances and pbrt's transformed
/// primitives keep them). A ray enters a copy through the copy's inverse matrix; the exact
/// test then decides in world space on the candidate's corners as flatten places them (a
/// copy placed by the identity: as stored, Instance::as_stored), so every hit is the one
/// the flattened scene gives, to the bit, in memory for the stored polygons only.
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sr/geometry/camera.h"
#include "sr/geometry/corner_buffer.h"
#include "sr/geometry/placed_scene.h"
#include "sr/geometry/polygon_shape.h"
#include "sr/raca/bvh.h"
#include "sr/raca/bvh_packet.h"
#include "sr/raca/tracer.h"

namespace sr::raca {

/// A worker's memory of the placed polygons it tested last — a ray next to the last one
/// mostly meets the same ones: their world corners, and their plane once made, by copy and
/// polygon in a direct-mapped table. It holds what placing them again would give, so the
/// hits are the same bits with it or without. Polygons of more than 8 corners share one
/// slot, their corners kept apart.
class PlacedPolygons {
public:
    struct Polygon {
        std::uint64_t key = kNone;
        std::uint32_t count = 0;     ///< corners
        bool planed = false;         ///< normal and offset made
        glm::dvec3 normal{0.0};      ///< zero: no area
        double offset = 0;
        const glm::dvec3* corners = nullptr;  ///< in drawing order (own, or a wide polygon's)
        glm::dvec3 own[8];
    };

private:
    friend class InstanceTracer;
    static constexpr std::uint64_t kNone = ~std::uint64_t(0);
    static constexpr int kSlotBits = 9;
    static std::uint64_t key(std::uint32_t placement, std::uint32_t local) {
        return (static_cast<std::uint64_t>(placement) << 32) | local;
    }
    Polygon& slot(std::uint64_t key) { return slots_[(key * 0x9E3779B97F4A7C15ull) >> (64 - kSlotBits)]; }
    std::vector<Polygon> slots_ = std::vector<Polygon>(std::size_t(1) << kSlotBits);
    Polygon wide_;
    CornerBuffer wide_corners_;
};

struct RayFrame;

class InstanceTracer {
public:
    /// Keeps a reference to `scene`, which must outlive the tracer (a temporary cannot bind);
    /// builds its hierarchies on `threads`.
    explicit InstanceTracer(const PlacedScene& scene, int threads = 1);
    explicit InstanceTracer(const PlacedScene&&, int = 1) = delete;
    /// Not copied: each object's hierarchy points at the tracer's own candidates.
    InstanceTracer(const InstanceTracer&) = delete;
    InstanceTracer& operator=(const InstanceTracer&) = delete;

    /// As Tracer::nearest: the nearest hit with t in (tmin, ∞), ties to the lower index
    /// among all placed polygons (flatten's order).
    /// `memory`: the calling worker's own.
    Hit nearest(const Ray& ray, double tmin, PlacedPolygons& memory, TraceCounts& c) const;
    /// nearest() for each of rays[0..n), n <= kPacketRays, into hits[k]: the same hits, the
    /// rays walked as one packet where they travel together (coherent rays: a row of
    /// pixel corners), else one by one.
    void nearest(const Ray* rays, unsigned n, double tmin, Hit* hits, PlacedPolygons& memory, TraceCounts& c) const;
    /// As Tracer::blocked: whether a placed polygon other than `skip` is hit in (tmin, tmax).
    bool blocked(const Ray& ray, double tmin, double tmax, std::int64_t skip, PlacedPolygons& memory,
                 TraceCounts& c) const;
    /// blocked() for each of rays[0..n), n <= kPacketRays, with its own tmax[k] and skip[k],
    /// into out[k]: walked as one packet where the rays travel together (the shadow rays of
    /// neighbouring corners toward one light), else one by one.
    void blocked(const Ray* rays, unsigned n, double tmin, const double* tmax, const std::int64_t* skip, bool* out,
                 PlacedPolygons& memory, TraceCounts& c) const;

    /// The world corners of polygon `local` of copy `placement`, in drawing order (reversed
    /// for a mirrored copy), as flatten makes them, into `corners` (room for them); returns
    /// their number.
    std::uint32_t place_corners(std::uint32_t placement, std::uint32_t local, CornerBuffer& buf,
                                glm::dvec3*& corners) const;
    /// The same corners through the worker's `memory`, and with `plane` the polygon's plane
    /// as flatten makes it. Valid until the next call with the same `memory`.
    /// The walks' own lookup (below), the polygon's corners found by its number.
    const PlacedPolygons::Polygon& placed(std::uint32_t placement, std::uint32_t local, bool plane,
                                          PlacedPolygons& memory) const {
        const StoredObject& o = scene_.objects()[scene_.placements()[placement].object];
        return placed(placement, local, corners_of(o, local), plane, memory);
    }

    const PlacedScene& scene() const { return scene_; }
    /// The placed copies that hold polygons, with the box each was given.
    std::size_t instance_count() const { return instances_.size(); }

private:
    /// A stored polygon as the walks meet it, in its object's leaf order (the hierarchy's
    /// items are these, by place): its number and, for a triangle, its vertices in drawing
    /// order — what its test reads, next to its leaf's other polygons'. Another polygon holds
    /// kRun (kBentRun for a bent one, sr::bent: met on its fan), then where its corners
    /// start in the object's list, and their count.
    struct Candidate {
        static constexpr std::uint32_t kRun = ~std::uint32_t(0);  ///< no vertex has this number
        static constexpr std::uint32_t kBentRun = kRun - 1;       ///< nor this one
        std::uint32_t local;
        std::uint32_t vertex[3];
        bool triangle() const { return vertex[0] < kBentRun; }
        bool bent() const { return vertex[0] == kBentRun; }
    };
    /// A polygon's vertex numbers, in drawing order: `count` of them from `vertices`.
    struct CornerRun {
        const std::uint32_t* vertices;
        std::uint32_t count;
    };
    static CornerRun corners_of(const StoredObject& o, const Candidate& c) {
        if (c.triangle()) return {c.vertex, 3};
        return {o.corners.data() + c.vertex[1], c.vertex[2]};
    }
    static CornerRun corners_of(const StoredObject& o, std::uint32_t local) {
        return {o.corners.data() + o.starts[local], o.starts[local + 1] - o.starts[local]};
    }
    struct Instance {
        glm::dmat4 inverse;       ///< object = inverse · world
        double pad_fixed, pad_per_origin;  ///< the object-space box padding: fixed + per |origin|
        std::uint32_t placement;
        bool invertible;          ///< else (a singular map) every polygon of the copy is tested
        /// Placed by the identity, which gives a point p back as p + 0: p itself but for a
        /// zero's sign, to which the inside test (comparisons of products and sums, no
        /// division) is blind. The inside test then reads the stored corners where they are,
        /// and the copy's packets take the world rays as their own; the plane is still made
        /// from the placed corners.
        bool as_stored;
    };
    /// The world corners of the polygon with vertices `run` in copy `placement`.
    std::uint32_t place_into(const Placement& pl, const CornerRun& run, glm::dvec3* out) const;
    /// placed() for the polygon with vertices `run` (it is polygon `local`), from its slot.
    const PlacedPolygons::Polygon& placed(std::uint32_t placement, std::uint32_t local, const CornerRun& run,
                                          bool plane, PlacedPolygons& memory) const {
        const std::uint64_t key = PlacedPolygons::key(placement, local);
        const PlacedPolygons::Polygon& p = memory.slot(key);
        if (p.key == key && (p.planed || !plane)) return p;
        return place_anew(placement, local, run, plane, memory);
    }
    /// placed() where the slot does not hold the polygon, or not yet its plane.
    const PlacedPolygons::Polygon& place_anew(std::uint32_t placement, std::uint32_t local, const CornerRun& run,
                                              bool plane, PlacedPolygons& memory) const;
    /// inside(corner) with corner(j) the world corner j of polygon `local` (vertices `run`) of
    /// copy `in` (of object `o`): read where it is stored (Instance::as_stored) or placed
    /// through the worker's `memory`.
    template <class Inside>
    auto inside_test(const Instance& in, std::uint32_t local, const StoredObject& o, const CornerRun& run,
                     PlacedPolygons& memory, Inside&& inside) const;
    /// The exact test of the ray against candidate `c` of copy `in`: whether it hits, and
    /// where (t).
    bool meets(const RayFrame& rs, const Instance& in, const Candidate& c, PlacedPolygons& memory, double& t) const;
    /// The ray in copy `in`'s own coordinates, as its box tests see it.
    SlabRay object_ray(const Instance& in, const Ray& ray) const;
    /// The ray through copy `in` alone: visit(index, placement, local, t) for each hit, until
    /// it returns false (then false). Placed polygon `skip` (a shadow ray's own; -1: none) is
    /// not tested.
    template <WalkOrder kOrder, class Visit>
    bool walk_copy(const RayFrame& rs, double origin_norm, const Instance& in, const double& tmax, std::int64_t skip,
                   PlacedPolygons& memory, Visit& visit, std::uint64_t& boxes, std::uint64_t& tests) const;
    template <WalkOrder kOrder, class Visit>
    void walk(const Ray& ray, const double& tmax, std::int64_t skip, PlacedPolygons& memory, Visit&& visit,
              TraceCounts& c) const;
    /// The packet's walk: offer(k, index, placement, local, t) for each hit of ray k, whose
    /// boxes are cut at tmax[k] (all kPacketRays of them, read again after each leaf: an
    /// offer may lower them); offer returns whether ray k wants more. In the any-hit walk
    /// (shadow rays) ray k does not test placed polygon skip[k]; the nearest-hit walk reads
    /// no skip (null). False where the rays cannot travel together at the top level (nothing
    /// walked); a scene of one invertible copy has no top level to walk, and its rays that
    /// cannot travel together go through the copy one by one (true).
    template <WalkOrder kOrder, class Offer>
    bool walk(const Ray* rays, const double* tmax, const std::int64_t* skip, unsigned n, PlacedPolygons& memory,
              Offer&& offer, TraceCounts& c) const;

    const PlacedScene& scene_;
    std::vector<Bvh> objects_;  ///< per stored object, over its polygons of 3 or more corners, by place
    std::vector<BigArray<Candidate>> candidates_;  ///< per stored object, its hierarchy's items in leaf order
    std::vector<Instance> instances_;
    Bvh top_;                   ///< over instances_, by their world boxes
    Lanes4 lanes_ = native_lanes();  ///< asked once, not per walk
};

}  // namespace sr::raca
