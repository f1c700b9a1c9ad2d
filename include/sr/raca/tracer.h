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

namespace sr::raca {

enum class Accel { Spheres, Bvh };

/// Work counters (per thread, then summed).
struct TraceCounts {
    std::uint64_t object_sphere_tests = 0;   ///< ray–sphere tests of placed objects
    std::uint64_t polygon_sphere_tests = 0;  ///< ray–sphere tests of polygons
    std::uint64_t box_tests = 0;             ///< ray–box tests (BVH)
    std::uint64_t instance_entries = 0;      ///< rays taken into a placed copy's own coordinates
    std::uint64_t polygon_tests = 0;         ///< exact plane + inside-polygon tests
    void add(const TraceCounts& o) {
        object_sphere_tests += o.object_sphere_tests;
        polygon_sphere_tests += o.polygon_sphere_tests;
        box_tests += o.box_tests;
        instance_entries += o.instance_entries;
        polygon_tests += o.polygon_tests;
    }
};

struct Hit {
    double t = 0;                ///< ray parameter: point = origin + t · direction
    std::int64_t polygon = -1;   ///< -1: nothing hit; else its index among all placed polygons
    std::uint32_t placement = 0; ///< a placed scene's copy holding it
    std::uint32_t local = 0;     ///< and its index in that copy's object
};

struct RaySpace;

class Tracer {
public:
    Tracer(const Scene& scene, Accel accel);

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
    template <class Visit>
    void walk(const RaySpace& rs, double tmin, const double& tmax, Visit&& visit, TraceCounts& c) const;

    const Scene& scene_;
    Accel accel_;
    Bvh bvh_;  ///< over the non-degenerate polygons (Accel::Bvh)
};

}  // namespace sr::raca
