#pragma once
/// softgra: the paper's scan-line renderer. Polygons are projected, sorted by their top
/// screen row, and drawn line by line from an active polygon list and the active edges of
/// those polygons; along each span the polygon nearest the eye is kept (paper §3).
#include <cstdint>

#include "sr/file/user_file.h"
#include "sr/geometry/placed_scene.h"
#include "sr/geometry/shading.h"
#include "sr/util/image.h"
#include "sr/util/stats.h"

namespace sr::softgra {

enum class Shading { Flat, Gouraud, Phong };

struct Options {
    Shading shading = Shading::Gouraud;
    int supersample = 3;     ///< samples per pixel along each axis: 3 (the paper's 3×3), 1..16
    bool wireframe = false;  ///< visible edges only, in each polygon's colour
    PixelWindow window;      ///< render only these pixels of the full image (empty: all)
    int threads = 1;         ///< worker threads (at least 1)
    bool progress = false;
};

/// What a render did (for --stats and tests).
struct Counts {
    std::uint64_t polygons_in = 0;        ///< polygons of the scene (placed)
    std::uint64_t copies_culled = 0;      ///< placed copies wholly behind the eye or outside the view
    std::uint64_t culled_degenerate = 0;  ///< zero-area polygons, never drawn
    std::uint64_t culled_behind = 0;      ///< wholly behind the near plane (with the copies culled whole)
    std::uint64_t culled_outside = 0;     ///< wholly outside one side of the view (with the copies culled whole)
    std::uint64_t clipped = 0;            ///< crossed the near plane (or the guard band) and were clipped
    std::uint64_t drawn = 0;              ///< entered the sorted polygon list
    std::uint64_t sub_lines = 0;          ///< sample rows scanned
    std::uint64_t spans = 0;              ///< spans filled
    std::uint64_t samples_tested = 0;     ///< depth comparisons
    std::uint64_t samples_shaded = 0;     ///< per-sample illumination (Phong only)
    ShadeCounts shade;                    ///< all evaluations of the illumination model
    double prepare_seconds = 0;           ///< placing, projection, culling, clipping, vertex shading
    double sort_seconds = 0;              ///< sorting by top row, and the bands' lists
    double scan_seconds = 0;              ///< the scan lines
};

/// Renders `scene` as seen with `user`'s camera and lights into a width×height image, or
/// into the pixels of `opt.window` of it: the same values a full render has there. Throws
/// std::invalid_argument for options out of range (no threads, a supersampling of 0).
Image render(const PlacedScene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts = nullptr);

/// Adds the counts to `stats` under `softgra.` keys.
void report(const Counts& c, Stats& stats);

}  // namespace sr::softgra
