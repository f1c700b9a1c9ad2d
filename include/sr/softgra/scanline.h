#pragma once
/// softgra: the paper's scan-line renderer. Polygons are projected, sorted by their top
/// screen row, and drawn line by line from an active polygon list and the active edges of
/// those polygons; along each span the polygon nearest the eye is kept (paper §3).
#include <cstdint>

#include "sr/file/user_file.h"
#include "sr/geometry/placed_scene.h"
#include "sr/geometry/shading.h"
#include "sr/util/counters.h"
#include "sr/util/image.h"
#include "sr/util/stats.h"

namespace sr::softgra {

enum class Shading { Flat, Gouraud, Phong };

/// How Gouraud intensities and Phong normals vary across a polygon's image.
enum class Interpolation {
    Screen,      ///< linearly on the screen, as the paper does
    Perspective  ///< linearly on the polygon in space (attribute/depth and 1/depth stepped on the screen)
};

struct Options {
    Shading shading = Shading::Gouraud;
    int supersample = 3;     ///< samples per pixel along each axis: 3 (the paper's 3×3), 1..16
    Interpolation interpolation = Interpolation::Screen;  ///< Gouraud and Phong
    bool wireframe = false;  ///< visible edges only, in each polygon's colour
    PixelWindow window;      ///< render only these pixels of the full image (empty: all)
    int threads = 1;         ///< worker threads (at least 1)
    bool progress = false;
};

/// Work counters of a render (per thread, then summed).
enum class Count {
    PolygonsIn,        ///< polygons of the scene (placed)
    CopiesCulled,      ///< placed copies wholly behind the eye or outside the view
    CulledDegenerate,  ///< zero-area polygons, never drawn
    CulledBehind,      ///< wholly behind the near plane (with the copies culled whole)
    CulledOutside,     ///< wholly outside one side of the view (with the copies culled whole)
    Clipped,           ///< crossed the near plane (or the guard band) and were clipped
    Drawn,             ///< entered the sorted polygon list
    SubLines,          ///< sample rows scanned
    Spans,             ///< spans filled
    SamplesTested,     ///< depth comparisons
    SamplesShaded,     ///< per-sample illumination (Phong only)
    count
};
inline constexpr Counters<Count>::Keys kCountKeys = {
    "softgra.polygons.in", "softgra.copies.culled", "polygons.degenerate",  // of the copies in view
    "softgra.polygons.behind_eye", "softgra.polygons.outside_view", "softgra.polygons.clipped",
    "softgra.polygons.drawn", "softgra.sub_lines", "softgra.spans", "softgra.samples.depth_tested",
    "softgra.samples.shaded"};
static_assert(every_key_given(kCountKeys), "a counter without a --stats key");

/// What a render did (for --stats and tests).
struct Counts {
    Counters<Count> work;
    ShadeCounts shade;            ///< all evaluations of the illumination model
    double prepare_seconds = 0;   ///< placing, projection, culling, clipping, vertex shading
    double sort_seconds = 0;      ///< the bands' lists (each band sorts its own by top row as its scan starts)
    double scan_seconds = 0;      ///< the scan lines

    Counts& operator+=(const Counts& o) {  // the per-thread counters; the times are set once
        work += o.work;
        shade += o.shade;
        return *this;
    }
};

/// Renders `scene` as seen with `user`'s camera and lights into a width×height image, or
/// into the pixels of `opt.window` of it: the same values a full render has there. Throws
/// std::invalid_argument for options out of range (no threads, a supersampling of 0).
Image render(const PlacedScene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts = nullptr);

/// Adds the counts to `stats` under `softgra.` keys.
void report(const Counts& c, Stats& stats);

}  // namespace sr::softgra
