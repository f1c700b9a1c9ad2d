// softgra against the illumination model (docs/illumination.md) computed here: flat, Gouraud and Phong
// on simple polygons, pixel by pixel.
#include <gtest/gtest.h>

#include <algorithm>

#include <glm/geometric.hpp>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;
using sr::softgra::Shading;

constexpr double kTol = 1e-5;  // float image against double reference

/// The polygon-and-plane case most tests use: a 2×2 square in z = 0 facing +z, eye on +z.
Mesh facing_square(const Color& c) {
    Mesh m;
    m.rect_z(c, -1, -1, 1, 1, 0);
    return m;
}

Params facing_view() {
    return {.eye = {0, 0, 5}, .look = {0, 0, 0}, .fov = 45,
            .ambient = 0.1, .kd = 0.6, .ks = 0.3, .gloss = 10, .background = rgb(20, 40, 60)};
}

/// Gouraud's value at image point `p`: the intensities I at the triangle's projected corners
/// q, interpolated linearly on the image (barycentric coordinates in image space).
dvec3 interpolate_on_image(const dvec2 q[3], const dvec3 I[3], const dvec2& p) {
    const double area = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (q[1].y - q[0].y);
    const double b1 = ((p.x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (p.y - q[0].y)) / area;
    const double b2 = ((q[1].x - q[0].x) * (p.y - q[0].y) - (p.x - q[0].x) * (q[1].y - q[0].y)) / area;
    return (1 - b1 - b2) * I[0] + b1 * I[1] + b2 * I[2];
}

/// A triangle's (polygon 0 of `m`) vertex intensities by the model at its plane normal, and
/// its corners projected on a w×h image.
struct TriangleCorners {
    dvec3 I[3];
    dvec2 q[3];
};
TriangleCorners corners_of(const Mesh& m, const Params& s, int w, int h) {
    const View v(s, w, h);
    const Mesh::Poly& p = m.polys[0];
    TriangleCorners r;
    for (int k = 0; k < 3; ++k) {
        r.I[k] = shade(s, p.pts[k], p.normal, p.color.value);
        r.q[k] = v.project(p.pts[k]);
    }
    return r;
}

/// Checks every pixel whose centre is clearly inside or outside the scene's polygons against
/// `expect(x, y, hit)`; returns how many pixels were checked.
template <class Expect>
int check_pixels(const sr::Image& img, const Mesh& m, const Params& s, Expect&& expect, double tol = kTol) {
    return compare_centres_with(img, m, s, false, tol, [&](int x, int y, const Hit& h) {
               return h.poly < 0 ? s.background.value : dvec3(expect(x, y, h));
           }).checked;
}

TEST(SoftgraShading, FlatSquareLitFromTheEye) {
    const Mesh m = facing_square(rgb(204, 136, 68));
    Params s = facing_view();
    s.lights = {{{0, 0, 5}, 0.8}};  // the light at the eye
    const sr::Image img = softgra(m, s, 40, 30, soft_opts(Shading::Flat));
    // By hand: N = L = V = +z at the centre, so L·N = R·V = 1.
    const dvec3 c = m.polys[0].color.value;
    const dvec3 by_hand = 0.1 * c + 0.8 * (0.6 * c + dvec3(0.3));
    EXPECT_LE(max_channel_diff(shade(s, {0, 0, 0}, {0, 0, 1}, c), by_hand), 1e-12);
    const int n = check_pixels(img, m, s, [&](int, int, const Hit&) { return by_hand; });
    EXPECT_GT(n, 1000);
    EXPECT_LE(max_channel_diff(px(img, 20, 15), by_hand), kTol);
    // Background pixels carry the background colour exactly.
    EXPECT_EQ(img.at(0, 0), glm::vec3(s.background.value));
    EXPECT_EQ(img.at(39, 29), glm::vec3(s.background.value));
}

TEST(SoftgraShading, FlatUsesTheVertexMean) {
    // A right triangle: its vertex mean (2/3, 2/3) is not its box centre (1, 1); a light close
    // to the plane makes the two give different intensities.
    Mesh m;
    m.poly(rgb(255, 255, 255), {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}});
    Params s = facing_view();
    s.lights = {{{-0.6, -0.6, 0.5}, 1.0}};
    const dvec3 c = m.polys[0].color.value;
    const dvec3 at_mean = shade(s, m.mean(0), {0, 0, 1}, c);
    ASSERT_GT(max_channel_diff(at_mean, shade(s, {0, 0, 0}, {0, 0, 1}, c)), 1e-2);
    const sr::Image img = softgra(m, s, 40, 40, soft_opts(Shading::Flat));
    EXPECT_GT(check_pixels(img, m, s, [&](int, int, const Hit&) { return at_mean; }), 300);
}

TEST(SoftgraShading, GouraudIsBilinearInVertexIntensitiesOnAFacingSquare) {
    // A square parallel to the image plane projects affinely, so the scan-line interpolation
    // (down the edges, then across the span) is bilinear in the vertex intensities.
    const Mesh m = facing_square(rgb(180, 200, 255));
    Params s = facing_view();
    s.lights = {{{3, 1, 4}, 0.9}};
    s.gloss = 5;
    const dvec3 c = m.polys[0].color.value;
    const dvec3 i00 = shade(s, {-1, -1, 0}, {0, 0, 1}, c), i10 = shade(s, {1, -1, 0}, {0, 0, 1}, c);
    const dvec3 i01 = shade(s, {-1, 1, 0}, {0, 0, 1}, c), i11 = shade(s, {1, 1, 0}, {0, 0, 1}, c);
    ASSERT_GT(max_channel_diff(i00, i11), 0.1);  // the test needs a real gradient
    const sr::Image img = softgra(m, s, 48, 36, soft_opts(Shading::Gouraud));
    const int n = check_pixels(img, m, s, [&](int, int, const Hit& h) {
        const double u = (h.point.x + 1) / 2, w = (h.point.y + 1) / 2;
        return glm::mix(glm::mix(i00, i10, u), glm::mix(i01, i11, u), w);
    });
    EXPECT_GT(n, 1000);
}

TEST(SoftgraShading, GouraudIsLinearInScreenSpaceOnATiltedTriangle) {
    // On a triangle the scan-line interpolation is the screen-space barycentric blend of the
    // three vertex intensities, whatever the triangle's slant.
    Mesh m;
    const std::vector<dvec3> t = {{-1.2, -0.9, -0.5}, {1.3, -0.4, 0.6}, {-0.2, 1.1, -1.0}};
    m.poly(rgb(255, 230, 200), t);
    Params s = facing_view();
    s.lights = {{{2, 2, 3}, 0.8}, {{-3, 0, 2}, 0.5, rgb(120, 160, 255)}};
    const TriangleCorners k = corners_of(m, s, 50, 40);
    const sr::Image img = softgra(m, s, 50, 40, soft_opts(Shading::Gouraud));
    const int n = check_pixels(img, m, s, [&](int x, int y, const Hit&) {
        return interpolate_on_image(k.q, k.I, dvec2(x + 0.5, y + 0.5));
    });
    EXPECT_GT(n, 300);
}

/// The barycentric coordinates of point `p` (in the triangle's plane) in triangle t, in space.
dvec3 barycentric_in_space(const std::vector<dvec3>& t, const dvec3& p) {
    const dvec3 e0 = t[1] - t[0], e1 = t[2] - t[0], d = p - t[0];
    const double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
    const double d20 = glm::dot(d, e0), d21 = glm::dot(d, e1), den = d00 * d11 - d01 * d01;
    const double b1 = (d11 * d20 - d01 * d21) / den, b2 = (d00 * d21 - d01 * d20) / den;
    return {1 - b1 - b2, b1, b2};
}

TEST(SoftgraShading, PerspectiveInterpolationIsLinearOnTheTriangleInSpace) {
    // With --interpolation perspective, Gouraud's value at a sample is the blend of the vertex
    // intensities by the barycentric coordinates of the point seen there, on the triangle in
    // space. A triangle reaching far in depth makes the two interpolations differ widely.
    Mesh m;
    const std::vector<dvec3> t = {{-1.5, -1.0, 2.0}, {1.5, -1.0, 2.0}, {0.0, -1.0, -30.0}};
    m.poly(rgb(255, 230, 200), t);
    Params s = facing_view();
    s.eye = {0, 0.2, 5};
    s.look = {0, -0.6, 0};
    s.lights = {{{0, 0, 2.5}, 0.9}, {{-3, 2, -20}, 0.5, rgb(120, 160, 255)}};
    const int w = 60, h = 50;
    const TriangleCorners k = corners_of(m, s, w, h);
    const dvec3* I = k.I;
    sr::softgra::Options o = soft_opts(Shading::Gouraud);
    o.interpolation = sr::softgra::Interpolation::Perspective;
    const sr::Image img = softgra(m, s, w, h, o);
    double apart = 0;  // how far the screen-space blend is from the expected value
    const int n = check_pixels(
        img, m, s,
        [&](int x, int y, const Hit& hit) {
            const dvec3 b = barycentric_in_space(t, hit.point);
            const dvec3 in_space = b.x * I[0] + b.y * I[1] + b.z * I[2];
            const dvec3 on_image = interpolate_on_image(k.q, I, dvec2(x + 0.5, y + 0.5));
            apart = std::max(apart, glm::length(on_image - in_space));
            return in_space;
        },
        4e-5);  // float attributes, multiplied and divided by 1/depth
    EXPECT_GT(n, 300);
    EXPECT_GT(apart, 0.05) << "the scene does not tell the two interpolations apart";
}

TEST(SoftgraShading, GouraudOfEqualVertexIntensitiesIsThatConstant) {
    // With unshared vertices every vertex normal is the plane normal; with the light at the
    // eye straight in front of a facing square, the four vertex intensities are equal by
    // symmetry, so Gouraud is that constant everywhere (where flat gives the centre's value).
    const Mesh m = facing_square(rgb(200, 200, 200));
    Params s = facing_view();
    s.lights = {{{0, 0, 5}, 0.7}};
    s.ks = 0;  // diffuse only: vertex and centre differ only by L·N
    const dvec3 c = m.polys[0].color.value;
    const dvec3 corner = shade(s, {1, 1, 0}, {0, 0, 1}, c);
    const sr::Image g = softgra(m, s, 40, 30, soft_opts(Shading::Gouraud));
    // All four corners have the same intensity, so the bilinear blend is that constant.
    EXPECT_GT(check_pixels(g, m, s, [&](int, int, const Hit&) { return corner; }), 1000);
}

TEST(SoftgraShading, GouraudEqualsFlatOnUnsharedVerticesUnderADistantLight) {
    // Unshared vertices keep their plane normals; with ks = 0 and one light 1e7 away, L·N is
    // the same at every point of a polygon (to 1e-7), so the Gouraud blend of the vertex
    // intensities is the flat value everywhere — including at each polygon's vertex mean.
    const Mesh m = cube_on_checker();
    Params s = cube_on_checker_view();
    s.lights = {{dvec3(0.3, 1, 0.5) * 1e7, 0.8}};
    s.ks = 0;
    for (int ss : {1, 3}) {
        const sr::Image g = softgra(m, s, 64, 48, soft_opts(Shading::Gouraud, ss));
        const sr::Image f = softgra(m, s, 64, 48, soft_opts(Shading::Flat, ss));
        EXPECT_LE(image_diff(g, f), 1e-5) << ss;
    }
    // And the flat value is the model at the vertex mean: check one visible face per kind.
    const sr::Image f = softgra(m, s, 64, 48, soft_opts(Shading::Flat));
    EXPECT_GT(check_pixels(f, m, s, [&](int, int, const Hit& h) {
                  return shade(s, m.mean(h.poly), m.polys[h.poly].normal, m.polys[h.poly].color.value);
              }),
              1500);
}

TEST(SoftgraShading, PhongMatchesTheModelAtEverySample) {
    // A tilted square: Phong interpolates the (here constant) normal and evaluates the model at
    // each pixel's own world point: the ray-cast reference at the pixel centre.
    Mesh m;
    m.poly(rgb(230, 180, 120), {{-1.5, -1, -0.8}, {1.5, -1, 0.4}, {1.5, 1.2, 0.1}, {-1.5, 1.2, -1.1}});
    Params s = facing_view();
    s.lights = {{{1, 2, 4}, 0.9}};
    s.gloss = 30;
    s.ks = 0.4;
    const sr::Image img = softgra(m, s, 64, 48, soft_opts(Shading::Phong));
    const View v(s, 64, 48);
    const int n = check_pixels(img, m, s, [&](int x, int y, const Hit&) {
        return ray_sample(m, s, v, x + 0.5, y + 0.5, false);
    });
    EXPECT_GT(n, 1500);
    dump("softgra_phong_tilted", img);
}

TEST(SoftgraShading, PhongTwoColouredLights) {
    const Mesh m = facing_square(rgb(255, 255, 255));
    Params s = facing_view();
    s.lights = {{{-2, 1, 3}, 0.6, rgb(255, 80, 80)}, {{2, -1, 3}, 0.5, rgb(80, 120, 255)}};
    s.gloss = 15;
    const sr::Image img = softgra(m, s, 60, 40, soft_opts(Shading::Phong));
    const View v(s, 60, 40);
    EXPECT_GT(check_pixels(img, m, s, [&](int x, int y, const Hit&) {
                  return ray_sample(m, s, v, x + 0.5, y + 0.5, false);
              }),
              1000);
    // Both lights matter: the left half is redder than the right.
    EXPECT_GT(img.at(20, 20).r - img.at(20, 20).b, img.at(40, 20).r - img.at(40, 20).b + 0.05f);
    dump("softgra_two_lights", img);
}

TEST(SoftgraShading, PhongOnSuperSamplesIsTheMeanOfNineSamples) {
    const Mesh m = facing_square(rgb(255, 255, 255));
    Params s = facing_view();
    s.lights = {{{0.5, 0.5, 1}, 0.9}};
    s.gloss = 40;
    const sr::Image img = softgra(m, s, 24, 18, soft_opts(Shading::Phong, 3));
    const View v(s, 24, 18);
    int n = 0;
    for (int y = 0; y < 18; ++y)
        for (int x = 0; x < 24; ++x) {
            dvec3 sum(0.0);
            bool ok = true;
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < 3; ++i) {
                    const double sx = x + (i + 0.5) / 3, sy = y + (j + 0.5) / 3;
                    ok = ok && stable(m, s, v, sx, sy, false, 0.01);
                    sum += ray_sample(m, s, v, sx, sy, false);
                }
            if (!ok) continue;
            ++n;
            EXPECT_LE(max_channel_diff(px(img, x, y), sum / 9.0), kTol) << x << "," << y;
        }
    EXPECT_GT(n, 200);
}

/// The brightest pixel of an image (by channel sum).
glm::ivec2 brightest(const sr::Image& img) {
    glm::ivec2 best(0);
    float b = -1;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float v = img.at(x, y).r + img.at(x, y).g + img.at(x, y).b;
            if (v > b) {
                b = v;
                best = {x, y};
            }
        }
    return best;
}

TEST(SoftgraShading, PhongHighlightSitsAtTheMirrorPoint) {
    // With kd = 0 the only varying term is (R·V)^n, largest (1) where the eye sees the light's
    // mirror image: on the line from the eye to the light reflected in the plane.
    Params s;
    s.eye = {0, 2, 6};
    s.look = {0, 0, 0};
    s.lights = {{{1, 3, -2}, 1.0}};
    s.kd = 0;
    s.ks = 0.5;
    s.gloss = 200;
    s.ambient = 0.1;
    Mesh m;
    m.rect_y(rgb(255, 255, 255), -4, -4, 4, 4, 0);
    const dvec3 mirror(1, -3, -2);
    const double t = s.eye.y / (s.eye.y - mirror.y);
    const dvec3 spot = s.eye + t * (mirror - s.eye);  // (0.4, 0, 2.8)
    const int w = 96, h = 72;
    const dvec2 at = View(s, w, h).project(spot);
    ASSERT_TRUE(at.x > 0 && at.x < w && at.y > 0 && at.y < h);
    for (Shading sh : {Shading::Phong}) {
        const sr::Image img = softgra(m, s, w, h, soft_opts(sh));
        const glm::ivec2 b = brightest(img);
        EXPECT_LE(std::abs(b.x + 0.5 - at.x), 1.0) << "highlight at " << b.x << "," << b.y << " want " << at.x << "," << at.y;
        EXPECT_LE(std::abs(b.y + 0.5 - at.y), 1.0) << "highlight at " << b.x << "," << b.y << " want " << at.x << "," << at.y;
        dump("softgra_highlight", img);
    }
    // The same on a square facing the eye with the light beside the eye: the mirror point is
    // halfway, (1, 0.5, 0).
    Params f;
    f.eye = {0, 0, 5};
    f.look = {0, 0, 0};
    f.lights = {{{2, 1, 5}, 1.0}};
    f.kd = 0;
    f.ks = 0.5;
    f.gloss = 200;
    const sr::Image img = softgra(facing_square(rgb(255, 255, 255)), f, 80, 60, soft_opts(Shading::Phong));
    const dvec2 at2 = View(f, 80, 60).project({1, 0.5, 0});
    const glm::ivec2 b = brightest(img);
    EXPECT_LE(std::abs(b.x + 0.5 - at2.x), 1.0);
    EXPECT_LE(std::abs(b.y + 0.5 - at2.y), 1.0);
}

TEST(SoftgraShading, GouraudSmoothsSharedVertexNormals) {
    // Two triangles sharing the edge V2–V3 by vertex name, folded 90°: the shared vertices'
    // normal is the normalized sum of both plane normals (docs/illumination.md), the others keep their
    // plane normal; on a triangle Gouraud is the screen-space blend of its vertex intensities.
    const std::string obj =
        "define fold\n V1 -1 -1 0; V2 0 -1 0; V3 0 1 0; V5 0 -1 -1;\n"
        " P white V1 V2 V3;\n P white V2 V5 V3;\ndefend;\n";
    Params s = facing_view();
    s.eye = {3, 0.5, 4};
    s.look = {0, 0, -0.3};
    s.lights = {{{4, 3, 5}, 0.8}};
    const sr::PlacedScene scene = srtest::placed_from_text(obj);
    const sr::UserSettings u = srtest::user_from_text(s.text());
    const int w = 60, h = 45;
    const sr::Image img = sr::softgra::render(scene, u, w, h, soft_opts(Shading::Gouraud));
    const dvec3 fold = glm::normalize(dvec3(1, 0, 1));
    struct Tri {
        dvec3 p[3], n[3];
    };
    const Tri tris[2] = {{{{-1, -1, 0}, {0, -1, 0}, {0, 1, 0}}, {{0, 0, 1}, fold, fold}},
                         {{{0, -1, 0}, {0, -1, -1}, {0, 1, 0}}, {fold, {1, 0, 0}, fold}}};
    Mesh m;  // the same two triangles, for the visibility reference
    m.poly(rgb(255, 255, 255), {tris[0].p[0], tris[0].p[1], tris[0].p[2]});
    m.poly(rgb(255, 255, 255), {tris[1].p[0], tris[1].p[1], tris[1].p[2]});
    const View v(s, w, h);
    const int n = check_pixels(img, m, s, [&](int x, int y, const Hit& hit) {
        const Tri& t = tris[hit.poly];
        dvec2 q[3];
        dvec3 I[3];
        for (int k = 0; k < 3; ++k) {
            q[k] = v.project(t.p[k]);
            I[k] = shade(s, t.p[k], t.n[k], dvec3(1));
        }
        return interpolate_on_image(q, I, dvec2(x + 0.5, y + 0.5));
    });
    EXPECT_GT(n, 300);
    // Flat shading: one constant per triangle, the model at its vertex mean.
    const sr::Image flat = sr::softgra::render(scene, u, w, h, soft_opts(Shading::Flat));
    const dvec3 f0 = shade(s, m.mean(0), {0, 0, 1}, dvec3(1)), f1 = shade(s, m.mean(1), {1, 0, 0}, dvec3(1));
    ASSERT_GT(max_channel_diff(f0, f1), 0.05);
    EXPECT_GT(check_pixels(flat, m, s, [&](int, int, const Hit& hit) { return hit.poly == 0 ? f0 : f1; }), 300);
    dump("softgra_fold_gouraud", img);
}

}  // namespace
