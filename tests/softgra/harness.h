#pragma once
/// Rendering a reference scene (ref::Mesh + ref::Params) with either renderer, in process,
/// through the same parser and flattening the programs use; and a few shared test scenes.
#include <cstdint>

#include <gtest/gtest.h>

#include "reference.h"
#include "sr/util/fp_flags.h"
#include "sr/raca/raycast.h"
#include "sr/softgra/scanline.h"
#include "test_support.h"

namespace ref {

/// Runs a render and fails the test if it made a NaN or an infinity anywhere (not only in
/// its output): floating-point exception flags, on every thread (sr/util/fp_flags.h).
template <class Fn>
sr::Image no_fp_exceptions(Fn&& render) {
    sr::Image img;
    const int fp = sr::watch_fp([&] { img = render(); });
    if (fp != 0)
        ADD_FAILURE() << "floating-point exceptions raised:" << ((fp & FE_INVALID) ? " invalid (NaN)" : "")
                      << ((fp & FE_DIVBYZERO) ? " divide-by-zero" : "") << ((fp & FE_OVERFLOW) ? " overflow" : "");
    return img;
}

/// softgra on mesh `m` seen with `s`; both mapped p -> p·scale + t first.
inline sr::Image softgra(const Mesh& m, const Params& s, int w, int h, sr::softgra::Options o,
                         sr::softgra::Counts* counts = nullptr, dvec3 t = dvec3(0), double scale = 1) {
    const sr::PlacedScene scene = srtest::placed_from_text(m.text(t, scale));
    const sr::UserSettings user = srtest::user_from_text(s.text(t, scale));
    return no_fp_exceptions([&] { return sr::softgra::render(scene, user, w, h, o, counts); });
}

inline sr::softgra::Options soft_opts(sr::softgra::Shading sh, int supersample = 1, int threads = 1) {
    sr::softgra::Options o;
    o.shading = sh;
    o.supersample = supersample;
    o.threads = threads;
    return o;
}

/// raca on mesh `m` seen with `s`; both mapped p -> p·scale + t first.
inline sr::Image raca(const Mesh& m, const Params& s, int w, int h, sr::raca::Options o,
                      sr::raca::Counts* counts = nullptr, dvec3 t = dvec3(0), double scale = 1,
                      std::vector<int>* depth_map = nullptr) {
    const sr::Scene scene = srtest::scene_from_text(m.text(t, scale));
    const sr::UserSettings user = srtest::user_from_text(s.text(t, scale));
    return no_fp_exceptions([&] { return sr::raca::render(scene, user, w, h, o, counts, depth_map); });
}

inline sr::raca::Options raca_opts(sr::raca::Antialias aa, bool shadows = true, int threads = 1,
                                   sr::raca::Accel accel = sr::raca::Accel::Bvh) {
    sr::raca::Options o;
    o.aa = aa;
    o.shadows = shadows;
    o.threads = threads;
    o.accel = accel;
    return o;
}

/// A cube [-h, h]^3 about `c` made of 6 separately defined squares (no shared vertices),
/// faces outward, one colour per axis.
inline Mesh cube(dvec3 c, double h, const Color& cx, const Color& cy, const Color& cz) {
    Mesh m;
    const double x0 = c.x - h, x1 = c.x + h, y0 = c.y - h, y1 = c.y + h, z0 = c.z - h, z1 = c.z + h;
    m.poly(cz, {{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}});  // +z
    m.poly(cz, {{x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}});  // -z
    m.poly(cx, {{x1, y0, z1}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}});  // +x
    m.poly(cx, {{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}});  // -x
    m.poly(cy, {{x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {x0, y1, z0}});  // +y
    m.poly(cy, {{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}});  // -y
    return m;
}

/// An n×n checkerboard of separately defined squares of side `side` in the plane y = y0,
/// centred on the origin, facing +y.
inline Mesh checker(int n, double side, double y0, const Color& a, const Color& b) {
    Mesh m;
    const double o = -0.5 * n * side;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k)
            m.rect_y((i + k) % 2 ? b : a, o + i * side, o + k * side, o + (i + 1) * side, o + (k + 1) * side, y0);
    return m;
}

/// A cube standing on a checkerboard, lit by two lights: the scene most tests reuse.
inline Mesh cube_on_checker() {
    Mesh m = checker(8, 0.75, 0.0, rgb(230, 230, 230), rgb(60, 90, 160));
    m.append(cube({0.2, 0.7, -0.3}, 0.7, rgb(220, 60, 40), rgb(240, 200, 40), rgb(200, 120, 40)));
    return m;
}

inline Params cube_on_checker_view() {
    Params s;
    s.eye = {1.5, 3.5, 6.0};
    s.look = {0, 0.4, 0};
    s.fov = 45;
    s.lights = {{{4, 6, 5}, 0.7, rgb(255, 255, 255)}, {{-5, 4, 2}, 0.4, rgb(255, 220, 180)}};
    s.ambient = 0.15;
    s.kd = 0.65;
    s.ks = 0.3;
    s.gloss = 20;
    s.shadow = 0.4;
    s.background = rgb(10, 20, 40);
    return s;
}

/// A small deterministic pseudo-random number in [0, 1).
struct Lcg {
    std::uint64_t state;
    explicit Lcg(std::uint64_t seed) : state(seed) {}
    double next() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
    }
};

}  // namespace ref
