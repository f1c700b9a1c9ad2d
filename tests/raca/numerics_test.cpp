// raca's geometry where it is easy to get wrong: shadow acne, grazing rays, rays through
// shared vertices and edges, large and small coordinates, culling structures, threads;
// and the cross-check against softgra.
#include <gtest/gtest.h>

#include <iostream>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;
using sr::raca::Accel;
using sr::raca::Antialias;

/// A small square high up, far outside the view and away from every light path: it makes
/// a flat scene non-convex, so raca casts its shadow rays (a convex scene needs none).
Mesh far_marker() {
    Mesh m;
    m.rect_y(rgb(255, 255, 255), 30, -31, 31, -30, 20);
    return m;
}

/// A floor of 12×12 separately defined squares, tilted, with a box standing on it: the
/// shared edges between coplanar squares are where a careless shadow ray hits a neighbour.
Mesh acne_floor(bool with_box) {
    Mesh m;
    const dvec3 n = glm::normalize(dvec3(0.12, 1, -0.07));
    const dvec3 e1 = glm::normalize(glm::cross(n, dvec3(0, 0, 1))), e2 = glm::cross(e1, n);
    const int k = 12;
    const double side = 0.5, o = -0.5 * k * side;
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
            const double a0 = o + i * side, a1 = a0 + side, b0 = o + j * side, b1 = b0 + side;
            m.poly((i + j) % 2 ? rgb(220, 220, 220) : rgb(180, 190, 200),
                   {a0 * e1 + b0 * e2, a0 * e1 + b1 * e2, a1 * e1 + b1 * e2, a1 * e1 + b0 * e2});
        }
    for (const auto& p : m.polys) EXPECT_GT(glm::dot(p.normal, n), 0.99);
    m.append(far_marker());
    if (with_box) m.append(cube(0.45 * n + 0.3 * e1, 0.4, rgb(200, 80, 60), rgb(230, 190, 60), rgb(190, 110, 60)));
    return m;
}

Params grazing_view() {
    // The floor's plane is y = -0.12 x + 0.07 z: light 1 is 1.6 above it 40 away (2.3°),
    // light 2 1.2 above it 6 away (12°).
    return {.eye = {0.5, 3.5, 5}, .look = {0, 0, 0}, .fov = 55,
            .lights = {{{-40, 1.6 + 40 * 0.12, 0}, 0.8}, {{3, 1.2, 5}, 0.4, rgb(255, 230, 200)}},
            .ambient = 0.1, .kd = 0.7, .ks = 0.2, .gloss = 8, .shadow = 0.35, .background = rgb(0, 0, 40)};
}

TEST(RacaNumerics, NoShadowAcneUnderAGrazingLight) {
    const Params s = grazing_view();
    const dvec3 n = glm::normalize(dvec3(0.12, 1, -0.07));
    for (const LightDef& l : s.lights) ASSERT_GT(glm::dot(l.position, n), 1.0);  // above the floor
    ASSERT_LT(glm::dot(glm::normalize(s.lights[0].position), n), std::sin(3 * M_PI / 180));  // grazing
    const int w = 64, h = 48;
    // Floor alone: nothing can shadow it, so every floor pixel has both lights in full.
    const Mesh bare = acne_floor(false);
    sr::raca::Counts c;
    const sr::Image img = raca(bare, s, w, h, raca_opts(Antialias::None), &c);
    EXPECT_FALSE(c.convex_scene);
    EXPECT_GT(c.work[sr::raca::Count::ShadowRays], 2000u);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRaysBlocked], 0u) << "speckles: shadow rays blocked by the floor itself";
    EXPECT_GT(compare_centres(img, bare, s, true, 1e-5).checked, 2000);
    // With a box: exactly the geometric shadows.
    const Mesh boxed = acne_floor(true);
    const sr::Image img2 = raca(boxed, s, w, h, raca_opts(Antialias::None));
    EXPECT_GT(compare_centres(img2, boxed, s, true, 1e-5).checked, 2000);
    dump("raca_grazing", img2);
    {
        // The box's long shadow under the grazing light covers many floor pixels.
        const View v(s, w, h);
        int in_shadow = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                long key;
                ray_sample(boxed, s, v, x + 0.5, y + 0.5, true, &key);
                const long polygon = key & ((1L << 20) - 1), shadows = key >> 20;
                in_shadow += key >= 0 && polygon < 144 && shadows != 0;
            }
        EXPECT_GT(in_shadow, 100);
    }
    // Moved far away or shrunk, camera and lights with it: the same pixels.
    for (auto [t, k] : {std::pair{dvec3(1e6, -1e6, 1e6), 1.0}, std::pair{dvec3(0), 1e-4},
                        std::pair{dvec3(-2e5, 3e5, 1e5), 1e-4}}) {
        sr::raca::Counts cm;
        const sr::Image moved = raca(bare, s, w, h, raca_opts(Antialias::None), &cm, t, k);
        EXPECT_EQ(cm.work[sr::raca::Count::ShadowRaysBlocked], 0u) << "moved by " << t.x << " scaled " << k;
        EXPECT_LE(image_diff(moved, img), 1e-4) << "moved by " << t.x << " scaled " << k;
        const sr::Image moved2 = raca(boxed, s, w, h, raca_opts(Antialias::None), nullptr, t, k);
        int wrong = 0;
        const View v(s, w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (stable(boxed, s, v, x + 0.5, y + 0.5, true) &&
                    max_channel_diff(px(moved2, x, y), px(img2, x, y)) > 1e-4)
                    ++wrong;
        EXPECT_EQ(wrong, 0) << "moved by " << t.x << " scaled " << k;
    }
}

TEST(RacaNumerics, NoShadowAcneOnCoplanarDecals) {
    // Decals lying on a tilted floor (coplanar, overlapping it, earlier in the scene so they
    // are the ones seen). A decal's shadow ray skips the decal itself, but the floor under
    // it is in the same plane up to rounding: only the offset off the surface keeps the
    // floor from shadowing every other decal point.
    const dvec3 n = glm::normalize(dvec3(0.12, 1, -0.07));
    const dvec3 e1 = glm::normalize(glm::cross(n, dvec3(0, 0, 1))), e2 = glm::cross(e1, n);
    auto quad = [&](double a0, double b0, double a1, double b1) {
        return std::vector<dvec3>{a0 * e1 + b0 * e2, a0 * e1 + b1 * e2, a1 * e1 + b1 * e2, a1 * e1 + b0 * e2};
    };
    Mesh m;
    Lcg rng(5);
    for (int i = 0; i < 12; ++i) {
        const double a = 5 * rng.next() - 2.5, b = 5 * rng.next() - 2.5;
        m.poly(rgb(200, 60 + 15 * i, 40), quad(a, b, a + 0.4 + rng.next(), b + 0.4 + rng.next()));
    }
    m.poly(rgb(200, 200, 200), quad(-3, -3, 3, 3));
    for (const auto& p : m.polys) ASSERT_GT(glm::dot(p.normal, n), 0.999999);
    m.append(far_marker());
    const Params s = grazing_view();
    const int w = 80, h = 60;
    for (auto [t, k] : {std::pair{dvec3(0), 1.0}, std::pair{dvec3(1e6, -1e6, 1e6), 1.0}, std::pair{dvec3(0), 1e-4}}) {
        sr::raca::Counts c;
        const sr::Image img = raca(m, s, w, h, raca_opts(Antialias::None), &c, t, k);
        EXPECT_FALSE(c.convex_scene);
        EXPECT_GT(c.work[sr::raca::Count::ShadowRays], 3000u);
        EXPECT_EQ(c.work[sr::raca::Count::ShadowRaysBlocked], 0u) << "moved by " << t.x << " scaled " << k;
        compare_centres(img, m, s, true, 1e-4);
        if (t.x == 0 && k == 1) dump("raca_decals", img);
    }
}

TEST(RacaNumerics, GrazingPrimaryRays) {
    // The eye a hair above a long floor, looking along it: rays meet the floor at grazing
    // angles out to the horizon; no pixel is NaN, none is a hole, all match the reference.
    Mesh m;
    m.rect_y(rgb(200, 200, 200), -100, -1000, 100, 20, 0);
    Params s;
    s.eye = {0, 1e-3, 10};
    s.look = {0, 1e-3, 0};
    s.lights = {{{5, 10, 0}, 0.8}};
    const int w = 64, h = 48;
    for (Antialias aa : {Antialias::None, Antialias::Adaptive}) {
        const sr::Image img = raca(m, s, w, h, raca_opts(aa));
        EXPECT_EQ(bad_pixels(img), 0);
        if (aa == Antialias::None) compare_centres(img, m, s, true, 1e-5);
        // Every pixel below the horizon row is floor.
        for (int y = h / 2 + 1; y < h; ++y)
            for (int x = 0; x < w; ++x) ASSERT_NE(img.at(x, y), glm::vec3(0.0f)) << x << "," << y;
    }
}

TEST(RacaNumerics, RaysThroughSharedVerticesAndEdgesFindAPolygon) {
    // Eight triangles around a vertex on the optical axis (odd image size: the middle pixel's
    // centre ray goes exactly through it), edges along the axes and diagonals (the middle row,
    // column and diagonals of pixel centres lie on shared edges); then an irregular fan,
    // tilted, its shared vertex looked at directly.
    Mesh axis_fan;
    const dvec3 rim[8] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}, {1, -1, 0}};
    for (int i = 0; i < 8; ++i) axis_fan.poly(i % 2 ? kGreen : kRed, {{0, 0, 0}, rim[i], rim[(i + 1) % 8]});
    Params s;
    s.ambient = 1;
    s.kd = 0;
    s.ks = 0;
    const int w = 31, h = 31;
    const View v(s, w, h);
    const dvec2 lo = v.project({-1, 1, 0}), hi = v.project({1, -1, 0});
    for (Accel accel : {Accel::Spheres, Accel::Bvh})
        for (Antialias aa : {Antialias::None, Antialias::Corners}) {
            const sr::Image img = raca(axis_fan, s, w, h, raca_opts(aa, true, 1, accel));
            for (int y = int(lo.y) + 1; y < int(hi.y); ++y)
                for (int x = int(lo.x) + 1; x < int(hi.x); ++x) {
                    const glm::vec3 p = img.at(x, y);
                    // Each sample is red or green: r + g = 1 exactly.
                    EXPECT_NEAR(p.r + p.g, 1.0f, 1e-6) << x << "," << y;
                }
        }

    Mesh fan;
    const dvec3 centre(0.3, -0.2, 0.1);
    Lcg rng(11);
    std::vector<dvec3> pts;
    double a = 0;
    std::vector<double> wt;
    double total = 0;
    for (int i = 0; i < 13; ++i) total += wt.emplace_back(0.5 + rng.next());
    for (int i = 0; i < 13; ++i) {
        pts.push_back(centre + dvec3(std::cos(a), 0.8 * std::sin(a), 0.3 * std::sin(2 * a)));
        a += 2 * M_PI * wt[i] / total;
    }
    const Color cols[3] = {kRed, kGreen, kBlue};
    for (int i = 0; i < 13; ++i) fan.poly(cols[i % 3], {centre, pts[i], pts[(i + 1) % 13]});
    Params t = s;
    t.eye = centre + dvec3(0.4, 0.7, 3);
    t.look = centre;
    for (Accel accel : {Accel::Spheres, Accel::Bvh}) {
        const sr::Image img = raca(fan, t, w, h, raca_opts(Antialias::None, true, 1, accel));
        const glm::vec3 p = img.at(15, 15);
        EXPECT_NEAR(p.r + p.g + p.b, 1.0f, 1e-6) << "the ray through the shared vertex found no triangle";
        const View vt(t, w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                long k;
                ray_sample(fan, t, vt, x + 0.5, y + 0.5, false, &k);
                if (k < 0 || !stable(fan, t, vt, x + 0.5, y + 0.5, false, 0.5)) continue;  // well inside only
                const glm::vec3 q = img.at(x, y);
                EXPECT_NEAR(q.r + q.g + q.b, 1.0f, 1e-6) << x << "," << y;
            }
    }
}

TEST(RacaNumerics, SharedEdgesAreWatertightForManyRays) {
    // A fine triangulated, bumpy sheet; corner rays (aa corners, 4 per pixel, shared) over
    // it: none may slip between two triangles.
    Mesh m;
    const int n = 16;
    auto z = [](double x, double y) { return 0.15 * std::sin(3 * x) * std::cos(2 * y); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x0 = -1 + 2.0 * i / n, x1 = -1 + 2.0 * (i + 1) / n;
            const double y0 = -1 + 2.0 * j / n, y1 = -1 + 2.0 * (j + 1) / n;
            const dvec3 a(x0, y0, z(x0, y0)), b(x1, y0, z(x1, y0)), c(x1, y1, z(x1, y1)), d(x0, y1, z(x0, y1));
            m.poly(kRed, {a, b, c});
            m.poly(kGreen, {a, c, d});
        }
    Params s;
    s.eye = {0.01, 0.02, 2.5};
    s.ambient = 1;
    s.kd = 0;
    s.ks = 0;
    const int w = 96, h = 96;
    const View v(s, w, h);
    for (Accel accel : {Accel::Spheres, Accel::Bvh}) {
        const sr::Image img = raca(m, s, w, h, raca_opts(Antialias::Corners, true, 1, accel));
        int inside = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                // Pixels whose 4 corner rays cross z = 0 well inside the sheet's outline (the
                // sheet stays within |z| <= 0.15, which moves a crossing by under 7 %).
                bool in = true;
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx) {
                        const dvec3 d = v.dir(x + dx, y + dy);
                        const dvec3 q = s.eye + (-s.eye.z / d.z) * d;
                        in = in && std::abs(q.x) < 0.85 && std::abs(q.y) < 0.85;
                    }
                if (!in) continue;
                ++inside;
                const glm::vec3 p = img.at(x, y);
                EXPECT_NEAR(p.r + p.g, 1.0f, 1e-6) << x << "," << y;
            }
        EXPECT_GT(inside, 3000);
    }
}

TEST(RacaNumerics, AccelerationStructuresGiveTheSameImage) {
    // The paper's sphere tree and the BVH decide the same hits: bit-identical images.
    std::vector<std::pair<Mesh, Params>> scenes;
    scenes.emplace_back(cube_on_checker(), cube_on_checker_view());
    scenes.emplace_back(acne_floor(true), grazing_view());
    {
        Mesh soup;
        Lcg rng(3);
        for (int i = 0; i < 300; ++i) {
            const dvec3 c(4 * rng.next() - 2, 3 * rng.next() - 1.5, 3 * rng.next() - 2);
            auto r = [&] { return dvec3(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * 0.8; };
            soup.poly(rgb(int(255 * rng.next()), int(255 * rng.next()), int(255 * rng.next())), {c + r(), c + r(), c + r()});
        }
        Params s;
        s.eye = {0.5, 1, 6};
        s.lights = {{{3, 4, 5}, 0.7}, {{-4, 1, 3}, 0.4}};
        scenes.emplace_back(soup, s);
    }
    {
        Params s;
        s.eye = {0.2, 0.1, 0.3};
        s.look = {0.5, 0.2, -1};
        s.fov = 100;
        s.lights = {{{-0.3, 0.5, 0.2}, 0.8}};
        Mesh m = cube({0, 0, 0}, 1, kRed, kGreen, kBlue);
        m.append(cube({0.3, -0.5, -0.4}, 0.2, kGreen, kBlue, kRed));
        scenes.emplace_back(m, s);
    }
    int k = 0;
    for (const auto& [m, s] : scenes) {
        for (Antialias aa : {Antialias::None, Antialias::Adaptive}) {
            sr::raca::Counts cs, cb;
            const sr::Image a = raca(m, s, 48, 36, raca_opts(aa, true, 1, Accel::Spheres), &cs);
            const sr::Image b = raca(m, s, 48, 36, raca_opts(aa, true, 1, Accel::Bvh), &cb);
            EXPECT_TRUE(identical(a, b)) << "scene " << k << " max diff " << image_diff(a, b);
            EXPECT_EQ(cs.work[sr::raca::Count::PrimaryRays], cb.work[sr::raca::Count::PrimaryRays]);
            EXPECT_EQ(cs.work[sr::raca::Count::ShadowRays], cb.work[sr::raca::Count::ShadowRays]);
            EXPECT_EQ(cs.work[sr::raca::Count::ShadowRaysBlocked], cb.work[sr::raca::Count::ShadowRaysBlocked]);
            EXPECT_EQ(cs.trace[sr::raca::TraceCount::BoxTests], 0u);
            EXPECT_GT(cb.trace[sr::raca::TraceCount::BoxTests], 0u);
            EXPECT_GT(cs.trace[sr::raca::TraceCount::ObjectSphereTests], 0u);
        }
        if (k == 2) dump("raca_soup", raca(m, s, 96, 72, raca_opts(Antialias::Adaptive)));
        ++k;
    }
}

TEST(RacaNumerics, CoplanarOverlapGoesToTheLowerSceneIndex) {
    // Two overlapping squares in one slanted plane (their hit distances differ only by
    // rounding): the polygon earlier in the scene wins, in either order, with either culling
    // structure, also far from the origin — softgra's rule, so the renderers agree.
    const Params s = coplanar_pair_view();
    const int w = 48, h = 40;
    for (bool swapped : {false, true}) {
        const CoplanarPair pair = coplanar_pair(swapped);
        const Mesh& m = pair.mesh;
        for (Accel accel : {Accel::Spheres, Accel::Bvh})
            for (dvec3 t : {dvec3(0), dvec3(1e5, 1e5, -1e5)}) {
                const sr::Image img = raca(m, s, w, h, raca_opts(Antialias::None, true, 1, accel), nullptr, t);
                const sr::Image soft = softgra(m, s, w, h, soft_opts(sr::softgra::Shading::Phong), nullptr, t);
                int overlap = 0;
                for_each_stable_centre(m, s, w, h, false, [&](int x, int y, const Hit& hit) {
                    if (hit.poly < 0 || !pair.in_overlap(hit.point)) return;
                    ++overlap;
                    EXPECT_TRUE(pair.first_wins(img.at(x, y))) << x << "," << y;
                    EXPECT_LE(max_channel_diff(px(img, x, y), px(soft, x, y)), 1e-5) << x << "," << y;
                });
                EXPECT_GT(overlap, 50);
            }
    }
}

TEST(RacaNumerics, ThreadCountDoesNotChangeOneBit) {
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    for (Antialias aa : {Antialias::None, Antialias::Corners, Antialias::Adaptive}) {
        sr::raca::Options o = raca_opts(aa, true, 1);
        o.depth = 2;
        const sr::Image one = raca(m, s, 53, 41, o);
        o.threads = 2;
        const sr::Image two = raca(m, s, 53, 41, o);
        o.threads = 3;
        const sr::Image three = raca(m, s, 53, 41, o);
        EXPECT_TRUE(identical(one, two)) << int(aa);
        EXPECT_TRUE(identical(one, three)) << int(aa);
    }
}

TEST(RacaNumerics, TranslatedAndScaledScenesRenderTheSame) {
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    const sr::Image base = raca(m, s, 64, 48, raca_opts(Antialias::Adaptive));
    dump("raca_cube_on_checker", base);
    for (auto [t, k] : {std::pair{dvec3(1e6, -1e6, 1e6), 1.0}, std::pair{dvec3(0), 1e-4},
                        std::pair{dvec3(3e5, 1e5, -2e5), 1e-4}}) {
        const sr::Image other = raca(m, s, 64, 48, raca_opts(Antialias::Adaptive), nullptr, t, k);
        EXPECT_EQ(bad_pixels(other), 0);
        EXPECT_LE(image_diff(base, other), 1.0 / 255) << t.x << " " << k;
    }
}

/// Compares raca (pixel centres, no shadows) with softgra (Phong, pixel centres) on a
/// scene of flat polygons with unshared vertices: both evaluate the same model at the
/// same points, so only silhouettes may differ.
void cross_check(const Mesh& m, const Params& s, const char* name) {
    const int w = 160, h = 120;
    const sr::Image r = raca(m, s, w, h, raca_opts(Antialias::None, false));
    const sr::Image g = softgra(m, s, w, h, soft_opts(sr::softgra::Shading::Phong));
    double sum = 0;
    int differ = 0, any = 0;
    for (std::size_t i = 0; i < r.pixels.size(); ++i) {
        any += r.pixels[i] != g.pixels[i];
        const double d = max_channel_diff(dvec3(r.pixels[i]), dvec3(g.pixels[i]));
        const dvec3 diff = glm::abs(dvec3(r.pixels[i]) - dvec3(g.pixels[i]));
        sum += diff.x + diff.y + diff.z;
        differ += d > 8.0 / 255;
    }
    const double mean = sum / (3.0 * r.pixels.size());
    const double frac = double(differ) / r.pixels.size();
    std::cout << "[ cross-check " << name << " ] mean abs diff " << mean * 255 << "/255, pixels > 8/255: " << differ
              << " (" << 100 * frac << " %), pixels differing at all: " << any << "\n";
    ::testing::Test::RecordProperty(std::string(name) + "_mean_abs_diff_255", std::to_string(mean * 255));
    ::testing::Test::RecordProperty(std::string(name) + "_percent_over_8", std::to_string(100 * frac));
    EXPECT_LT(mean, 1.0 / 255) << name;
    EXPECT_LT(frac, 0.005) << name;
    dump(std::string("cross_raca_") + name, r);
    dump(std::string("cross_softgra_") + name, g);
}

TEST(RacaCrossCheck, AgreesWithSoftgraPhongOnACubeOfSeparateSquares) {
    Params s = cube_on_checker_view();
    s.eye = {2.2, 1.8, 3.5};
    s.look = {0, 0, 0};
    cross_check(cube({0, 0, 0}, 0.9, rgb(220, 60, 40), rgb(240, 200, 40), rgb(60, 120, 220)), s, "cube");
}

TEST(RacaCrossCheck, AgreesWithSoftgraPhongOnACheckerboard) {
    Params s = cube_on_checker_view();
    s.lights.push_back({{0, 1, 1}, 0.5, rgb(200, 255, 200)});
    cross_check(checker(10, 0.6, 0, rgb(240, 240, 240), rgb(40, 60, 140)), s, "checker");
}

TEST(RacaCrossCheck, AgreesWithSoftgraPhongOnACubeOnACheckerboard) {
    cross_check(cube_on_checker(), cube_on_checker_view(), "cube_on_checker");
}

}  // namespace
