#pragma once
/// raca's geometric core: the nearest polygon a ray hits, and whether a segment is blocked.
/// Two ways to find candidates, with identical results: the paper's tree of bounding
/// spheres (objects, then their polygons), or a bounding-volume hierarchy over polygons.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/geometry/camera.h"
#include "sr/geometry/scene.h"
#include "sr/raca/bvh.h"
#include "sr/util/counters.h"

namespace sr::raca {

enum class Accel { Spheres, Bvh };

/// Work counters of the tracers (per thread, then summed).
enum class TraceCount {
    ObjectSphereTests,   ///< ray–sphere tests of placed objects
    PolygonSphereTests,  ///< ray–sphere tests of polygons
    BoxTests,            ///< ray–box tests (BVH)
    InstanceEntries,     ///< rays taken into a placed copy's own coordinates
    PolygonTests,        ///< exact plane + inside-polygon tests
    count
};
using TraceCounts = Counters<TraceCount>;
inline constexpr TraceCounts::Keys kTraceKeys = {"raca.tests.object_sphere", "raca.tests.polygon_sphere", "raca.tests.box",
                                                 "raca.tests.instance", "raca.tests.polygon"};
static_assert(every_key_given(kTraceKeys), "a counter without a --stats key");

struct Hit {
    double t = 0;                ///< ray parameter: point = origin + t · direction
    std::int64_t polygon = -1;   ///< -1: nothing hit; else its index among all placed polygons
    std::uint32_t placement = 0; ///< a placed scene's copy holding it
    std::uint32_t local = 0;     ///< and its index in that copy's object
};

struct RaySpace;

class Tracer {
public:
    /// Keeps a reference to `scene`, which must outlive the tracer (a temporary cannot bind).
    /// Builds its hierarchy (Accel::Bvh) on `threads`.
    Tracer(const Scene& scene, Accel accel, int threads = 1);
    Tracer(const Scene&&, Accel, int = 1) = delete;

    /// The nearest hit with t in (tmin, ∞). Ties within numerics::kTie go to the lower
    /// polygon index, the same rule softgra's depth test uses.
    Hit nearest(const Ray& ray, double tmin, TraceCounts& c) const;
    /// Whether any polygon other than `skip` is hit with t in (tmin, tmax).
    bool blocked(const Ray& ray, double tmin, double tmax, std::int64_t skip, TraceCounts& c) const;

    const Scene& scene() const { return scene_; }

private:
    bool hit_polygon(const RaySpace& rs, std::uint32_t index, double tmin, double& t, std::uint64_t& tests) const;
    template <class Visit>
    void walk_spheres(const RaySpace& rs, double tmin, const double& tmax, Visit&& visit, TraceCounts& c) const;
    template <WalkOrder kOrder, class Visit>
    void walk(const RaySpace& rs, double tmin, const double& tmax, Visit&& visit, TraceCounts& c) const;

    const Scene& scene_;
    Accel accel_;
    Bvh bvh_;  ///< over the non-degenerate polygons (Accel::Bvh)
};

}  // namespace sr::raca
