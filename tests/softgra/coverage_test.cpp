// softgra's scan conversion where it is easy to get wrong: which samples a polygon covers —
// edge-on and sliver polygons, vertices and edges on sample centres, shared edges, fan
// vertices, the covered fraction under super sampling, and concave and self-crossing
// outlines, monotone in y or not.
#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;
using sr::softgra::Shading;

/// The world point in the plane z = 0 that projects to image point (x, y), eye on +z axis.
dvec3 at_pixel(const Params& s, int w, int h, double x, double y) {
    const View v(s, w, h);
    const dvec3 d = v.dir(x, y);
    return s.eye + (-s.eye.z / d.z) * d;
}

TEST(SoftgraNumerics, EdgeOnPolygonsDrawNothing) {
    // Squares in the planes x = 0 and y = 0, which contain the eye: seen exactly edge-on.
    Mesh edge_on;
    edge_on.poly(kRed, {{0, -1, 1}, {0, -1, -1}, {0, 1, -1}, {0, 1, 1}});
    edge_on.poly(kGreen, {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}});
    Mesh behind;
    behind.rect_z(kBlue, -2, -2, 2, 2, -3);
    Mesh both = edge_on;
    both.append(behind);
    Params s = unlit();
    s.lights = {{{1, 2, 3}, 0.5}};
    s.kd = 0.5;
    s.ambient = 0.2;
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (int ss : {1, 3}) {
            sr::softgra::Counts c;
            const sr::Image alone = softgra(edge_on, s, 40, 30, soft_opts(sh, ss), &c);
            EXPECT_EQ(bad_pixels(alone), 0);
            for (const glm::vec3& p : alone.pixels) ASSERT_EQ(p, glm::vec3(0.0f));
            // In front of another polygon they hide none of it.
            const sr::Image with = softgra(both, s, 40, 30, soft_opts(sh, ss));
            const sr::Image without = softgra(behind, s, 40, 30, soft_opts(sh, ss));
            EXPECT_TRUE(identical(with, without)) << "shading " << int(sh) << " ss " << ss;
        }
}

TEST(SoftgraNumerics, SliversNarrowerThanASample) {
    const int w = 32, h = 24;
    Params s = unlit();
    auto sliver = [&](double x0, double x1, double y0, double y1) {
        Mesh m;
        const dvec3 a = at_pixel(s, w, h, x0, y1), b = at_pixel(s, w, h, x1, y0);
        m.rect_z(kWhite, a.x, a.y, b.x, b.y, 0);
        return m;
    };
    // Between two sample centres: no sample, nothing drawn.
    {
        const sr::Image img = softgra(sliver(10.6, 10.7, 4.3, 20.3), s, w, h, soft_opts(Shading::Flat));
        for (const glm::vec3& p : img.pixels) ASSERT_EQ(p, glm::vec3(0.0f));
    }
    // Around the centres of column 10: exactly that column, rows 4..19 (centres 4.5 .. 19.5).
    {
        const sr::Image img = softgra(sliver(10.45, 10.55, 4.3, 20.3), s, w, h, soft_opts(Shading::Flat));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                EXPECT_EQ(img.at(x, y), glm::vec3(x == 10 && y >= 4 && y <= 19 ? 1.0f : 0.0f)) << x << "," << y;
    }
    // With 3×3 only the middle sample column of each pixel of column 10 is inside: 1/3;
    // rows 4 and 20 are partly covered (sample rows 4 + 1/2, 4 + 5/6 and 20 + 1/6).
    {
        const sr::Image img = softgra(sliver(10.45, 10.55, 4.3, 20.3), s, w, h, soft_opts(Shading::Flat, 3));
        for (int y = 5; y <= 19; ++y) EXPECT_NEAR(img.at(10, y).r, 1.0 / 3, 1e-6) << y;
        EXPECT_NEAR(img.at(10, 4).r, 2.0 / 9, 1e-6);
        EXPECT_NEAR(img.at(10, 20).r, 1.0 / 9, 1e-6);
        EXPECT_EQ(img.at(9, 10), glm::vec3(0.0f));
        EXPECT_EQ(img.at(11, 10), glm::vec3(0.0f));
    }
    // A needle a millionth of a pixel wide, on a diagonal: at most a few samples, no crash.
    {
        Mesh m;
        const dvec3 a = at_pixel(s, w, h, 2.3, 3.1), b = at_pixel(s, w, h, 29.7, 21.9);
        m.poly(kWhite, {a, b, b + dvec3(1e-8, 0, 0)});
        for (int ss : {1, 3}) {
            const sr::Image img = softgra(m, s, w, h, soft_opts(Shading::Phong, ss));
            EXPECT_EQ(bad_pixels(img), 0);
            double sum = 0;
            for (const glm::vec3& p : img.pixels) sum += p.r;
            EXPECT_LE(sum, 2.0);
        }
    }
}

TEST(SoftgraNumerics, VerticesAndEdgesExactlyOnSampleCentres) {
    // With an odd width and height the optical axis passes exactly through the centre of the
    // middle pixel, and the planes x = 0 and y = 0 project exactly onto the middle column and
    // row of sample centres. Four squares meet there. The top-left rule gives each such
    // sample to exactly one square: the one to its right, and the one below it in the image.
    const int w = 31, h = 25, mx = 15, my = 12;
    Params s = unlit();
    Mesh m;
    m.rect_z(kRed, -1, 0, 0, 1, 0);    // top left
    m.rect_z(kGreen, 0, 0, 1, 1, 0);   // top right
    m.rect_z(kBlue, -1, -1, 0, 0, 0);  // bottom left
    m.rect_z(kWhite, 0, -1, 1, 0, 0);  // bottom right
    const View v(s, w, h);
    const dvec2 lo = v.project({-1, 1, 0}), hi = v.project({1, -1, 0});
    for (int aa : {1, 3}) {
        const sr::Image img = softgra(m, s, w, h, soft_opts(Shading::Flat, aa));
        EXPECT_EQ(bad_pixels(img), 0);
        if (aa == 3) {
            // The middle pixel's 9 samples: the middle one goes to the bottom-right square.
            const glm::vec3 want = (glm::vec3(1, 0, 0) * 1.0f + glm::vec3(0, 1, 0) * 2.0f + glm::vec3(0, 0, 1) * 2.0f +
                                    glm::vec3(1, 1, 1) * 4.0f) / 9.0f;
            EXPECT_NEAR(img.at(mx, my).r, want.r, 1e-6);
            EXPECT_NEAR(img.at(mx, my).g, want.g, 1e-6);
            EXPECT_NEAR(img.at(mx, my).b, want.b, 1e-6);
            continue;
        }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double xc = x + 0.5, yc = y + 0.5;
                glm::vec3 want(0.0f);
                if (xc >= lo.x && xc < hi.x && yc >= lo.y && yc < hi.y) {
                    const bool right = x >= mx, below = y >= my;
                    want = right ? (below ? glm::vec3(1) : glm::vec3(0, 1, 0)) : (below ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0));
                }
                EXPECT_EQ(img.at(x, y), want) << x << "," << y;
            }
    }
}

TEST(SoftgraNumerics, SharedEdgesLeaveNoCracks) {
    // A fan of 11 triangles at irregular angles around a point, tilted in depth, plus a quad
    // split along its diagonal. With ambient 1 each sample is exactly one primary colour,
    // so inside the union r + g + b = 1 and, with 3×3, 9r, 9g and 9b are whole numbers:
    // a crack would show background, a double cover would break the count.
    Mesh m;
    const Color cols[3] = {kRed, kGreen, kBlue};
    const dvec3 centre(0.13, -0.07, 0.2);
    const int n = 11;
    std::vector<double> weight;
    Lcg rng(7);
    double total = 0;
    for (int i = 0; i < n; ++i) total += weight.emplace_back(0.6 + 0.8 * rng.next());
    std::vector<dvec3> rim;
    double a = 0;
    for (int i = 0; i < n; ++i) {
        rim.push_back({1.3 * std::cos(a), 1.1 * std::sin(a), 0.4 * std::cos(a + 1)});
        a += 2 * M_PI * weight[i] / total;
    }
    for (int i = 0; i < n; ++i) m.poly(cols[i % 3], {centre, rim[i], rim[(i + 1) % n]});
    Params s = unlit({0.3, 0.4, 5});
    const int w = 64, h = 48;
    const View v(s, w, h);
    for (int ss : {1, 3}) {
        const sr::Image img = softgra(m, s, w, h, soft_opts(Shading::Flat, ss));
        int inside_pixels = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                bool all_in = true;
                for (double dy : {0.0, 1.0})
                    for (double dx : {0.0, 1.0}) {
                        // All of the pixel inside the fan (its corners and centre).
                        long k;
                        ray_sample(m, s, v, x + dx, y + dy, false, &k);
                        all_in = all_in && k >= 0;
                    }
                long k;
                ray_sample(m, s, v, x + 0.5, y + 0.5, false, &k);
                if (!all_in || k < 0) continue;
                ++inside_pixels;
                const glm::vec3 p = img.at(x, y);
                EXPECT_NEAR(p.r + p.g + p.b, 1.0, 1e-5) << x << "," << y;
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c] * ss * ss, std::round(p[c] * ss * ss), 1e-4) << x << "," << y;
            }
        EXPECT_GT(inside_pixels, 500);
    }
}

TEST(SoftgraNumerics, ManyPolygonsInOneBandEachCoverTheirOwnPixels) {
    // Columns one pixel wide of rectangles 1 to 7 pixels tall (by column), each column's
    // starting at its own row, each rectangle of its own colour: 1,024 × 16 pixels, two
    // bands, some 2,000 live edges at every row and some 1,000 entering. A band drops the
    // edges of the polygons that have left (kept from its start they would be megabytes at
    // 1M polygons), so this runs through that several times within each band, with
    // polygons active across it. Each pixel's centre lies inside one rectangle only: with
    // ambient 1 it shows that rectangle's colour exactly, under 3×3 super sampling too. An
    // edge taken from another polygon would show.
    const int w = 1024, h = 16;
    Params s = unlit();
    Mesh m;
    auto tall = [](int x) { return 1 + x * 5 % 7; };
    auto colour = [](int x, int k) { return rgb(x % 256, 16 * (x / 256) + k, 200); };
    for (int x = 0; x < w; ++x)
        for (int k = 0; k * tall(x) - x % tall(x) < h; ++k) {
            const int y0 = k * tall(x) - x % tall(x);  // rows [y0, y0 + tall), cut by the image
            const dvec3 a = at_pixel(s, w, h, x, std::min(y0 + tall(x), h)), b = at_pixel(s, w, h, x + 1, std::max(y0, 0));
            m.rect_z(colour(x, k), a.x, a.y, b.x, b.y, 0);
        }
    for (Shading sh : {Shading::Flat, Shading::Gouraud})
        for (int ss : {1, 3})
            for (int threads : {1, 2}) {
                const sr::Image img = softgra(m, s, w, h, soft_opts(sh, ss, threads));
                int wrong = 0;
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) {
                        const glm::vec3 want(colour(x, (y + x % tall(x)) / tall(x)).value);
                        wrong += glm::length(img.at(x, y) - want) > 1e-5f;
                    }
                EXPECT_EQ(wrong, 0) << "shading " << int(sh) << " ss " << ss << " threads " << threads;
            }
}

TEST(SoftgraNumerics, EachBandOfATallImageEntersItsPolygonsByTopRow) {
    // A tall image (16 × 800 pixels: 100 bands, 2,400 sample rows under 3×3) over a wall that
    // every band's list holds from row 0, and in each band two small rectangles of their own
    // colours, the lower one first in the scene. A band takes its polygons by top row, ties
    // in scene order: counting rows from the highest top where they are few, sorting the
    // polygons' (top row, index) keys where the rows far outnumber them (here from about the
    // 45th band down, under 3×3). A rectangle taken in scene order would enter after the one
    // below it and miss its first rows; every pixel shows its rectangle's colour or the wall's.
    const int w = 16, h = 800;
    Params s = unlit();
    const Color wall = rgb(90, 90, 90);
    auto lower = [](int b) { return rgb(b, 200, 40); };
    auto upper = [](int b) { return rgb(b, 40, 200); };
    Mesh m;
    auto rect = [&](const Color& c, int x0, int y0, int x1, int y1) {  // pixels [x0, x1) × [y0, y1)
        const dvec3 a = at_pixel(s, w, h, x0, y1), b = at_pixel(s, w, h, x1, y0);
        m.rect_z(c, a.x, a.y, b.x, b.y, 0);
    };
    for (int b = 0; b < h / 8; ++b) {
        rect(lower(b), 2, 8 * b + 5, 6, 8 * b + 7);
        rect(upper(b), 8, 8 * b + 1, 12, 8 * b + 3);
    }
    // The wall behind, past the image on every side (at z = -1 the view is 1.2 times wider).
    const dvec3 lo = at_pixel(s, w, h, -1, h + 1) * 1.3, hi = at_pixel(s, w, h, w + 1, -1) * 1.3;
    m.rect_z(wall, lo.x, lo.y, hi.x, hi.y, -1);
    for (int ss : {1, 3})
        for (int threads : {1, 2}) {
            const sr::Image img = softgra(m, s, w, h, soft_opts(Shading::Flat, ss, threads));
            int wrong = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const int b = y / 8, r = y % 8;
                    const Color c = x >= 2 && x < 6 && r >= 5 && r < 7     ? lower(b)
                                     : x >= 8 && x < 12 && r >= 1 && r < 3 ? upper(b)
                                                                           : wall;
                    wrong += glm::length(img.at(x, y) - glm::vec3(c.value)) > 1e-5f;
                }
            EXPECT_EQ(wrong, 0) << "ss " << ss << " threads " << threads;
        }
}

TEST(SoftgraNumerics, SuperSamplingGivesTheCoveredFraction) {
    // A white square whose left edge is at x = 10.4 and top edge at y = 6.7 (pixel units):
    // of the sample columns at 10 + 1/6, 1/2, 5/6 it covers two, of the sample rows at
    // 6 + 1/6, 1/2, 5/6 one. So column 10 is 2/3 white, row 6 is 1/3 white, and their corner
    // pixel 2/9.
    const int w = 32, h = 24;
    Params s = unlit();
    s.background = rgb(51, 102, 153);
    Mesh m;
    const dvec3 a = at_pixel(s, w, h, 10.4, 6.7), b = at_pixel(s, w, h, 40, 40);
    m.rect_z(kWhite, a.x, b.y, b.x, a.y, 0);
    const sr::Image img = softgra(m, s, w, h, soft_opts(Shading::Gouraud, 3));
    const dvec3 bg = s.background.value, c(1.0);
    auto expect = [&](int x, int y, double f) {
        EXPECT_LE(max_channel_diff(px(img, x, y), f * c + (1 - f) * bg), 1e-6) << x << "," << y << " fraction " << f;
    };
    expect(10, 6, 2.0 / 9);
    for (int y = 7; y < h; ++y) expect(10, y, 2.0 / 3);
    for (int x = 11; x < w; ++x) expect(x, 6, 1.0 / 3);
    expect(20, 15, 1.0);
    expect(9, 15, 0.0);
    expect(20, 5, 0.0);
}

TEST(SoftgraNumerics, FanVertexOnThePixelCentreIsNeverAHole) {
    // Eight triangles around a vertex on the optical axis, their edges along the axes and
    // diagonals: the middle pixel's centre is the shared vertex, the middle row and column
    // and the diagonals lie on shared edges. No pixel inside the fan is background.
    Mesh m;
    const Color cols[2] = {kRed, kGreen};
    // The rim, exactly: neighbouring triangles share these very numbers.
    const dvec3 rim[8] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}, {1, -1, 0}};
    for (int i = 0; i < 8; ++i) m.poly(cols[i % 2], {{0, 0, 0}, rim[i], rim[(i + 1) % 8]});
    Params s = unlit();
    const int w = 31, h = 31;
    const View v(s, w, h);
    const dvec2 lo = v.project({-1, 1, 0}), hi = v.project({1, -1, 0});
    for (Shading sh : {Shading::Flat, Shading::Phong}) {
        const sr::Image img = softgra(m, s, w, h, soft_opts(sh));
        EXPECT_NE(img.at(15, 15), glm::vec3(0.0f));
        for (int y = int(lo.y) + 1; y < int(hi.y); ++y)
            for (int x = int(lo.x) + 1; x < int(hi.x); ++x) {
                const glm::vec3 p = img.at(x, y);
                EXPECT_TRUE(p == glm::vec3(1, 0, 0) || p == glm::vec3(0, 1, 0)) << x << "," << y;
            }
    }
}

/// Whether image point (x, y) is inside `outline` (image points) by the even–odd rule: an
/// odd number of its edges crossing the row at y at or left of x.
bool inside(const std::vector<dvec2>& outline, double x, double y) {
    bool in = false;
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const dvec2 a = outline[i], b = outline[(i + 1) % outline.size()];
        if ((a.y <= y) == (b.y <= y)) continue;
        if (a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y) <= x) in = !in;
    }
    return in;
}

/// The distance from point p to the segment a b.
double distance(dvec2 p, dvec2 a, dvec2 b) {
    const dvec2 d = b - a;
    const double t = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(p - (a + t * d));
}

TEST(SoftgraNumerics, ConcaveAndNonMonotoneOutlines) {
    // The kernel finds a y-monotone outline's two crossings on each row by walking its two
    // chains (src/softgra/edges.h) and pairs any other outline's crossings even–odd. Each
    // outline here is taller than a band (8 pixel rows), so bands start inside its chains,
    // and every sample must be covered exactly where the even–odd rule says.
    const std::vector<std::vector<dvec2>> outlines = {
        // A U opening upward: not monotone (four crossings on the rows of its prongs).
        {{4.3, 40.7}, {20.2, 40.6}, {20.4, 5.2}, {15.3, 5.4}, {15.6, 30.1}, {9.2, 30.3}, {9.4, 5.3}, {4.1, 5.6}},
        // A zigzag: monotone but not convex, both chains of four edges.
        {{30.2, 3.3}, {52.6, 4.1}, {44.3, 14.7}, {55.2, 24.4}, {46.1, 42.6}, {31.7, 43.3}, {38.4, 25.1}, {27.6, 15.3},
         {37.2, 9.1}},
        // A T: monotone, not convex, with horizontal edges between its chains' edges.
        {{5.3, 5.2}, {45.3, 5.2}, {45.3, 12.2}, {28.4, 12.2}, {28.4, 40.2}, {20.3, 40.2}, {20.3, 12.2}, {5.3, 12.2}},
        // A pentagram: its edges cross; even–odd leaves the middle out.
        {{40.0, 6.0}, {50.58, 38.56}, {22.88, 18.44}, {57.12, 18.44}, {29.42, 38.56}},
    };
    const int w = 64, h = 48;
    Params s = unlit();
    for (std::size_t k = 0; k < outlines.size(); ++k) {
        // Moved off the tenths, on which sample centres at thirds can lie exactly.
        std::vector<dvec2> outline = outlines[k];
        for (dvec2& p : outline) p += dvec2(0.0123, 0.0057);
        std::vector<dvec3> pts;
        for (const dvec2& p : outline) pts.push_back(at_pixel(s, w, h, p.x, p.y));
        Mesh m;
        m.poly(kWhite, pts);
        for (int ss : {1, 3}) {
            const sr::Image img = softgra(m, s, w, h, soft_opts(Shading::Flat, ss));
            int covered = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    int in = 0;
                    for (int j = 0; j < ss; ++j)
                        for (int i = 0; i < ss; ++i) {
                            const dvec2 c(x + (i + 0.5) / ss, y + (j + 0.5) / ss);
                            // No sample centre so near an edge that rounding could decide.
                            for (std::size_t e = 0; e < outline.size(); ++e)
                                ASSERT_GT(distance(c, outline[e], outline[(e + 1) % outline.size()]), 1e-7)
                                    << "outline " << k << " ss " << ss << " at " << c.x << "," << c.y;
                            in += inside(outline, c.x, c.y);
                        }
                    covered += in;
                    EXPECT_NEAR(img.at(x, y).r, double(in) / (ss * ss), 1e-6)
                        << "outline " << k << " ss " << ss << " at " << x << "," << y;
                }
            EXPECT_GT(covered, 150 * ss * ss) << "outline " << k;
        }
    }
}

}  // namespace
