// Stiff cases for both renderers: every output pixel finite and in [0, 1], and an image
// property that says the picture is still right: far from the origin, tiny, nearly
// orthographic and nearly 180° views, the eye in a polygon's plane, a light on a surface or
// inside a closed object, rays parallel to a plane, 1×1 images.
#include <gtest/gtest.h>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;
using sr::raca::Antialias;
using sr::softgra::Shading;

struct Renders {
    sr::Image flat, gouraud, phong, phong_aa, wire;  // softgra
    sr::Image none, corners, adaptive, none_lit;     // raca (none_lit: --no-shadows)
};

/// Every renderer mode on one scene, each image checked for NaN, infinity and range.
Renders render_all(const Mesh& m, const Params& s, int w, int h, dvec3 t = dvec3(0), double k = 1) {
    Renders r;
    r.flat = softgra(m, s, w, h, soft_opts(Shading::Flat), nullptr, t, k);
    r.gouraud = softgra(m, s, w, h, soft_opts(Shading::Gouraud, 3), nullptr, t, k);
    r.phong = softgra(m, s, w, h, soft_opts(Shading::Phong), nullptr, t, k);
    r.phong_aa = softgra(m, s, w, h, soft_opts(Shading::Phong, 3), nullptr, t, k);
    sr::softgra::Options wire = soft_opts(Shading::Flat, 3);
    wire.wireframe = true;
    r.wire = softgra(m, s, w, h, wire, nullptr, t, k);
    r.none = raca(m, s, w, h, raca_opts(Antialias::None), nullptr, t, k);
    r.corners = raca(m, s, w, h, raca_opts(Antialias::Corners), nullptr, t, k);
    r.adaptive = raca(m, s, w, h, raca_opts(Antialias::Adaptive), nullptr, t, k);
    r.none_lit = raca(m, s, w, h, raca_opts(Antialias::None, false), nullptr, t, k);
    for (const sr::Image* img : {&r.flat, &r.gouraud, &r.phong, &r.phong_aa, &r.wire, &r.none, &r.corners, &r.adaptive,
                                 &r.none_lit}) {
        EXPECT_EQ(img->width, w);
        EXPECT_EQ(img->height, h);
        EXPECT_EQ(bad_pixels(*img), 0);
    }
    return r;
}

/// The Phong and raca images at pixel centres against the reference.
void expect_model(const Renders& r, const Mesh& m, const Params& s, double tol, int min_checked) {
    EXPECT_GE(compare_centres(r.phong, m, s, false, tol, "softgra phong", 5).checked, min_checked);
    compare_centres(r.none_lit, m, s, false, tol, "raca --no-shadows", 5);
    compare_centres(r.none, m, s, true, tol, "raca", 5);
}

TEST(Stiff, FarFromTheOriginAndTiny) {
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    const int w = 48, h = 36;
    const Renders base = render_all(m, s, w, h);
    expect_model(base, m, s, 1e-5, w * h / 2);
    for (auto [t, k] : {std::pair{dvec3(1e7, 1e7, 1e7), 1.0}, std::pair{dvec3(-1e7, -1e7, -1e7), 1.0},
                        std::pair{dvec3(1e7, -1e7, 0), 1.0}, std::pair{dvec3(0), 1e-5}, std::pair{dvec3(0), 1e5}}) {
        SCOPED_TRACE("translated by " + num(t.x) + " " + num(t.y) + " " + num(t.z) + ", scaled by " + num(k));
        const Renders r = render_all(m, s, w, h, t, k);
        EXPECT_LE(image_diff(r.flat, base.flat), 1.0 / 255);
        EXPECT_LE(image_diff(r.gouraud, base.gouraud), 1.0 / 255);
        EXPECT_LE(image_diff(r.phong, base.phong), 1.0 / 255);
        EXPECT_LE(image_diff(r.phong_aa, base.phong_aa), 1.0 / 255);
        EXPECT_LE(image_diff(r.wire, base.wire), 1.0 / 255);
        EXPECT_LE(image_diff(r.none, base.none), 1.0 / 255);
        EXPECT_LE(image_diff(r.corners, base.corners), 1.0 / 255);
        EXPECT_LE(image_diff(r.adaptive, base.adaptive), 1.0 / 255);
        EXPECT_LE(image_diff(r.none_lit, base.none_lit), 1.0 / 255);
    }
}

TEST(Stiff, TinySceneFarFromTheOrigin) {
    // Both at once: a scene 1e-5 across at 1e7 from the origin has only ~4500 ulps across
    // it. softgra and raca's visibility and shading stay exact to 1/255; raca's shadow-ray
    // offset (1024 ulps of |P|, about 2e-6 here, a fifth of the scene) moves shadow edges, so
    // with shadows only finiteness and range are asserted (see docs/numerics.md).
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    const int w = 48, h = 36;
    const Renders base = render_all(m, s, w, h);
    const Renders r = render_all(m, s, w, h, {-1e7, 0, 1e7}, 1e-5);
    EXPECT_LE(image_diff(r.flat, base.flat), 1.0 / 255);
    EXPECT_LE(image_diff(r.gouraud, base.gouraud), 1.0 / 255);
    EXPECT_LE(image_diff(r.phong, base.phong), 1.0 / 255);
    EXPECT_LE(image_diff(r.none_lit, base.none_lit), 1.0 / 255);
}

TEST(Stiff, NarrowAndWideFieldsOfView) {
    // fov 0.01°: a square 1e-3 wide 10 units away fills the middle of the image.
    {
        Mesh m;
        m.poly(rgb(255, 200, 100), {{-4e-4, -3e-4, 0}, {4e-4, -3.2e-4, 1e-5}, {4.1e-4, 3e-4, 0}, {-4e-4, 3.1e-4, -1e-5}});
        Params s;
        s.eye = {1e-4, 2e-4, 10};
        s.look = {0, 0, 0};
        s.fov = 0.01;
        s.lights = {{{1, 1, 10}, 0.8}};
        const Renders r = render_all(m, s, 40, 30);
        expect_model(r, m, s, 1e-5, 600);
        EXPECT_EQ(r.phong.at(0, 0), glm::vec3(s.background.value));
        EXPECT_NE(r.phong.at(20, 15), glm::vec3(s.background.value));
    }
    // fov 179.9°: a large floor fills the lower half; the far part of it squeezes toward the
    // horizon. Both renderers agree with the reference.
    {
        Mesh m = checker(6, 20, 0, rgb(220, 220, 220), rgb(70, 90, 160));
        Params s;
        s.eye = {0.5, 1, 0.3};
        s.look = {0.5, 1, -10};
        s.fov = 179.9;
        s.lights = {{{0, 5, 0}, 0.8}};
        const Renders r = render_all(m, s, 40, 30);
        expect_model(r, m, s, 1e-5, 600);
        for (int x = 0; x < 40; ++x) {
            EXPECT_EQ(r.phong.at(x, 0), glm::vec3(s.background.value));
            EXPECT_NE(r.phong.at(x, 29), glm::vec3(s.background.value));
        }
    }
}

TEST(Stiff, EyeExactlyInAPolygonsPlane) {
    // The eye in the floor's plane: the floor is seen exactly edge-on and draws nothing;
    // the cube standing on it is drawn as usual; shadows of the cube fall on nothing seen.
    Mesh m;
    m.rect_y(rgb(200, 200, 200), -5, -5, 5, 5, 0);
    m.append(cube({0, 0.5, -1}, 0.5, rgb(220, 60, 40), rgb(240, 200, 40), rgb(60, 120, 220)));
    Params s;
    s.eye = {0.7, 0, 3};
    s.look = {0, 0.5, -1};
    s.lights = {{{2, 3, 2}, 0.8}};
    const int w = 40, h = 31;
    const Renders r = render_all(m, s, w, h);
    expect_model(r, m, s, 1e-5, 900);
    // The floor appears nowhere: every pixel is background or a cube colour.
    const View v(s, w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Hit hit = trace(m, s.eye, v.dir(x + 0.5, y + 0.5));
            EXPECT_NE(hit.poly, 0);
        }
    // Same with the eye in the plane of a cube face, looking along it.
    Params f = s;
    f.eye = {0.5, 1.7, 2};
    f.look = {0.5, 0.2, -1};
    const Renders r2 = render_all(m, f, w, h);
    expect_model(r2, m, f, 1e-5, 900);
}

/// A floor holding a light, and a square above it (see the two tests below).
Mesh light_on_floor_scene() { return floor_and_square(rgb(100, 200, 255), -0.8, -0.8, 0.8, 0.8); }

Params light_on_floor_view() {
    return {.eye = {0.3, 0.3, 2.5}, .look = {0, 0.6, 0}, .fov = 60,
            .lights = {{{0, 0, 0}, 0.9}},
            .ks = 0.5, .gloss = 3};
}

TEST(Stiff, LightExactlyOnASurface) {
    // A light lying in the floor lights the underside of a square above it fully: the floor
    // holding the light must not shadow it (the shadow segment stops short of the light).
    const Mesh m = light_on_floor_scene();
    const Params s = light_on_floor_view();
    const int w = 40, h = 30;
    sr::raca::Counts c;
    const sr::Image lit = raca(m, s, w, h, raca_opts(Antialias::None), &c);
    EXPECT_EQ(bad_pixels(lit), 0);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRaysBlocked], 0u);
    const Renders r = render_all(m, s, w, h);
    int square_px = 0;
    for_each_stable_centre(m, s, w, h, true, [&](int x, int y, const Hit& hit) {
        if (hit.poly != 1) return;
        ++square_px;
        const dvec3 want = shade(s, hit.point, {0, 1, 0}, m.polys[1].color.value);
        EXPECT_GT(want.b, s.ambient + 0.1);
        EXPECT_LE(max_channel_diff(px(r.none, x, y), want), 1e-5) << "raca square " << x << "," << y;
        EXPECT_LE(max_channel_diff(px(r.phong, x, y), want), 1e-5) << "softgra square " << x << "," << y;
    });
    EXPECT_GT(square_px, 50);
}

// With the light in the floor's plane, L·N is 0 up to rounding of the shaded point: ±1e-17.
// Were it taken as positive, illuminate() would add the full specular term ks·(R·V)^n (R is
// then -L, along the floor): speckles of up to 0.4 instead of ambient. illuminate() treats
// L·N below the rounding of L as zero.
TEST(Stiff, LightExactlyOnASurfaceLeavesThatSurfaceUnlit) {
    const Mesh m = light_on_floor_scene();
    const Params s = light_on_floor_view();
    const int w = 40, h = 30;
    const Renders r = render_all(m, s, w, h);
    int floor_px = 0;
    const dvec3 ambient = s.ambient * m.polys[0].color.value;
    for_each_stable_centre(m, s, w, h, true, [&](int x, int y, const Hit& hit) {
        if (hit.poly != 0) return;
        ++floor_px;
        EXPECT_LE(max_channel_diff(px(r.phong, x, y), ambient), 1e-5) << "softgra floor " << x << "," << y;
        EXPECT_LE(max_channel_diff(px(r.none, x, y), ambient), 1e-5) << "raca floor " << x << "," << y;
        EXPECT_LE(max_channel_diff(px(r.flat, x, y), ambient), 1e-5) << "flat floor " << x << "," << y;
    });
    EXPECT_GT(floor_px, 100);
}

TEST(Stiff, LightInsideAClosedObject) {
    // A light inside a closed cube above a floor: outside, every cube face turns its lit
    // side inward (unlit: ambient only, in both renderers), and in raca the whole floor is in
    // the cube's shadow; softgra casts no shadows, so its floor is lit.
    Mesh m;
    m.rect_y(rgb(200, 200, 200), -4, -4, 4, 4, 0);
    m.append(cube({0, 1.5, 0}, 0.6, rgb(220, 60, 40), rgb(240, 200, 40), rgb(60, 120, 220)));
    Params s;
    s.eye = {2, 3, 6};
    s.look = {0, 0.8, 0};
    s.lights = {{{0.1, 1.45, -0.05}, 0.9}};
    s.shadow = 0.25;
    const int w = 48, h = 36;
    const Renders r = render_all(m, s, w, h);
    expect_model(r, m, s, 1e-5, 1000);
    int floor_px = 0;
    for_each_stable_centre(m, s, w, h, true, [&](int x, int y, const Hit& hit) {
        if (hit.poly < 0) return;
        const dvec3 c = m.polys[hit.poly].color.value;
        if (hit.poly == 0) {
            ++floor_px;
            const dvec3 shadowed = shade(s, hit.point, {0, 1, 0}, c, {s.shadow});
            EXPECT_LE(max_channel_diff(px(r.none, x, y), shadowed), 1e-5) << x << "," << y;
            EXPECT_LE(max_channel_diff(px(r.phong, x, y), shade(s, hit.point, {0, 1, 0}, c)), 1e-5) << x << "," << y;
        } else {
            EXPECT_LE(max_channel_diff(px(r.none, x, y), s.ambient * c), 1e-5) << x << "," << y;
            EXPECT_LE(max_channel_diff(px(r.phong, x, y), s.ambient * c), 1e-5) << x << "," << y;
            EXPECT_LE(max_channel_diff(px(r.flat, x, y), s.ambient * c), 1e-5) << x << "," << y;
        }
    });
    EXPECT_GT(floor_px, 500);
}

TEST(Stiff, RaysParallelToAPlane) {
    // Odd image height: the middle row's rays are exactly horizontal, parallel to a floor
    // below the eye, and never meet it; the rows below do. The floor ends at z = -1e4, so its
    // horizon is just below the middle row.
    Mesh m;
    m.rect_y(rgb(200, 200, 200), -1e4, -1e4, 1e4, 1e4, -0.5);
    Params s;
    s.eye = {0, 0, 0};
    s.look = {0, 0, -1};
    s.lights = {{{0, 5, -3}, 0.8}};
    const int w = 32, h = 25;
    const Renders r = render_all(m, s, w, h);
    expect_model(r, m, s, 1e-5, 300);
    for (int x = 0; x < w; ++x) {
        EXPECT_EQ(r.none.at(x, 12), glm::vec3(0.0f));
        EXPECT_EQ(r.phong.at(x, 12), glm::vec3(0.0f));
        EXPECT_NE(r.none.at(x, 13), glm::vec3(0.0f));
        EXPECT_NE(r.phong.at(x, 13), glm::vec3(0.0f));
    }
    // The same floor passing through the eye, the view straight along it.
    Mesh through;
    through.rect_y(rgb(200, 200, 200), -1e4, -1e4, 1e4, 1e4, 0);
    const Renders r2 = render_all(through, s, w, h);
    for (const sr::Image* img : {&r2.flat, &r2.gouraud, &r2.phong, &r2.none, &r2.corners, &r2.adaptive})
        for (const glm::vec3& p : img->pixels) ASSERT_EQ(p, glm::vec3(0.0f));
}

TEST(Stiff, OneByOneImages) {
    Mesh m;
    m.poly(rgb(200, 150, 100), {{-3, -3, -0.5}, {3, -3, 0.5}, {3, 3, 0.2}, {-3, 3, -0.8}});
    Params s;
    s.eye = {0.2, 0.1, 4};
    s.lights = {{{1, 1, 3}, 0.8}};
    const Renders r = render_all(m, s, 1, 1);
    const View v(s, 1, 1);
    const dvec3 centre = ray_sample(m, s, v, 0.5, 0.5, true);
    EXPECT_LE(max_channel_diff(px(r.phong, 0, 0), centre), 1e-5);
    EXPECT_LE(max_channel_diff(px(r.none, 0, 0), centre), 1e-5);
    dvec3 corners(0.0);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) corners += ray_sample(m, s, v, x, y, true);
    EXPECT_LE(max_channel_diff(px(r.corners, 0, 0), corners / 4.0), 1e-5);
    // An object smaller than the pixel, between the samples: background everywhere.
    Mesh speck;
    speck.rect_z(rgb(255, 255, 255), 0.3, 0.3, 0.31, 0.31, 0);
    const Renders r2 = render_all(speck, s, 1, 1);
    for (const sr::Image* img : {&r2.flat, &r2.gouraud, &r2.phong, &r2.none, &r2.corners, &r2.adaptive})
        EXPECT_EQ(img->at(0, 0), glm::vec3(0.0f));
}

TEST(Stiff, ExtremeGlossAndZeroArea) {
    // gloss 1e5 and 0 in both renderers, and zero-area polygons (collinear, or a repeated
    // point) that must draw nothing.
    Mesh m;
    m.rect_z(rgb(255, 255, 255), -2, -2, 2, 2, 0);
    m.poly(rgb(255, 0, 0), {{-1, -1, 0.5}, {0, 0, 0.5}, {1, 1, 0.5}});             // collinear
    m.poly(rgb(255, 0, 0), {{-1, 1, 0.5}, {1, -1, 0.5}, {1, -1, 0.5}, {-1, 1, 0.5}}); // a segment
    Params s;
    s.lights = {{{0.3, 0.2, 5}, 0.8}};
    for (double gloss : {0.0, 1e5}) {
        s.gloss = gloss;
        const Renders r = render_all(m, s, 40, 30);
        for (const sr::Image* img : {&r.flat, &r.gouraud, &r.phong, &r.none, &r.adaptive})
            for (const glm::vec3& p : img->pixels) ASSERT_EQ(p.r, p.g);  // no red anywhere
        compare_centres(r.none, m, s, true, 1e-4, "raca", 5);
    }
}

}  // namespace

// ---- Scale: 1,000,000 polygons, and an 8000×8000 image ----------------------------------

namespace big {

/// A white floor y = 0 lit from straight above by one light; no specular term. At floor point
/// P the model (docs/illumination.md) gives I = ambient + kd · (L − P)_y / |L − P|.
Params floor_view(dvec3 eye, dvec3 look, double fov) {
    Params s;
    s.eye = eye;
    s.look = look;
    s.fov = fov;
    s.lights = {{{0, 3000, 0}, 1.0}};
    s.ambient = 0.2;
    s.kd = 0.7;
    s.ks = 0;
    return s;
}

/// The model's value where the ray through image point (x, y) meets the floor, or -1 if
/// it does not.
double expected(const Params& s, const View& v, double x, double y) {
    const dvec3 d = v.dir(x, y);
    if (d.y >= 0) return -1;
    const dvec3 p = s.eye + (-s.eye.y / d.y) * d;
    const dvec3 l = s.lights[0].position - p;
    return s.ambient + s.kd * l.y / glm::length(l);
}

/// Pixels whose centre value is further than `tol` from the model (every channel).
int off_model(const sr::Image& img, const Params& s, double tol) {
    const View v(s, img.width, img.height);
    int bad = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const double e = expected(s, v, x + 0.5, y + 0.5);
            const glm::vec3 p = img.at(x, y);
            bad += std::abs(p.r - e) > tol || std::abs(p.g - e) > tol || std::abs(p.b - e) > tol;
        }
    return bad;
}

}  // namespace big

// A 1000 × 1000 floor of unit squares: one row of 1000 squares sharing vertices, placed
// 1000 times — 1,000,000 polygons after flattening. Every pixel must show the floor (a
// crack anywhere between the million squares would show the black background) at the
// model's value; both renderers, each mode that matters at this size.
TEST(Stiff, MillionPolygons) {
    std::string text = "define row\n";
    for (int i = 0; i <= 1000; ++i) {
        text.append("V").append(std::to_string(2 * i + 1)).append(" ").append(std::to_string(i - 500)).append(" 0 0;\n");
        text.append("V").append(std::to_string(2 * i + 2)).append(" ").append(std::to_string(i - 500)).append(" 0 1;\n");
    }
    for (int i = 0; i < 1000; ++i)  // counter-clockwise seen from +y: facing up
        text.append("P white V").append(std::to_string(2 * i + 1)).append(" V").append(std::to_string(2 * i + 2))
            .append(" V").append(std::to_string(2 * i + 4)).append(" V").append(std::to_string(2 * i + 3)).append(";\n");
    text += "defend;\ndefine floor\n";
    for (int k = 0; k < 1000; ++k) text.append("call row translate 0 0 ").append(std::to_string(k - 500)).append(";\n");
    text += "defend;\n";
    const sr::PlacedScene scene = srtest::placed_from_text(text);
    ASSERT_EQ(scene.placed_polygons(), 1000000u);
    // Looking down at 53° from 1000 units: the whole view is floor.
    const Params s = big::floor_view({0, 800, 600}, {0, 0, 0}, 24);
    const sr::UserSettings user = srtest::user_from_text(s.text());
    const int w = 96, h = 72;
    // Tolerance: 8-bit-free float images; flat and Gouraud shade at the square's centre or
    // corners, at most 0.71 units from the pixel's point, where I changes by < 2e-4.
    const double tol = 1e-3;
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        sr::softgra::Counts c;
        const sr::Image img =
            no_fp_exceptions([&] { return sr::softgra::render(scene, user, w, h, soft_opts(sh, 1, 2), &c); });
        EXPECT_EQ(bad_pixels(img), 0);
        EXPECT_EQ(big::off_model(img, s, tol), 0) << "softgra shading " << static_cast<int>(sh);
        EXPECT_GT(c.work[sr::softgra::Count::CulledOutside], 500000u);  // most of the floor is outside this view
    }
    for (Antialias aa : {Antialias::None, Antialias::Corners}) {
        sr::raca::Counts c;
        const sr::Image img = no_fp_exceptions([&] { return sr::raca::render(scene, user, w, h, raca_opts(aa, true, 2), &c); });
        EXPECT_EQ(bad_pixels(img), 0);
        // Corners: the mean of 4 corner values, within tol of the centre's on this smooth floor.
        EXPECT_EQ(big::off_model(img, s, tol), 0) << "raca aa " << static_cast<int>(aa);
        EXPECT_EQ(c.work[sr::raca::Count::ShadowRays], 0u);  // a flat floor alone cannot shadow itself
    }
}

// 8000 × 8000 pixels (64 M; 8001² corner rays): no overflow in any index or count, and the
// image right at its centre, corners and edges.
TEST(Stiff, Image8000By8000) {
    Mesh m;
    m.rect_y(rgb(255, 255, 255), -2000, -2000, 2000, 2000, 0);
    const Params s = big::floor_view({0, 800, 600}, {0, 0, 0}, 24);
    const int n = 8000;
    const View v(s, n, n);
    auto check = [&](const sr::Image& img, const char* what) {
        ASSERT_EQ(img.width, n);
        ASSERT_EQ(img.height, n);
        EXPECT_EQ(bad_pixels(img), 0) << what;
        for (int y : {0, 1, n / 2, n - 2, n - 1})
            for (int x : {0, 1, n / 3, n / 2, n - 2, n - 1})
                EXPECT_NEAR(img.at(x, y).g, big::expected(s, v, x + 0.5, y + 0.5), 1e-4) << what << " " << x << " " << y;
    };
    check(softgra(m, s, n, n, soft_opts(Shading::Phong, 1, 2)), "softgra phong");
    sr::raca::Counts c;
    check(raca(m, s, n, n, raca_opts(Antialias::Corners, true, 2), &c), "raca corners");
    EXPECT_EQ(c.work[sr::raca::Count::PrimaryRays], static_cast<std::uint64_t>(n + 1) * (n + 1));
}
