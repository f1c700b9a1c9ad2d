#include "sr/raca/instances.h"

/// InstanceTracer's walks: a ray, or a packet, through the hierarchy over the copies and
/// into each copy it enters, the candidates' corners placed (and remembered) for the exact
/// test, or read as stored for a copy placed by the identity. instance_build.cpp builds
/// what they walk.
#include <algorithm>
#include <limits>

#include "sr/raca/exact_test.h"
#include "sr/util/numerics.h"

namespace sr::raca {

namespace {

/// nearest()'s rule for a hit at t on placed polygon `index`: it replaces `best` when
/// nearer (nearer_hit), and the bound is lowered to it, still admitting ties.
inline void keep_nearer(double tmin, std::uint64_t index, std::uint32_t placement, std::uint32_t local, double t,
                        Hit& best, double& tmax) {
    const std::int64_t i = static_cast<std::int64_t>(index);
    if (t > tmin && nearer_hit(t, i, best.t, best.polygon)) {
        best = {t, i, placement, local};
        tmax = t * (1 + numerics::kTie);
    }
}

/// Where the ray meets placed polygon `p`, whose outline it passes inside (its plane made):
/// on the plane, or for a bent one on its fan (exact_test.h, meets_fan), at t > 0.
/// The fan's test out of line: rare, and kept out of the walks' hot code.
[[gnu::noinline]] bool meets_placed_fan(const RayFrame& rs, const PlacedPolygons::Polygon& p, double& t) {
    return meets_fan(rs, p.count, [&](std::uint32_t j) -> const glm::dvec3& { return p.corners[j]; }, 0.0, t);
}
[[gnu::always_inline]] inline bool meets_placed(const RayFrame& rs, const PlacedPolygons::Polygon& p, bool bent,
                                                double& t) {
    if (__builtin_expect(bent, 0)) return meets_placed_fan(rs, p, t);
    return meets_plane(rs, p.normal, p.offset, 0.0, t);
}

/// blocked()'s rule: whether a hit at t blocks the segment (the walks never offer the
/// polygon the ray leaves: its skip is not tested).
inline bool blocks(double t, double tmin, double tmax) { return t > tmin && t < tmax; }

/// A walk's visit that, as the walk enters a leaf of an object of kOutOfCacheItems
/// candidates or more (too large for the caches), first asks for the vertices of the
/// leaf's triangles (bvh_walk.h's AsksAhead): the leaf's tests then wait on them together,
/// not one after another.
template <class Test, class Candidate>
struct VerticesAhead {
    Test& test;
    const StoredObject& object;
    const Candidate* candidates;
    bool far;
    template <class... A>
    [[gnu::always_inline]] auto operator()(A... a) {
        return test(a...);
    }
    [[gnu::always_inline]] void ahead(std::uint32_t first, std::uint32_t count) const {
        if (!far) return;
        for (std::uint32_t i = first; i < first + count; ++i) {
            const Candidate& c = candidates[i];
            if (!c.triangle()) continue;
            for (const std::uint32_t v : c.vertex)  // a vertex may straddle two lines
                bvh_detail::prefetch_ends(object.positions.data() + v, sizeof(glm::dvec3));
        }
    }
};
template <class Test, class Candidate>
VerticesAhead<Test, Candidate> vertices_ahead(Test& test, const StoredObject& o, const BigArray<Candidate>& list) {
    return {test, o, list.data(), list.size() >= kOutOfCacheItems};
}

}  // namespace

std::uint32_t InstanceTracer::place_into(const Placement& pl, const CornerRun& run, glm::dvec3* out) const {
    const StoredObject& o = scene_.objects()[pl.object];
    const std::uint32_t n = run.count;
    for (std::uint32_t i = 0; i < n; ++i)
        out[i] = place_point(pl.matrix, o.positions[run.vertices[pl.mirrored ? n - 1 - i : i]]);
    return n;
}

std::uint32_t InstanceTracer::place_corners(std::uint32_t placement, std::uint32_t local, CornerBuffer& buf,
                                            glm::dvec3*& corners) const {
    const Placement& pl = scene_.placements()[placement];
    const CornerRun run = corners_of(scene_.objects()[pl.object], local);
    corners = buf.reserve(run.count);
    return place_into(pl, run, corners);
}

const PlacedPolygons::Polygon& InstanceTracer::place_anew(std::uint32_t placement, std::uint32_t local,
                                                          const CornerRun& run, bool plane,
                                                          PlacedPolygons& memory) const {
    const std::uint32_t n = run.count;
    const std::uint64_t key = PlacedPolygons::key(placement, local);
    const bool wide = n > std::size(memory.wide_.own);
    PlacedPolygons::Polygon& p = wide ? memory.wide_ : memory.slot(key);
    if (p.key != key) {  // a wide polygon has the one slot, its corners in wide_corners_
        glm::dvec3* corners = wide ? memory.wide_corners_.reserve(n) : p.own;
        p.count = place_into(scene_.placements()[placement], run, corners);
        p.corners = corners;
        p.key = key;
        p.planed = false;
    }
    if (plane && !p.planed) {
        // polygon_shape may scale the points it is given: it gets a copy.
        CornerBuffer copy;
        glm::dvec3* pts = copy.reserve(n);
        std::copy(p.corners, p.corners + n, pts);
        const PolygonShape shape = polygon_shape(pts, n, false);
        p.normal = shape.normal;
        p.offset = shape.offset;
        p.planed = true;
    }
    return p;
}

template <class Inside>
[[gnu::always_inline]] inline auto InstanceTracer::inside_test(const Instance& in, std::uint32_t local,
                                                             const StoredObject& o, const CornerRun& run,
                                                             PlacedPolygons& memory, Inside&& inside) const {
    if (in.as_stored) return inside([&](std::uint32_t j) -> const glm::dvec3& { return o.positions[run.vertices[j]]; });
    const PlacedPolygons::Polygon& p = placed(in.placement, local, run, false, memory);
    return inside([&](std::uint32_t j) -> const glm::dvec3& { return p.corners[j]; });
}

[[gnu::always_inline]] inline bool InstanceTracer::meets(const RayFrame& rs, const Instance& in, const Candidate& c,
                                                        PlacedPolygons& memory, double& t) const {
    // The exact test, on the corners placed as flatten places them (as stored, for the
    // identity: Instance::as_stored): inside first (it needs no plane), then the plane of
    // the placed corners.
    const StoredObject& o = scene_.objects()[scene_.placements()[in.placement].object];
    const CornerRun run = corners_of(o, c);
    if (!inside_test(in, c.local, o, run, memory, [&](auto corner) { return passes_inside(rs, run.count, corner); }))
        return false;
    const PlacedPolygons::Polygon& p = placed(in.placement, c.local, run, true, memory);
    return p.normal != glm::dvec3(0.0) && meets_placed(rs, p, c.bent(), t);
}

[[gnu::always_inline]] inline SlabRay InstanceTracer::object_ray(const Instance& in, const Ray& ray) const {
    const glm::dvec3 o = glm::dvec3(in.inverse * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 d = glm::dvec3(in.inverse * glm::dvec4(ray.direction, 0.0));
    return SlabRay(o, d);
}

template <WalkOrder kOrder, class Visit>
[[gnu::always_inline]] inline bool InstanceTracer::walk_copy(const RayFrame& rs, double origin_norm,
                                                             const Instance& in, const double& tmax,
                                                             std::int64_t skip, PlacedPolygons& memory,
                                                             Visit& visit, std::uint64_t& boxes,
                                                             std::uint64_t& tests) const {
    const Placement& pl = scene_.placements()[in.placement];
    const BigArray<Candidate>& candidates = candidates_[pl.object];
    bool go_on = true;
    auto test = [&](std::uint32_t place) {
        const Candidate& c = candidates[place];
        if (static_cast<std::int64_t>(pl.first_polygon + c.local) == skip) return true;  // not even tested
        ++tests;
        double t;
        if (!meets(rs, in, c, memory, t)) return true;
        go_on = visit(pl.first_polygon + c.local, in.placement, c.local, t);
        return go_on;
    };
    const Bvh& bvh = objects_[pl.object];
    if (!in.invertible) {  // no usable inverse (scales that underflow): every polygon is tested
        for (std::uint32_t place = 0; place < candidates.size(); ++place)
            if (!test(place)) break;
        return go_on;
    }
    walk_bvh<kOrder>(bvh, object_ray(in, rs.ray), tmax, in.pad_fixed + in.pad_per_origin * origin_norm, boxes,
                     vertices_ahead(test, scene_.objects()[pl.object], candidates), lanes_);
    return go_on;
}

template <WalkOrder kOrder, class Visit>
void InstanceTracer::walk(const Ray& ray, const double& tmax, std::int64_t skip, PlacedPolygons& memory,
                          Visit&& visit, TraceCounts& c) const {
    const RaySpace rs(ray);
    const double origin_norm = numerics::max_abs(ray.origin);
    std::uint64_t boxes = 0, entries = 0, tests = 0;
    walk_bvh<kOrder>(top_, rs.slab, tmax, 0.0, boxes, [&](std::uint32_t i) __attribute__((always_inline)) {
        ++entries;
        return walk_copy<kOrder>(rs, origin_norm, instances_[i], tmax, skip, memory, visit, boxes, tests);
    }, lanes_);
    c[TraceCount::BoxTests] += boxes;
    c[TraceCount::InstanceEntries] += entries;
    c[TraceCount::PolygonTests] += tests;
}

Hit InstanceTracer::nearest(const Ray& ray, double tmin, PlacedPolygons& memory, TraceCounts& c) const {
    Hit best;
    double tmax = std::numeric_limits<double>::infinity();
    walk<WalkOrder::NearestFirst>(ray, tmax, -1, memory, [&](std::uint64_t index, std::uint32_t placement, std::uint32_t local, double t) {
        keep_nearer(tmin, index, placement, local, t, best, tmax);
        return true;
    }, c);
    return best;
}

template <WalkOrder kOrder, class Offer>
bool InstanceTracer::walk(const Ray* rays, const double* tmax, const std::int64_t* skip, unsigned n,
                          PlacedPolygons& memory, Offer&& offer, TraceCounts& c) const {
    PacketRays world;
    double origin_norm[kPacketRays];
    const double pads[kPacketRays] = {};
    for (unsigned k = 0; k < kPacketRays; ++k) {  // the lanes left over repeat the first ray
        const Ray& r = rays[k < n ? k : 0];
        world.set(k, r.origin, r.direction);
        origin_norm[k] = numerics::max_abs(r.origin);
    }
    // One copy (a written-out scene, an imported mesh): the hierarchy over the copies would
    // only cull rays by its world box, and the copy's own walk culls conservatively by
    // itself, so the rays go straight in (each counted as entering it). Not for a copy
    // without an inverse, whose every polygon a ray entering it tests.
    const bool one_copy = instances_.size() == 1 && instances_[0].invertible;
    bvh_detail::FloatPacket top;
    if (!one_copy && !set_packet(top_, world, pads, top, lanes_)) return false;
    RayFrame rs[kPacketRays];
    for (unsigned k = 0; k < n; ++k) rs[k] = RayFrame(rays[k]);
    FramePacket frames;
    frames.set(rs, n);
    std::uint64_t boxes = 0, entries = 0, tests = 0;
    auto enter = [&](std::uint32_t i, PacketMask lanes) {
        const Instance& in = instances_[i];
        const Placement& pl = scene_.placements()[in.placement];
        const Bvh& bvh = objects_[pl.object];
        const BigArray<Candidate>& candidates = candidates_[pl.object];
        const StoredObject& o = scene_.objects()[pl.object];
        entries += ray_count(lanes);
        bvh_detail::FloatPacket p;
        if (in.invertible && (lanes & (lanes - 1)) != 0) {  // one ray alone goes alone: cheaper
            // The rays in the copy's own coordinates (as object_ray makes each; for the
            // identity, Instance::as_stored, the world rays: set_packet cannot see a zero's
            // sign either).
            PacketRays local;
            double local_pads[kPacketRays];
            const glm::dmat4& m = in.inverse;
            if (in.as_stored) local = world;
            else
                for (unsigned k = 0; k < kPacketRays; ++k)
                    for (int r = 0; r < 3; ++r) {
                        local.origin[r][k] = m[0][r] * world.origin[0][k] + m[1][r] * world.origin[1][k] +
                                             m[2][r] * world.origin[2][k] + m[3][r];
                        local.direction[r][k] = m[0][r] * world.direction[0][k] +
                                                m[1][r] * world.direction[1][k] + m[2][r] * world.direction[2][k];
                    }
            const unsigned f = static_cast<unsigned>(__builtin_ctz(lanes));
            for (unsigned k = 0; k < kPacketRays; ++k) {
                const unsigned j = lanes >> k & 1 ? k : f;
                local_pads[k] = in.pad_fixed + in.pad_per_origin * origin_norm[j];
            }
            if (lanes != (1u << kPacketRays) - 1) local.repeat_first(lanes);
            if (set_packet(bvh, local, local_pads, p, lanes_)) {
                PacketMask left = lanes;  // the rays that still want hits
                auto test = [&](std::uint32_t place, PacketMask m) {
                    // meets() for the rays of m together (but a shadow ray and the polygon
                    // it leaves): inside first, then the plane.
                    const Candidate& c = candidates[place];
                    const std::uint32_t k = c.local;
                    PacketMask tested = m;
                    if constexpr (kOrder == WalkOrder::Any)  // the shadow rays' walk: the one with a skip
                        for (PacketMask r = m; r != 0; r &= r - 1) {
                            const unsigned ray = static_cast<unsigned>(__builtin_ctz(r));
                            if (skip[ray] == static_cast<std::int64_t>(pl.first_polygon + k)) tested &= ~(1u << ray);
                        }
                    if (tested == 0) return m & left;
                    tests += ray_count(tested);
                    const CornerRun run = corners_of(o, c);
                    const PacketMask inside = inside_test(in, k, o, run, memory, [&](auto corner) {
                        return passes_inside(frames, tested, run.count, corner);
                    });
                    if (inside == 0) return m & left;
                    const PlacedPolygons::Polygon& poly = placed(in.placement, k, run, true, memory);
                    if (poly.normal == glm::dvec3(0.0)) return m & left;
                    for (PacketMask r = inside; r != 0; r &= r - 1) {
                        const unsigned ray = static_cast<unsigned>(__builtin_ctz(r));
                        double t;
                        if (meets_placed(rs[ray], poly, c.bent(), t) &&
                            !offer(ray, pl.first_polygon + k, in.placement, k, t))
                            left &= ~(1u << ray);
                    }
                    return m & left;
                };
                walk_packet(bvh, p, tmax, lanes, boxes, vertices_ahead(test, o, candidates), lanes_);
                return left;
            }
        }
        PacketMask left = lanes;
        for (PacketMask m = lanes; m != 0; m &= m - 1) {  // the copy turns them apart: one by one
            const unsigned ray = static_cast<unsigned>(__builtin_ctz(m));
            auto visit = [&](std::uint64_t index, std::uint32_t placement, std::uint32_t local, double t) {
                return offer(ray, index, placement, local, t);
            };
            if (!walk_copy<kOrder>(rs[ray], origin_norm[ray], in, tmax[ray], skip ? skip[ray] : -1, memory, visit,
                                   boxes, tests))
                left &= ~(1u << ray);
        }
        return left;
    };
    if (one_copy) enter(0, (1u << n) - 1);
    else walk_packet(top_, top, tmax, (1u << n) - 1, boxes, enter, lanes_);
    c[TraceCount::BoxTests] += boxes;
    c[TraceCount::InstanceEntries] += entries;
    c[TraceCount::PolygonTests] += tests;
    return true;
}

void InstanceTracer::nearest(const Ray* rays, unsigned n, double tmin, Hit* hits, PlacedPolygons& memory,
                             TraceCounts& c) const {
    double tmax[kPacketRays];
    for (unsigned k = 0; k < kPacketRays; ++k) {
        tmax[k] = std::numeric_limits<double>::infinity();
        if (k < n) hits[k] = Hit{};
    }
    auto offer = [&](unsigned k, std::uint64_t index, std::uint32_t placement, std::uint32_t local, double t) {
        keep_nearer(tmin, index, placement, local, t, hits[k], tmax[k]);
        return true;
    };
    if (!walk<WalkOrder::NearestFirst>(rays, tmax, nullptr, n, memory, offer, c))
        for (unsigned k = 0; k < n; ++k) hits[k] = nearest(rays[k], tmin, memory, c);
}

void InstanceTracer::blocked(const Ray* rays, unsigned n, double tmin, const double* tmax, const std::int64_t* skip,
                             bool* out, PlacedPolygons& memory, TraceCounts& c) const {
    double limit[kPacketRays] = {};  // every lane's (the walk reads them all)
    for (unsigned k = 0; k < n; ++k) {
        out[k] = false;
        limit[k] = tmax[k];
    }
    // A hit on another polygon within the segment ends that ray's walk.
    auto offer = [&](unsigned k, std::uint64_t, std::uint32_t, std::uint32_t, double t) {
        out[k] = blocks(t, tmin, tmax[k]);
        return !out[k];
    };
    if (!walk<WalkOrder::Any>(rays, limit, skip, n, memory, offer, c))
        for (unsigned k = 0; k < n; ++k) out[k] = blocked(rays[k], tmin, tmax[k], skip[k], memory, c);
}

bool InstanceTracer::blocked(const Ray& ray, double tmin, double tmax, std::int64_t skip, PlacedPolygons& memory,
                             TraceCounts& c) const {
    bool found = false;
    walk<WalkOrder::Any>(ray, tmax, skip, memory, [&](std::uint64_t, std::uint32_t, std::uint32_t, double t) {
        found = blocks(t, tmin, tmax);
        return !found;
    }, c);
    return found;
}

}  // namespace sr::raca
