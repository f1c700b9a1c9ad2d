// softgra where numbers are easy to get wrong beyond coverage (coverage_test.cpp): the eye
// plane, large and small coordinates, extreme gloss, concave and coplanar polygons, tiny
// images, threads, wireframe, an eye inside a closed cube.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace {

using namespace ref;
using sr::softgra::Shading;

constexpr double kTol = 1e-5;

TEST(SoftgraNumerics, PolygonsCrossingTheEyePlaneAreClippedWithoutStreaks) {
    // A floor running from behind the eye to far in front, and a triangle with one corner
    // behind the eye and beside it: coverage and shading must match the ray-cast reference.
    Params s;
    s.eye = {0, 0, 0};
    s.look = {0, -0.1, -1};
    s.lights = {{{2, 3, -4}, 0.8}};
    Mesh m;
    m.rect_y(rgb(200, 200, 200), -50, -100, 50, 100, -1);
    m.poly(rgb(255, 120, 60), {{0.8, 0.3, 3}, {-1.5, -0.5, -4}, {1.2, 1.0, -6}});
    const int w = 64, h = 48;
    sr::softgra::Counts c;
    const sr::Image img = softgra(m, s, w, h, soft_opts(Shading::Phong), &c);
    EXPECT_EQ(c.work[sr::softgra::Count::Clipped], 2u);
    EXPECT_EQ(c.work[sr::softgra::Count::Drawn], 2u);
    EXPECT_EQ(bad_pixels(img), 0);
    EXPECT_GT(compare_centres(img, m, s, false, 1e-4).checked, w * h * 9 / 10);
    dump("softgra_eye_plane", img);

    // Wholly behind the eye: culled, nothing drawn.
    Mesh back;
    back.rect_z(kWhite, -1, -1, 1, 1, 5);
    sr::softgra::Counts cb;
    const sr::Image none = softgra(back, s, w, h, soft_opts(Shading::Gouraud, 3), &cb);
    EXPECT_EQ(cb.work[sr::softgra::Count::CulledBehind], 1u);
    EXPECT_EQ(cb.work[sr::softgra::Count::Drawn], 0u);
    for (const glm::vec3& p : none.pixels) ASSERT_EQ(p, glm::vec3(0.0f));
}

TEST(SoftgraNumerics, TranslatedAndScaledScenesRenderTheSame) {
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    const int w = 64, h = 48;
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        const sr::Image base = softgra(m, s, w, h, soft_opts(sh, 3));
        EXPECT_EQ(bad_pixels(base), 0);
        const sr::Image far = softgra(m, s, w, h, soft_opts(sh, 3), nullptr, {1e6, -1e6, 1e6});
        const sr::Image tiny = softgra(m, s, w, h, soft_opts(sh, 3), nullptr, {0, 0, 0}, 1e-4);
        const sr::Image both = softgra(m, s, w, h, soft_opts(sh, 3), nullptr, {-3e5, 2e5, 1e5}, 1e-4);
        EXPECT_LE(image_diff(base, far), 1.0 / 255) << int(sh);
        EXPECT_LE(image_diff(base, tiny), 1.0 / 255) << int(sh);
        EXPECT_LE(image_diff(base, both), 1.0 / 255) << int(sh);
        if (sh == Shading::Gouraud) dump("softgra_cube_on_checker", base);
    }
}

TEST(SoftgraNumerics, GlossZeroAndHuge) {
    // A square facing the eye, the light at the eye: R·V = 2(L·N)^2 - 1, positive inside the
    // cone of half-angle 45° about the axis. Gloss 0 adds ks there (and not outside);
    // gloss 1e5 gives a highlight of a pixel or so and no overflow.
    Mesh m;
    m.rect_z(kWhite, -3, -3, 3, 3, 0);
    Params s;
    s.eye = {0, 0, 2};
    s.look = {0, 0, 0};
    s.fov = 120;
    s.lights = {{{0, 0, 2}, 0.6}};
    s.ambient = 0.1;
    s.kd = 0.4;
    s.ks = 0.3;
    const int w = 64, h = 48;
    for (double gloss : {0.0, 1e5}) {
        s.gloss = gloss;
        for (Shading sh : {Shading::Gouraud, Shading::Phong}) {
            const sr::Image img = softgra(m, s, w, h, soft_opts(sh), nullptr);
            EXPECT_EQ(bad_pixels(img), 0);
            if (sh != Shading::Phong) continue;
            int inside_cone = 0, outside_cone = 0;
            for_each_stable_centre(m, s, w, h, false, [&](int x, int y, const Hit& hit) {
                if (hit.poly < 0) return;
                const dvec3 l = glm::normalize(s.eye - hit.point);
                const double rv = 2 * l.z * l.z - 1;
                if (std::abs(rv) < 1e-3) return;  // on the cone: either side is right
                (rv > 0 ? inside_cone : outside_cone)++;
                EXPECT_LE(max_channel_diff(px(img, x, y), shade(s, hit.point, {0, 0, 1}, dvec3(1))), 1e-4)
                    << "gloss " << gloss << " pixel " << x << "," << y;
            });
            EXPECT_GT(inside_cone, 100);
            EXPECT_GT(outside_cone, 100);
        }
    }
}

TEST(SoftgraNumerics, ConcavePolygonsShowWhatIsBehindTheirNotches) {
    // A U and an L in front of a blue wall: the notches show the wall.
    Mesh m;
    m.poly(kRed, {{-1.5, -1, 0}, {-0.3, -1, 0}, {-0.3, 1, 0}, {-0.6, 1, 0}, {-0.6, -0.5, 0}, {-1.2, -0.5, 0},
                  {-1.2, 1, 0}, {-1.5, 1, 0}});  // U, opening upward
    m.poly(kGreen, {{0.2, -1, 0.1}, {1.5, -1, 0.1}, {1.5, -0.6, 0.1}, {0.6, -0.6, 0.1}, {0.6, 1, 0.1},
                    {0.2, 1, 0.1}});  // L
    m.rect_z(kBlue, -2, -1.5, 2, 1.5, -1);
    Params s = unlit({0.1, 0.2, 5}, {0, 0, 0});
    const int w = 64, h = 48;
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        const sr::Image img = softgra(m, s, w, h, soft_opts(sh));
        int notch = 0;
        for_each_stable_centre(m, s, w, h, false, [&](int x, int y, const Hit& hit) {
            const glm::vec3 want = hit.poly < 0 ? glm::vec3(0) : glm::vec3(m.polys[hit.poly].color.value);
            EXPECT_LE(max_channel_diff(px(img, x, y), dvec3(want)), kTol) << x << "," << y;
            // In the U's notch (between its arms) or the L's corner: the wall.
            if (hit.poly == 2 && hit.point.y > -0.4 && hit.point.y < 0.9 &&
                ((hit.point.x > -1.1 && hit.point.x < -0.7) || (hit.point.x > 0.7 && hit.point.x < 1.4)))
                ++notch;
        });
        EXPECT_GT(notch, 60);
        if (sh == Shading::Phong) dump("softgra_concave", img);
    }
}

TEST(SoftgraNumerics, CoplanarOverlapGoesToTheLowerSceneIndex) {
    // Two overlapping squares in one slanted plane (coordinates that round differently):
    // where both cover a sample the polygon earlier in the scene wins, in either order.
    const Params s = coplanar_pair_view();
    const int w = 48, h = 40;
    for (bool swapped : {false, true}) {
        const CoplanarPair pair = coplanar_pair(swapped);
        const Mesh& m = pair.mesh;
        for (Shading sh : {Shading::Flat, Shading::Phong})
            for (dvec3 t : {dvec3(0), dvec3(1e5, 1e5, -1e5)}) {
                const sr::Image img = softgra(m, s, w, h, soft_opts(sh), nullptr, t);
                int overlap = 0;
                for_each_stable_centre(m, s, w, h, false, [&](int x, int y, const Hit& hit) {
                    if (hit.poly < 0 || !pair.in_overlap(hit.point)) return;
                    ++overlap;
                    ASSERT_EQ(hit.poly, 0);
                    EXPECT_TRUE(pair.first_wins(img.at(x, y))) << x << "," << y;
                });
                EXPECT_GT(overlap, 50);
            }
    }
}

TEST(SoftgraNumerics, TinyImages) {
    Mesh m;
    m.poly(rgb(200, 150, 100), {{-3, -3, -0.5}, {3, -3, 0.5}, {3, 3, 0.2}, {-3, 3, -0.8}});
    Params s;
    s.eye = {0.2, 0.1, 4};
    s.look = {0, 0, 0};
    s.lights = {{{1, 1, 3}, 0.8}};
    s.gloss = 5;
    for (auto [w, h] : {std::pair{1, 1}, std::pair{3, 2}}) {
        const View v(s, w, h);
        for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
            for (int ss : {1, 3}) {
                const sr::Image img = softgra(m, s, w, h, soft_opts(sh, ss));
                ASSERT_EQ(img.width, w);
                ASSERT_EQ(img.height, h);
                EXPECT_EQ(bad_pixels(img), 0);
                if (sh != Shading::Phong) continue;
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) {
                        dvec3 sum(0.0);
                        for (int j = 0; j < ss; ++j)
                            for (int i = 0; i < ss; ++i)
                                sum += ray_sample(m, s, v, x + (i + 0.5) / ss, y + (j + 0.5) / ss, false);
                        EXPECT_LE(max_channel_diff(px(img, x, y), sum / double(ss * ss)), kTol)
                            << w << "x" << h << " ss " << ss << " pixel " << x << "," << y;
                    }
            }
    }
}

TEST(SoftgraNumerics, ThreadCountDoesNotChangeOneBit) {
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (int ss : {1, 3})
            for (bool wire : {false, true}) {
                sr::softgra::Options o = soft_opts(sh, ss, 1);
                o.wireframe = wire;
                const sr::Image one = softgra(m, s, 61, 67, o);
                o.threads = 2;
                const sr::Image two = softgra(m, s, 61, 67, o);
                o.threads = 3;
                const sr::Image three = softgra(m, s, 61, 67, o);
                EXPECT_TRUE(identical(one, two)) << int(sh) << " " << ss << " " << wire;
                EXPECT_TRUE(identical(one, three)) << int(sh) << " " << ss << " " << wire;
            }
}

// The band lists are written on every thread from 2^18 entries (a polygon in each band it
// reaches; below, on the calling thread), each range of 8,192 polygons of the set-up its
// own task: 20,000 stripes (3 ranges), each through all 20 bands of a 40 x 160 image, make
// 400,000. Side by side they tile the view on the plane z = 0, red left of x = 0 and green
// right of it, so each pixel centre falls in a stripe of its half's colour: the image must
// be that of two half-planes, on any thread count (an entry lost or misplaced leaves a row
// of a band without its stripe: a black pixel or the wrong colour).
TEST(SoftgraNumerics, LargeBandListsRenderTheSameOnAnyThreadCount) {
    const int stripes = 20000, w = 40, h = 160;
    ASSERT_GE(std::uint64_t{stripes} * (h / 8), std::uint64_t{1} << 18);
    Mesh many, halves;
    const double x0 = -0.515, x1 = 0.515;  // within the view (half width 0.518), past every pixel centre
    for (int k = 0; k < stripes; ++k) {
        const double a = x0 + (x1 - x0) * k / stripes, b = x0 + (x1 - x0) * (k + 1) / stripes;
        many.rect_z(b <= 0 ? kRed : kGreen, a, -3, b, 3, 0);
    }
    halves.rect_z(kRed, x0, -3, 0, 3, 0);
    halves.rect_z(kGreen, 0, -3, x1, 3, 0);
    const Params s = unlit({0, 0, 5}, {0, 0, 0});
    const sr::Image want = softgra(halves, s, w, h, soft_opts(Shading::Flat, 1, 1));
    for (int i = 0; i < w; ++i) {  // the reference itself: red left of the middle, green right
        EXPECT_EQ(want.at(i, h / 2), glm::vec3(i < w / 2 ? kRed.value : kGreen.value)) << i;
    }
    for (int threads : {1, 2, 3}) {
        sr::softgra::Counts c;
        const sr::Image got = softgra(many, s, w, h, soft_opts(Shading::Flat, 1, threads), &c);
        EXPECT_EQ(c.work[sr::softgra::Count::Drawn], std::uint64_t{stripes});
        EXPECT_TRUE(identical(got, want)) << threads << " threads";
    }
}

// The set-up takes a copy of at most 8,192 polygons as one task and a larger one step by
// step over ranges on every thread, with its arrays in different places: the same
// polygons render to the same bits either way. A wavy field of 2 × 70 × 70 triangles in
// two colours (no shared vertex, so every vertex normal is its triangle's whatever the
// objects, and each differs from its neighbours') and a globe, as one object, and cut into
// objects of 400, each placed once in the same order.
TEST(SoftgraNumerics, ALargeCopyAndTheSamePolygonsInSmallCopiesRenderAlike) {
    Mesh m;
    const int n = 70;
    auto at = [&](int i, int k) {
        const double x = -2.1 + 4.2 * i / n, z = -2.1 + 4.2 * k / n;
        return dvec3(x, 0.15 * std::sin(3 * x) * std::cos(2 * z), z);
    };
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
            const Color c = (i + k) % 2 ? rgb(200, 60, 40) : rgb(230, 230, 210);
            m.poly(c, {at(i, k), at(i, k + 1), at(i + 1, k + 1)});
            m.poly(c, {at(i, k), at(i + 1, k + 1), at(i + 1, k)});
        }
    m.append(globe({0, 0.6, 0}, 0.5, 12, 16, rgb(60, 140, 220)));
    ASSERT_GT(m.polys.size(), 8192u);
    const Params s = cube_on_checker_view();
    std::string parts, calls;
    for (std::size_t first = 0, k = 0; first < m.polys.size(); first += 400, ++k) {
        Mesh part;
        part.polys.assign(m.polys.begin() + static_cast<std::ptrdiff_t>(first),
                          m.polys.begin() + static_cast<std::ptrdiff_t>(std::min(m.polys.size(), first + 400)));
        std::string text = part.text();
        text = "define part" + std::to_string(k) + text.substr(std::string("define base").size());
        parts += text.substr(0, text.find("define scene"));
        calls += "  call part" + std::to_string(k) + ";\n";
    }
    const sr::PlacedScene whole = srtest::placed_from_text(m.text());
    const sr::PlacedScene cut = srtest::placed_from_text(parts + "define scene\n" + calls + "defend;\n");
    ASSERT_EQ(whole.placed_polygons(), cut.placed_polygons());
    const sr::UserSettings user = srtest::user_from_text(s.text(dvec3(0), 1));
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (int threads : {1, 2}) {
            const sr::softgra::Options o = soft_opts(sh, 3, threads);
            const sr::Image a = sr::softgra::render(whole, user, 80, 60, o);
            const sr::Image b = sr::softgra::render(cut, user, 80, 60, o);
            EXPECT_TRUE(identical(a, b)) << int(sh) << " threads " << threads;
            const auto drawn = std::count_if(a.pixels.begin(), a.pixels.end(),
                                             [&](const glm::vec3& p) { return p != user.background; });
            EXPECT_GT(drawn, 800) << "the field and the globe cover about a quarter of the image";
        }
}

TEST(SoftgraNumerics, WireframeDrawsVisibleEdgesOnly) {
    // A red square in front of a larger green one whose top-right corner it hides.
    Mesh m;
    m.rect_z(kRed, -0.5, -0.5, 0.5, 0.5, 1);
    m.rect_z(kGreen, -1.6, -1.6, 0.2, 0.2, 0);
    Params s = unlit({0, 0, 6}, {0, 0, 0});
    s.background = rgb(0, 0, 0);
    const int w = 96, h = 96;
    const View v(s, w, h);
    for (int ss : {1, 3}) {
        sr::softgra::Options o = soft_opts(Shading::Flat, ss);
        o.wireframe = true;
        const sr::Image img = softgra(m, s, w, h, o);
        EXPECT_EQ(bad_pixels(img), 0);
        auto any_colour = [&](int x, int y, int channel) {
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (img.at(x + dx, y + dy)[channel] > 0.3f) return true;
            return false;
        };
        // The green square's hidden edges (x = 0.2 and y = 0.2 inside the red one) are not
        // drawn: the red square's inside is empty.
        const dvec2 r0 = v.project({-0.5, 0.5, 1}), r1 = v.project({0.5, -0.5, 1});
        for (int y = int(r0.y) + 3; y < int(r1.y) - 3; ++y)
            for (int x = int(r0.x) + 3; x < int(r1.x) - 3; ++x)
                EXPECT_EQ(img.at(x, y), glm::vec3(0.0f)) << "inside the red square at " << x << "," << y;
        // The inside of the green square away from its edges is empty too.
        const dvec2 g0 = v.project({-1.6, 0.2, 0}), g1 = v.project({0.2, -1.6, 0});
        for (int y = int(g0.y) + 3; y < int(g1.y) - 3; ++y)
            for (int x = int(g0.x) + 3; x < int(g1.x) - 3; ++x) {
                if (x > r0.x - 3 && y < r1.y + 3) continue;  // near the red square's edges
                EXPECT_EQ(img.at(x, y), glm::vec3(0.0f)) << "inside the green square at " << x << "," << y;
            }
        // Visible edges are drawn in their polygon's colour, about a pixel wide.
        for (double f = 0.1; f < 0.9; f += 0.1) {
            const dvec2 green_left = v.project({-1.6, -1.6 + 1.8 * f, 0});   // left edge of green
            const dvec2 green_bottom = v.project({-1.6 + 1.8 * f, -1.6, 0}); // bottom edge of green
            const dvec2 red_top = v.project({-0.5 + f, 0.5, 1});
            const dvec2 red_right = v.project({0.5, -0.5 + f, 1});
            EXPECT_TRUE(any_colour(int(green_left.x), int(green_left.y), 1)) << f;
            EXPECT_TRUE(any_colour(int(green_bottom.x), int(green_bottom.y), 1)) << f;
            EXPECT_TRUE(any_colour(int(red_top.x), int(red_top.y), 0)) << f;
            EXPECT_TRUE(any_colour(int(red_right.x), int(red_right.y), 0)) << f;
        }
        // No pixel has a colour that is no polygon's: no blue anywhere.
        for (const glm::vec3& p : img.pixels) ASSERT_EQ(p.b, 0.0f);
        dump("softgra_wireframe_" + std::to_string(ss), img);
    }
}

TEST(SoftgraNumerics, EyeInsideAClosedCube) {
    // Looking at the inside walls: every wall crosses the eye plane; every pixel is a wall,
    // shaded with the normal turned toward the eye.
    const Mesh m = closed_cube();
    const Params s = inside_closed_cube_view();
    const int w = 64, h = 48;
    sr::softgra::Counts c;
    const sr::Image img = softgra(m, s, w, h, soft_opts(Shading::Phong), &c);
    EXPECT_GE(c.work[sr::softgra::Count::Clipped], 4u);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) EXPECT_NE(img.at(x, y), glm::vec3(s.background.value)) << x << "," << y;
    EXPECT_GT(compare_centres(img, m, s, false, 1e-4).checked, w * h * 9 / 10);
    dump("softgra_inside_cube", img);
}

}  // namespace
