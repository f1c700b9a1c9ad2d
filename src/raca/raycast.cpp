#include "sr/raca/raycast.h"

#include <chrono>
#include <stdexcept>

#include "caster.h"
#include "sr/geometry/flatten.h"

namespace sr::raca {

namespace {

using cast::Caster;
using cast::Clock;
using cast::since;

/// The library's boundary: options a command line would have refused.
void check_options(int width, int height, const Options& opt) {
    if (opt.threads < 1) throw std::invalid_argument("raca::render: threads must be at least 1");
    if (width < 1 || height < 1) throw std::invalid_argument("raca::render: the image must have pixels");
    if (opt.depth < 1 || opt.depth > 8) throw std::invalid_argument("raca::render: depth must be 1..8");
    if (opt.samples < 1 || opt.samples > 64) throw std::invalid_argument("raca::render: samples must be 1..64");
    if (!(opt.threshold >= 0 && opt.threshold <= 1)) throw std::invalid_argument("raca::render: threshold must be in [0, 1]");
}

}  // namespace

Image render(const Scene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts, std::vector<int>* depth_map) {
    check_options(width, height, opt);
    const FlatView view(scene, opt.accel, opt.threads);
    Caster<FlatView> caster(view, user, width, height, opt);
    Image img = caster.run(counts, depth_map);
    if (counts) counts->degenerate_polygons = scene.degenerate_polygons;
    return img;
}

Image render(const PlacedScene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts, std::vector<int>* depth_map) {
    check_options(width, height, opt);
    if (opt.accel == Accel::Spheres) {
        // The paper's tree of spheres is over the world-space copy of the scene.
        const Clock::time_point t0 = Clock::now();
        const Scene flat = flatten(scene, opt.smooth ? Crease(user.crease) : Crease());
        const double seconds = since(t0);
        Image img = render(flat, user, width, height, opt, counts, depth_map);
        if (counts) counts->flatten_seconds = seconds;
        return img;
    }
    const Clock::time_point t0 = Clock::now();
    const PlacedView view(scene, Crease(user.crease), opt.threads);
    const double seconds = since(t0);
    Caster<PlacedView> caster(view, user, width, height, opt);
    Image img = caster.run(counts, depth_map);
    if (counts) {
        counts->degenerate_polygons = view.degenerate_polygons(opt.threads);
        counts->build_seconds = seconds;
    }
    return img;
}

void report(const Counts& c, std::uint64_t polygons, Stats& s) {
    s.set("polygons.degenerate", c.degenerate_polygons);
    if (c.flatten_seconds > 0) s.set_seconds("raca.time.flatten", c.flatten_seconds);
    if (c.build_seconds > 0) s.set_seconds("raca.time.build", c.build_seconds);
    c.work.report(kCountKeys, s);
    s.set("raca.rays.shadow_skipped", c.shadow_rays_skipped);
    s.set("raca.lights.unoccludable_objects", c.unoccludable_pairs);
    s.set("raca.scene.convex", c.convex_scene ? 1 : 0);
    c.trace.report(kTraceKeys, s);
    // What culling saved against testing every polygon with every ray.
    const std::uint64_t rays = c.work[Count::PrimaryRays] + c.work[Count::ShadowRays];
    const std::uint64_t brute = rays * polygons, tests = c.trace[TraceCount::PolygonTests];
    s.set("raca.tests.polygon_saved", brute > tests ? brute - tests : 0);
    c.shade.report(kShadeKeys, s);
    // The split of the sampling's thread time: tracing primary rays, tracing shadow rays,
    // shading (the rest of a sample), and the rest of the loops (antialiasing's bookkeeping,
    // the corner grid, waiting for the last row).
    if (c.seconds_per_tick > 0) {
        const double k = c.seconds_per_tick, samples = static_cast<double>(c.times.sample) * k;
        s.set_seconds("raca.time.trace_primary", static_cast<double>(c.times.primary) * k);
        s.set_seconds("raca.time.trace_shadow", static_cast<double>(c.times.shadow) * k);
        s.set_seconds("raca.time.shade",
                      static_cast<double>(c.times.sample - c.times.primary - c.times.shadow) * k);
        s.set_seconds("raca.time.outside_samples", std::max(0.0, c.sampling_thread_seconds - samples));
    }
}

}  // namespace sr::raca
