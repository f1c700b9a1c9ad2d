// raca against the illumination model and shadow rule (docs/illumination.md) computed here: lit
// polygons, two lights, shadow factors, background, --no-shadows, and the shadow-ray counts.
#include <gtest/gtest.h>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;
using sr::raca::Antialias;

constexpr double kTol = 1e-5;

/// A floor with a square hovering over it, two lights: the shadow scene.
Mesh shadow_scene() { return floor_and_square(rgb(60, 120, 230), -0.6, -0.5, 0.5, 0.6); }

Params shadow_view() {
    return {.eye = {0.5, 5, 6}, .look = {0, 0, 0}, .fov = 50,
            .lights = {{{0.2, 4, -0.1}, 0.6}, {{4, 3, 3}, 0.5, rgb(255, 200, 150)}},
            .ambient = 0.12, .kd = 0.6, .ks = 0.25, .gloss = 12, .shadow = 0.3, .background = rgb(30, 10, 50)};
}

TEST(RacaShading, LitTiltedSquareAtPixelCentres) {
    Mesh m;
    m.poly(rgb(230, 180, 120), {{-1.5, -1, -0.8}, {1.5, -1, 0.4}, {1.5, 1.2, 0.1}, {-1.5, 1.2, -1.1}});
    Params s;
    s.lights = {{{1, 2, 4}, 0.9}};
    s.gloss = 30;
    s.ks = 0.4;
    s.background = rgb(20, 40, 60);
    const sr::Image img = raca(m, s, 64, 48, raca_opts(Antialias::None));
    EXPECT_GT(compare_centres(img, m, s, true, kTol).checked, 1500);
    EXPECT_EQ(img.at(0, 0), glm::vec3(s.background.value));
}

TEST(RacaShading, TwoLightsAndAShadowAtPixelCentres) {
    const Mesh m = shadow_scene();
    const Params s = shadow_view();
    const int w = 64, h = 48;
    const sr::Image img = raca(m, s, w, h, raca_opts(Antialias::None));
    EXPECT_GT(compare_centres(img, m, s, true, kTol).checked, 2000);
    dump("raca_shadow", img);

    // By hand at the floor point under the square's middle: in the first light's shadow only,
    // so I = Ia·C + f·(light 1's terms) + light 2's terms.
    const View v(s, w, h);
    const dvec3 p(-0.05, 0, 0.05);
    ASSERT_TRUE(shadowed(m, p, s.lights[0].position, 0));
    ASSERT_FALSE(shadowed(m, p, s.lights[1].position, 0));
    const dvec2 at = v.project(p);
    const int x = static_cast<int>(at.x), y = static_cast<int>(at.y);
    const Hit hit = trace(m, s.eye, v.dir(x + 0.5, y + 0.5));
    ASSERT_EQ(hit.poly, 0);
    const dvec3 c = m.polys[0].color.value, n(0, 1, 0), eye_dir = glm::normalize(s.eye - hit.point);
    auto terms = [&](const LightDef& l) {
        const dvec3 L = glm::normalize(l.position - hit.point);
        const dvec3 R = 2 * glm::dot(L, n) * n - L;
        return l.intensity * l.color.value *
               (s.kd * c * glm::dot(L, n) + dvec3(s.ks * std::pow(std::max(0.0, glm::dot(R, eye_dir)), s.gloss)));
    };
    const dvec3 by_hand = s.ambient * c + s.shadow * terms(s.lights[0]) + terms(s.lights[1]);
    EXPECT_LE(max_channel_diff(px(img, x, y), by_hand), kTol);
    // And without shadows the same pixel has both lights in full.
    const sr::Image lit = raca(m, s, w, h, raca_opts(Antialias::None, false));
    EXPECT_LE(max_channel_diff(px(lit, x, y), s.ambient * c + terms(s.lights[0]) + terms(s.lights[1])), kTol);
}

TEST(RacaShading, NoShadowsLightsEveryPointFully) {
    const Mesh m = shadow_scene();
    const Params s = shadow_view();
    sr::raca::Counts c;
    const sr::Image img = raca(m, s, 64, 48, raca_opts(Antialias::None, false), &c);
    EXPECT_GT(compare_centres(img, m, s, false, kTol).checked, 2000);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRays], 0u);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRaysBlocked], 0u);
}

TEST(RacaShading, ShadowFactorZeroLeavesOnlyTheOtherLight) {
    const Mesh m = shadow_scene();
    Params s = shadow_view();
    s.shadow = 0;
    const sr::Image img = raca(m, s, 64, 48, raca_opts(Antialias::None));
    EXPECT_GT(compare_centres(img, m, s, true, kTol).checked, 2000);
    // Where only light 1 reaches and it is blocked, the floor is ambient plus light 2's terms.
    Params only2 = s;
    only2.lights = {s.lights[1]};
    const View v(s, 64, 48);
    const dvec2 at = v.project({-0.05, 0, 0.05});
    const int x = static_cast<int>(at.x), y = static_cast<int>(at.y);
    const Hit hit = trace(m, s.eye, v.dir(x + 0.5, y + 0.5));
    EXPECT_LE(max_channel_diff(px(img, x, y), shade(only2, hit.point, {0, 1, 0}, m.polys[0].color.value)), kTol);
}

TEST(RacaShading, EyeInsideAClosedCube) {
    // The eye (and the light) inside the root bounding sphere and inside a closed cube of six
    // separately defined squares: every pixel is a wall, lit from inside (no shadows fall).
    const Mesh m = closed_cube();
    const Params s = inside_closed_cube_view();
    for (auto accel : {sr::raca::Accel::Spheres, sr::raca::Accel::Bvh}) {
        sr::raca::Counts c;
        const sr::Image img = raca(m, s, 64, 48, raca_opts(Antialias::None, true, 1, accel), &c);
        for (const glm::vec3& p : img.pixels) ASSERT_NE(p, glm::vec3(s.background.value));
        EXPECT_GT(compare_centres(img, m, s, true, kTol).checked, 64 * 48 * 9 / 10);
        EXPECT_EQ(c.work[sr::raca::Count::ShadowRaysBlocked], 0u);
        if (accel == sr::raca::Accel::Bvh) dump("raca_inside_cube", img);
    }
}

TEST(RacaStats, ShadowRaysOnlyWhereTheLightCanContribute) {
    // A square facing the eye, one light in front of it and one behind it: each hit point
    // casts one shadow ray (to the front light); the light behind is skipped, never traced.
    // A second square far off to the side, facing the first, makes the scene non-convex
    // (a convex scene seen from outside needs no shadow rays at all: see below).
    Mesh m;
    m.rect_z(rgb(255, 255, 255), -1, -1, 1, 1, 0);
    m.rect_z(rgb(255, 255, 255), 50, 0, 51, 1, -3);
    Params s;
    s.lights = {{{0.5, 0.5, 3}, 0.5}, {{0, 0, -3}, 0.5}};
    const int w = 40, h = 30;
    sr::raca::Counts c;
    const sr::Image img = raca(m, s, w, h, raca_opts(Antialias::None), &c);
    std::uint64_t hits = 0;
    for (const glm::vec3& p : img.pixels) hits += p != glm::vec3(0.0f);
    ASSERT_GT(hits, 100u);
    EXPECT_EQ(c.work[sr::raca::Count::PrimaryRays], std::uint64_t(w) * h);
    EXPECT_EQ(c.shade[sr::ShadeCount::Evaluations], hits);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRays], hits);
    EXPECT_EQ(c.shadow_rays_skipped, hits);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRaysBlocked], 0u);
    // With only the light behind: no shadow ray at all.
    s.lights = {{{0, 0, -3}, 0.5}};
    sr::raca::Counts back;
    raca(m, s, w, h, raca_opts(Antialias::None), &back);
    EXPECT_EQ(back.work[sr::raca::Count::ShadowRays], 0u);
    // --no-shadows: none either.
    s.lights = {{{0.5, 0.5, 3}, 0.5}};
    sr::raca::Counts off;
    raca(m, s, w, h, raca_opts(Antialias::Adaptive, false), &off);
    EXPECT_EQ(off.work[sr::raca::Count::ShadowRays], 0u);
    EXPECT_GT(off.work[sr::raca::Count::PrimaryRays], std::uint64_t(w + 1) * (h + 1) - 1);
}

TEST(RacaStats, ConvexSceneSeenFromOutsideNeedsNoShadowRays) {
    // A closed cube seen from outside cannot shadow itself: no shadow ray, same pixels as
    // with shadows computed. Seen from inside, shadow rays are cast (and find nothing).
    const Mesh m = closed_cube();
    Params s;
    s.eye = {2.5, 2, 4};
    s.lights = {{{3, 4, 2}, 0.7}, {{-4, 1, 3}, 0.4}};
    sr::raca::Counts c;
    const sr::Image img = raca(m, s, 40, 30, raca_opts(Antialias::None), &c);
    EXPECT_TRUE(c.convex_scene);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRays], 0u);
    EXPECT_GT(compare_centres(img, m, s, true, kTol).checked, 300);
    s.eye = {0.2, 0.1, 0.3};
    s.look = {0.5, 0.2, -1};
    s.lights = {{{-0.3, 0.5, 0.2}, 0.8}};
    sr::raca::Counts inside;
    const sr::Image in = raca(m, s, 40, 30, raca_opts(Antialias::None), &inside);
    EXPECT_GT(inside.work[sr::raca::Count::ShadowRays], 1000u);
    EXPECT_EQ(inside.work[sr::raca::Count::ShadowRaysBlocked], 0u);
    EXPECT_GT(compare_centres(in, m, s, true, kTol).checked, 1000);
}

TEST(RacaStats, CommandLineStatsReportShadowRays) {
    const Mesh m = shadow_scene();
    const Params s = shadow_view();
    srtest::TempDir dir;
    const std::string obj = dir.write("s.obj", m.text()), user = dir.write("u.txt", s.text() + "size 32 24\n");
    const srtest::RunResult off =
        srtest::run_program("raca", obj + " " + user + " -o " + dir.file("a.png") + " --no-shadows --stats --quiet");
    ASSERT_EQ(off.status, 0) << off.err;
    EXPECT_NE(off.out.find("raca.rays.shadow: 0\n"), std::string::npos) << off.out;
    const srtest::RunResult on =
        srtest::run_program("raca", obj + " " + user + " -o " + dir.file("b.png") + " --aa none --stats --quiet --threads 1");
    ASSERT_EQ(on.status, 0) << on.err;
    EXPECT_NE(on.out.find("raca.rays.primary: 768\n"), std::string::npos) << on.out;
    EXPECT_EQ(on.out.find("raca.rays.shadow: 0\n"), std::string::npos) << on.out;
    // The split of the sampling's time: every part there, none negative, and together no
    // more than the render's thread time (one thread here, a little for the clock reads).
    auto seconds = [&](const std::string& key) {
        const std::size_t at = on.out.find(key + ": ");
        EXPECT_NE(at, std::string::npos) << key << "\n" << on.out;
        return at == std::string::npos ? -1.0 : std::stod(on.out.substr(at + key.size() + 2));
    };
    const double primary = seconds("raca.time.trace_primary"), shadow = seconds("raca.time.trace_shadow");
    const double shade = seconds("raca.time.shade"), rest = seconds("raca.time.outside_samples");
    EXPECT_GT(primary, 0);
    EXPECT_GT(shadow, 0);
    EXPECT_GE(shade, 0);
    EXPECT_GE(rest, 0);
    EXPECT_LE(primary + shadow + shade + rest, seconds("time.render") * 1.05 + 1e-3);
    sr::raca::Counts untimed;  // the library times only when asked
    raca(m, s, 32, 24, raca_opts(Antialias::None), &untimed);
    EXPECT_EQ(untimed.seconds_per_tick, 0.0);
}

}  // namespace
