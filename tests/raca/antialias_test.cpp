// raca's antialiasing (paper §5, docs/cli.md): none = pixel centre, corners = mean of the 4
// corner rays, adaptive = subdivided where the corners differ by more than the threshold,
// refine = subdivided as adaptive, each sub-square weighted by its area.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace {

using namespace ref;
using sr::raca::Antialias;

/// The reference's adaptive value of the square with top-left fine-grid corner (x0, y0) and
/// side `side` (image units), `levels` subdivisions left: the mean of its corners where they
/// agree within `threshold`, else the mean of the 4 corners and the 4 quarters' values (with
/// `area`, --aa refine: the mean of the 4 quarters' values alone).
/// `ok` turns false if a sample it needs lies on an edge; `deepest` gets the level reached.
struct Adaptive {
    const Mesh& m;
    const Params& s;
    const View& v;
    double threshold;
    bool shadows;
    bool ok = true;
    bool area = false;

    dvec3 sample(double x, double y) {
        ok = ok && stable(m, s, v, x, y, shadows, 1e-3);
        return ray_sample(m, s, v, x, y, shadows);
    }
    static double spread(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& d) {
        const dvec3 hi = glm::max(glm::max(a, b), glm::max(c, d)), lo = glm::min(glm::min(a, b), glm::min(c, d));
        return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    }
    dvec3 value(double x0, double y0, double side, dvec3 c00, dvec3 c10, dvec3 c01, dvec3 c11, int levels, int level,
                int& deepest) {
        const double sp = spread(c00, c10, c01, c11);
        if (levels == 0 || sp <= threshold) {
            if (levels > 0 && std::abs(sp - threshold) < 1e-3) ok = false;  // too close to call
            return (c00 + c10 + c01 + c11) / 4.0;
        }
        if (std::abs(sp - threshold) < 1e-3) ok = false;
        deepest = std::max(deepest, level + 1);
        const double h = side / 2;
        const dvec3 top = sample(x0 + h, y0), bottom = sample(x0 + h, y0 + side);
        const dvec3 left = sample(x0, y0 + h), right = sample(x0 + side, y0 + h), mid = sample(x0 + h, y0 + h);
        const dvec3 s00 = value(x0, y0, h, c00, top, left, mid, levels - 1, level + 1, deepest);
        const dvec3 s10 = value(x0 + h, y0, h, top, c10, mid, right, levels - 1, level + 1, deepest);
        const dvec3 s01 = value(x0, y0 + h, h, left, mid, c01, bottom, levels - 1, level + 1, deepest);
        const dvec3 s11 = value(x0 + h, y0 + h, h, mid, right, bottom, c11, levels - 1, level + 1, deepest);
        if (area) return (s00 + s10 + s01 + s11) / 4.0;
        return (c00 + c10 + c01 + c11 + s00 + s10 + s01 + s11) / 8.0;
    }
    dvec3 pixel(int x, int y, int levels, int& deepest) {
        deepest = 0;
        return value(x, y, 1.0, sample(x, y), sample(x + 1, y), sample(x, y + 1), sample(x + 1, y + 1), levels, 0,
                     deepest);
    }
};

/// Two squares, one lit, over a background: edges of every slope, smooth shading inside.
Mesh aa_scene() {
    Mesh m;
    m.poly(rgb(240, 200, 120), {{-1.3, -0.9, -0.085}, {1.1, -1.2, 0.17}, {0.9, 1.0, 0.04}, {-1.0, 0.8, -0.14}});
    m.poly(rgb(60, 140, 230), {{-0.2, -0.3, 0.6}, {0.7, -0.1, 0.6}, {0.5, 0.7, 0.5}});
    return m;
}

Params aa_view() {
    return {.eye = {0.1, 0.2, 4}, .look = {0, 0, 0},
            .lights = {{{2, 2, 4}, 0.7}},
            .ks = 0.1, .gloss = 4, .background = rgb(10, 20, 30)};
}

TEST(RacaAntialias, CornersIsTheMeanOfTheFourCornerRays) {
    const Mesh m = aa_scene();
    const Params s = aa_view();
    const int w = 40, h = 30;
    const View v(s, w, h);
    sr::raca::Counts c;
    const sr::Image img = raca(m, s, w, h, raca_opts(Antialias::Corners), &c);
    EXPECT_EQ(c.work[sr::raca::Count::PrimaryRays], std::uint64_t(w + 1) * (h + 1));  // each corner traced once
    int n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool ok = true;
            dvec3 sum(0.0);
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    ok = ok && stable(m, s, v, x + dx, y + dy, true, 1e-3);
                    sum += ray_sample(m, s, v, x + dx, y + dy, true);
                }
            if (!ok) continue;
            ++n;
            EXPECT_LE(max_channel_diff(px(img, x, y), sum / 4.0), 1e-5) << x << "," << y;
        }
    EXPECT_GT(n, w * h * 9 / 10);
}

TEST(RacaAntialias, NoneIsThePixelCentre) {
    const Mesh m = aa_scene();
    const Params s = aa_view();
    const int w = 40, h = 30;
    sr::raca::Counts c;
    const sr::Image img = raca(m, s, w, h, raca_opts(Antialias::None), &c);
    EXPECT_EQ(c.work[sr::raca::Count::PrimaryRays], std::uint64_t(w) * h);
    EXPECT_EQ(c.work[sr::raca::Count::PixelsSubdivided], 0u);
    EXPECT_GT(compare_centres(img, m, s, true, 1e-5).checked, w * h * 9 / 10);
}

TEST(RacaAntialias, AdaptiveAndRefineMatchTheReferenceSubdivisionAtDepthsOneToThree) {
    const Mesh m = aa_scene();
    const Params s = aa_view();
    const int w = 40, h = 30;
    const View v(s, w, h);
    for (Antialias aa : {Antialias::Adaptive, Antialias::Refine})
    for (int depth : {1, 2, 3}) {
        SCOPED_TRACE(aa == Antialias::Refine ? "refine" : "adaptive");
        sr::raca::Options o = raca_opts(aa);
        o.depth = depth;
        o.threshold = 0.1;
        sr::raca::Counts c;
        std::vector<int> map;
        const sr::Image img = raca(m, s, w, h, o, &c, dvec3(0), 1, &map);
        Adaptive ref{m, s, v, 0.1, true};
        ref.area = aa == Antialias::Refine;
        int n = 0, subdivided = 0, deepest_seen = 0;
        bool all_ok = true;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                ref.ok = true;
                int deepest = 0;
                const dvec3 want = ref.pixel(x, y, depth, deepest);
                all_ok = all_ok && ref.ok;
                subdivided += deepest > 0;
                deepest_seen = std::max(deepest_seen, deepest);
                if (!ref.ok) continue;
                ++n;
                EXPECT_LE(max_channel_diff(px(img, x, y), want), 1e-5) << "depth " << depth << " pixel " << x << "," << y;
                EXPECT_EQ(map[static_cast<std::size_t>(y) * w + x], deepest) << x << "," << y;
            }
        EXPECT_GT(n, w * h * 9 / 10);
        EXPECT_EQ(deepest_seen, depth);
        if (all_ok) {
            EXPECT_EQ(c.work[sr::raca::Count::PixelsSubdivided], static_cast<std::uint64_t>(subdivided));
        }
        EXPECT_GT(subdivided, 20);
        EXPECT_LT(subdivided, w * h / 3);  // only along edges
        if (depth == 2) dump(aa == Antialias::Refine ? "raca_refine_2" : "raca_adaptive_2", img);
    }
}

TEST(RacaAntialias, AdaptiveEdgePixelIsTheMeanOfEightValues) {
    // A vertical edge at x = 10.3 (pixel units) between background and an unlit colour C.
    // Pixel column 10: corners bg | C; its centre-row and column midpoints (x = 10.5) are C,
    // its left midpoint bg. Quarters: left ones (bg, C, bg, C)/4, right ones C. Mean of the
    // 4 corners and 4 quarters: (3·bg + 5·C) / 8. With depth 2 the left quarters split again.
    Params s;
    s.eye = {0, 0, 5};
    s.look = {0, 0, 0};
    s.ambient = 0.8;
    s.kd = 0;
    s.ks = 0;
    s.background = rgb(20, 40, 200);
    const int w = 24, h = 16;
    const View v(s, w, h);
    const dvec3 d = v.dir(10.3, 0);
    const double x0 = s.eye.x + (-s.eye.z / d.z) * d.x;
    Mesh m;
    m.rect_z(rgb(255, 200, 0), x0, -10, 10, 10, 0);
    const dvec3 C = 0.8 * m.polys[0].color.value, bg = s.background.value;
    sr::raca::Options o = raca_opts(Antialias::Adaptive);
    sr::raca::Counts c;
    const sr::Image img = raca(m, s, w, h, o, &c);
    for (int y = 0; y < h; ++y) {
        EXPECT_LE(max_channel_diff(px(img, 10, y), (3.0 * bg + 5.0 * C) / 8.0), 1e-6) << y;
        EXPECT_LE(max_channel_diff(px(img, 9, y), bg), 1e-6);
        EXPECT_LE(max_channel_diff(px(img, 11, y), C), 1e-6);
    }
    EXPECT_EQ(c.work[sr::raca::Count::PixelsSubdivided], std::uint64_t(h));
    // Corners only: (bg + C) / 2.
    const sr::Image corners = raca(m, s, w, h, raca_opts(Antialias::Corners));
    EXPECT_LE(max_channel_diff(px(corners, 10, 5), (bg + C) / 2.0), 1e-6);
    // Depth 2: the fine grid at x = 10, 10.25, 10.5, 10.75, 11 is bg, bg, C, C, C. Each left
    // quarter (corners bg C bg C) splits again: its left sub-squares are bg, its right ones
    // (bg + C) / 2, so it is (4·bg + 2·C + 2·bg + (bg + C)) / 8 = (5·bg + 3·C) / 8 = q;
    // the pixel is (2·bg + 2·C + 2·q + 2·C) / 8.
    o.depth = 2;
    const sr::Image deep = raca(m, s, w, h, o);
    Adaptive ref{m, s, v, 0.1, false};
    int deepest = 0;
    const dvec3 want = ref.pixel(10, 5, 2, deepest);
    EXPECT_TRUE(ref.ok);
    EXPECT_EQ(deepest, 2);
    const dvec3 q = (5.0 * bg + 3.0 * C) / 8.0;
    const dvec3 by_hand = (2.0 * bg + 4.0 * C + 2.0 * q) / 8.0;
    EXPECT_LE(max_channel_diff(want, by_hand), 1e-12);
    EXPECT_LE(max_channel_diff(px(deep, 10, 5), by_hand), 1e-6);
}

/// An unlit scene where the image is a half-plane of colour C (to the right of the line
/// through image point (x0, 0) with slope dx/dy = `slope`) over the background: each pixel's
/// area average is known exactly.
struct HalfPlane {
    Params s;
    Mesh m;
    dvec3 C, bg;
    double x0, slope;
    int w, h;
    HalfPlane(double x0_, double slope_, int w_, int h_) : x0(x0_), slope(slope_), w(w_), h(h_) {
        s.eye = {0, 0, 5};
        s.ambient = 0.8;  // I = Ia·C: no light terms
        s.kd = 0;
        s.ks = 0;
        s.background = rgb(20, 40, 200);
        const View v(s, w, h);
        // The image plane maps onto z = 0 affinely (it is parallel to it), so a quad there
        // through the images of four points of the image plane is that quad in the image.
        auto on_plane = [&](dvec2 p) {
            const dvec3 d = v.dir(p.x, p.y);
            return s.eye + (-s.eye.z / d.z) * d;
        };
        const dvec2 o(x0, 0), along(slope, 1), across(1, -slope);
        m.poly(rgb(255, 200, 0), {on_plane(o - 100.0 * along), on_plane(o + 100.0 * along),
                                  on_plane(o + 100.0 * along + 100.0 * across), on_plane(o - 100.0 * along + 100.0 * across)});
        C = s.ambient * m.polys[0].color.value;
        bg = s.background.value;
    }
    /// The share of pixel (x, y) the half-plane covers: the unit square clipped by it (Sutherland–Hodgman), by the shoelace formula.
    double coverage(int x, int y) const {
        auto inside = [&](dvec2 p) { return (p.x - x0) - slope * p.y; };  // > 0: colour C
        const dvec2 sq[4] = {{x, y}, {x + 1.0, y}, {x + 1.0, y + 1.0}, {x, y + 1.0}};
        std::vector<dvec2> kept;
        for (int i = 0; i < 4; ++i) {
            const dvec2 a = sq[i], b = sq[(i + 1) % 4];
            const double fa = inside(a), fb = inside(b);
            if (fa > 0) kept.push_back(a);
            if ((fa > 0) != (fb > 0)) kept.push_back(a + (fa / (fa - fb)) * (b - a));
        }
        double twice = 0;
        for (std::size_t i = 0; i < kept.size(); ++i) {
            const dvec2 a = kept[i], b = kept[(i + 1) % kept.size()];
            twice += a.x * b.y - a.y * b.x;
        }
        return std::abs(twice) / 2;
    }
    dvec3 area_value(int x, int y) const {
        const double c = coverage(x, y);
        return c * C + (1 - c) * bg;
    }
    double contrast() const { return max_channel_diff(C, bg); }
    /// The largest channel error of an image against the area values, over every pixel.
    double worst(const sr::Image& img) const {
        double e = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) e = std::max(e, max_channel_diff(px(img, x, y), area_value(x, y)));
        return e;
    }
};

TEST(RacaAntialias, RefineEdgePixelIsTheMeanOfItsQuartersNotOfEightValues) {
    // The vertical edge of AdaptiveEdgePixelIsTheMeanOfEightValues, at x = 10.3: pixel 10's
    // corners are bg | C, its quarters' corners bg C bg C (left) and C (right). Depth 1:
    // (2·(bg + C)/2 + 2·C) / 4 = (bg + 3·C) / 4, where the mean of 8 is (3·bg + 5·C) / 8.
    // Depth 2: the left quarters split again into bg and (bg + C)/2, so they are (3·bg + C)/4
    // and the pixel (2·(3·bg + C)/4 + 2·C) / 4 = (3·bg + 5·C) / 8. The area value is 0.3·bg + 0.7·C.
    const HalfPlane e(10.3, 0, 24, 16);
    sr::raca::Options o = raca_opts(Antialias::Refine, false);
    for (int depth : {1, 2}) {
        o.depth = depth;
        sr::raca::Counts c;
        const sr::Image img = raca(e.m, e.s, e.w, e.h, o, &c);
        const dvec3 by_hand = depth == 1 ? (e.bg + 3.0 * e.C) / 4.0 : (3.0 * e.bg + 5.0 * e.C) / 8.0;
        for (int y = 0; y < e.h; ++y) {
            EXPECT_LE(max_channel_diff(px(img, 10, y), by_hand), 1e-6) << "depth " << depth << " row " << y;
            EXPECT_LE(max_channel_diff(px(img, 9, y), e.bg), 1e-6);
            EXPECT_LE(max_channel_diff(px(img, 11, y), e.C), 1e-6);
        }
        EXPECT_EQ(c.work[sr::raca::Count::PixelsSubdivided], std::uint64_t(e.h));
    }
}

TEST(RacaAntialias, RefineConvergesToTheAreaAverageAndAdaptiveDoesNot) {
    // A slanted edge (chosen so that no fine-grid point up to depth 6 lies within 1e-5 pixel
    // of it). At depth d: a fine cell the edge crosses has corners on both sides of it (the
    // cell is convex), so every square above it was split too; its value, the mean of its
    // corners, is off its area share by at most half the contrast times its area 4^-d; a line
    // crosses at most 2·2^d cells of a pixel's 2^d × 2^d grid, and cells it does not cross
    // are exact. So every pixel is within 2^-d of the contrast of its area value: first order.
    const HalfPlane e(6.3137, 0.5773, 24, 16);
    const double contrast = e.contrast(), tol = 1e-6;  // tol: float pixels
    sr::raca::Options o = raca_opts(Antialias::Refine, false);
    double previous = contrast;
    for (int depth = 1; depth <= 6; ++depth) {
        o.depth = depth;
        const double err = e.worst(raca(e.m, e.s, e.w, e.h, o));
        EXPECT_LE(err, std::ldexp(contrast, -depth) + tol) << "depth " << depth;
        EXPECT_LT(err, previous) << "depth " << depth;  // and it keeps falling
        previous = err;
    }
    // The paper's mean of 8 keeps half of each split square's weight on its corners: as the
    // depth grows it tends to a filter wider than the pixel, not to the area average.
    o.aa = Antialias::Adaptive;
    o.depth = 1;
    const double adaptive1 = e.worst(raca(e.m, e.s, e.w, e.h, o));
    o.depth = 6;
    const double adaptive6 = e.worst(raca(e.m, e.s, e.w, e.h, o));
    EXPECT_GT(adaptive6, 0.5 * adaptive1);
    EXPECT_GT(adaptive6, 4 * std::ldexp(contrast, -6));
}

TEST(RacaAntialias, RefineWithNothingToSplitIsCornersBitForBit) {
    // Threshold 1: no two channel values in [0, 1] differ by more, so no square is split at
    // any depth, and every pixel is the mean of its 4 corners as --aa corners computes it.
    const Mesh m = aa_scene();
    const Params s = aa_view();
    const int w = 40, h = 30;
    sr::raca::Counts cc;
    const sr::Image corners = raca(m, s, w, h, raca_opts(Antialias::Corners), &cc);
    for (int depth : {1, 4, 8}) {
        sr::raca::Options o = raca_opts(Antialias::Refine);
        o.depth = depth;
        o.threshold = 1;
        sr::raca::Counts c;
        const sr::Image img = raca(m, s, w, h, o, &c);
        EXPECT_TRUE(identical(img, corners)) << "depth " << depth;
        EXPECT_EQ(c.work[sr::raca::Count::PixelsSubdivided], 0u);
        EXPECT_EQ(c.work[sr::raca::Count::PrimaryRays], cc.work[sr::raca::Count::PrimaryRays]);
    }
    // And at the default threshold the same scene is split along its edges (so the test above
    // is not empty: the scene has edges to refine).
    sr::raca::Counts c;
    raca(m, s, w, h, raca_opts(Antialias::Refine), &c);
    EXPECT_GT(c.work[sr::raca::Count::PixelsSubdivided], 20u);
}

TEST(RacaAntialias, UniformImageIsNeverSubdivided) {
    // A square filling the view, ambient only: all corners equal, nothing to refine.
    Mesh m;
    m.rect_z(rgb(100, 150, 200), -10, -10, 10, 10, 0);
    Params s;
    s.ambient = 0.7;
    s.kd = 0;
    s.ks = 0;
    for (int depth : {1, 3}) {
        sr::raca::Options o = raca_opts(Antialias::Adaptive);
        o.depth = depth;
        sr::raca::Counts c;
        const sr::Image img = raca(m, s, 33, 21, o, &c);
        EXPECT_EQ(c.work[sr::raca::Count::PixelsSubdivided], 0u);
        EXPECT_EQ(c.work[sr::raca::Count::PrimaryRays], 34u * 22u);
        for (const glm::vec3& p : img.pixels) ASSERT_EQ(p, glm::vec3(0.7 * m.polys[0].color.value));
    }
    // A lit square: corners differ, but by less than the threshold.
    s.lights = {{{1, 1, 6}, 0.3}};
    s.kd = 0.5;
    sr::raca::Counts c;
    raca(m, s, 33, 21, raca_opts(Antialias::Adaptive), &c);
    EXPECT_EQ(c.work[sr::raca::Count::PixelsSubdivided], 0u);
}

}  // namespace

TEST(RacaOptions, TheLibraryRefusesWhatTheCommandLineWould) {
    // A library caller gets the checks the command line makes, not an index past the
    // per-worker state (threads 0) or a subdivision that never ends.
    const sr::PlacedScene scene = srtest::placed_from_text(cube_on_checker().text(dvec3(0), 1));
    const sr::UserSettings user = srtest::user_from_text(cube_on_checker_view().text(dvec3(0), 1));
    auto with = [](auto change) {
        sr::raca::Options o;
        change(o);
        return o;
    };
    for (const sr::raca::Options& o : {with([](sr::raca::Options& o) { o.threads = 0; }),
                                       with([](sr::raca::Options& o) { o.depth = 0; }),
                                       with([](sr::raca::Options& o) { o.depth = 9; }),
                                       with([](sr::raca::Options& o) { o.samples = 0; }),
                                       with([](sr::raca::Options& o) { o.threshold = std::nan(""); })})
        EXPECT_THROW(sr::raca::render(scene, user, 8, 6, o), std::invalid_argument);
    EXPECT_THROW(sr::raca::render(scene, user, 0, 6, sr::raca::Options{}), std::invalid_argument);
    EXPECT_NO_THROW(sr::raca::render(scene, user, 8, 6, sr::raca::Options{}));
}
