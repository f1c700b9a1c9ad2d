#pragma once
/// raca: the paper's ray caster (ray tracing of depth 1). Rays go through the pixel
/// corners, (m+1)×(n+1) of them, each shared by the pixels that touch it; a pixel is the
/// mean of its 4 corners, refined adaptively where they differ (paper §5).
#include <cstdint>

#include "sr/geometry/placed_scene.h"
#include "sr/raca/tracer.h"
#include "sr/util/counters.h"
#include "sr/util/stats.h"
#include "sr/util/image.h"
#include "sr/geometry/shading.h"
#include "sr/file/user_file.h"

namespace sr::raca {

enum class Antialias {
    None,      ///< one ray through each pixel centre
    Corners,   ///< the mean of the pixel's 4 corner rays (paper §5)
    Adaptive,  ///< corners, subdivided where they differ (paper §5): the mean of 8 values
    Grid,      ///< the mean of samples×samples rays at stratum centres: the dense reference
    Refine     ///< subdivided as Adaptive, every sample weighted by its area: converges with depth
};

/// The subdivision levels of Antialias::Refine where none are asked for (raca --aa refine):
/// an 8×8 fine grid along edges.
inline constexpr int kRefineDepth = 3;

struct Options {
    Antialias aa = Antialias::Adaptive;
    double threshold = 0.1;  ///< subdivide where two corners differ by more, in any channel (0..1)
    int depth = 1;           ///< subdivision levels (1: the paper's single split into 4)
    int samples = 8;         ///< Grid: rays per pixel along each axis
    bool shadows = true;
    bool smooth = false;     ///< shade with interpolated vertex normals instead of the plane normal
    Accel accel = Accel::Bvh;
    PixelWindow window;      ///< render only these pixels of the full image (empty: all)
    int threads = 1;
    bool progress = false;
    bool timing = false;     ///< time the samples and their traces (--stats' split; costs a few per cent)
};

/// Work counters of the caster (per thread, then summed).
enum class Count {
    PrimaryRays,
    ShadowRays,              ///< cast
    ShadowRaysBlocked,       ///< of those, that found an occluder
    ShadowRaysUnoccludable,  ///< not cast: a convex object nothing else can shadow from that light
    PixelsSubdivided,
    count
};
inline constexpr Counters<Count>::Keys kCountKeys = {"raca.rays.primary", "raca.rays.shadow", "raca.rays.shadow_blocked",
                                                     "raca.rays.shadow_unoccludable", "raca.pixels.subdivided"};
static_assert(every_key_given(kCountKeys), "a counter without a --stats key");

/// Where the sampling's time goes (with Options::timing), in ticks of a cheap counter
/// (the processor's time-stamp counter where there is one): the samples' whole evaluation,
/// their primary rays' traces and their shadow rays' traces.
struct SampleTimes {
    std::uint64_t sample = 0, primary = 0, shadow = 0;
    SampleTimes& operator+=(const SampleTimes& o) {
        sample += o.sample;
        primary += o.primary;
        shadow += o.shadow;
        return *this;
    }
};

/// What a render did (for --stats and tests).
struct Counts {
    Counters<Count> work;
    TraceCounts trace;
    ShadeCounts shade;
    /// Shadow rays not needed: light behind the surface, a convex scene, or an unoccludable pair.
    std::uint64_t shadow_rays_skipped = 0;
    bool convex_scene = false;              ///< the scene is one convex solid: nothing can shadow it
    std::uint64_t unoccludable_pairs = 0;   ///< (light, placed object) pairs with no possible occluder
    std::uint64_t degenerate_polygons = 0;  ///< zero-area polygons of the placed scene (never hit)
    double flatten_seconds = 0;             ///< making the world-space copy of a placed scene (--accel spheres)
    double build_seconds = 0;               ///< building the placed scene's hierarchies (--accel bvh)
    SampleTimes times;                      ///< with Options::timing, summed over the workers
    double seconds_per_tick = 0;            ///< of `times` (0: not timed)
    double sampling_thread_seconds = 0;     ///< the sampling loops' wall time × threads

    Counts& operator+=(const Counts& o) {  // the per-thread counters; the rest is set once
        work += o.work;
        trace += o.trace;
        shade += o.shade;
        times += o.times;
        return *this;
    }
};

/// Renders `scene` into a width×height image, or into the pixels of `opt.window` of it (the
/// same values a full render has there: every ray is placed on the full image's grid).
/// `depth_map`, if given, receives how many levels each pixel was subdivided (0 .. opt.depth).
/// Smooth normals (opt.smooth) are the scene's own: flatten made them, with its crease angle.
Image render(const Scene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts = nullptr, std::vector<int>* depth_map = nullptr);

/// The same for a placed scene, its copies kept as matrices (--accel bvh: InstanceTracer),
/// or, for the paper's tree of spheres, flattened first; smooth normals with `user.crease`.
Image render(const PlacedScene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts = nullptr, std::vector<int>* depth_map = nullptr);

/// Adds the counts to `stats` under `raca.` keys.
void report(const Counts& c, std::uint64_t polygons, Stats& stats);

}  // namespace sr::raca
