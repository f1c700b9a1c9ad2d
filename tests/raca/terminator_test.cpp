// raca --normals interpolated near the shadow terminator (docs/numerics.md): shadow rays
// leave from the hit point lifted toward the smooth surface the vertex normals stand for
// (Hanika, "Hacking the Shadow Terminator", Ray Tracing Gems II, 2021), so a coarse mesh
// shaded smooth is not shadowed by its own facets where that smooth surface is lit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/reference.h"
#include "support/render.h"
#include "support/test_support.h"

namespace {

using namespace ref;

/// `sphere 1 8 16` (the unit sphere's lat-long mesh, facets 22.5° across) over a floor. The
/// floor makes the scene non-convex, so shadow rays are cast; it lies below the ball and
/// every light used here, so it shadows no point of the ball.
std::string ball_on_floor() {
    const srtest::RunResult ball = srtest::run_program("sphere", "1 8 16 '#E0E0E0' --name ball");
    EXPECT_EQ(ball.status, 0) << ball.err;
    return ball.out +
           "define floor\n  Va -8 0 -8; Vb -8 0 8; Vc 8 0 8; Vd 8 0 -8;\n  P #808080 Va Vb Vc Vd;\ndefend;\n"
           "define scene\n  call ball;\n  call floor translate 0 -1.5 0;\ndefend;\n";
}

TEST(RacaTerminator, ACoarseSphereIsLitWhereTheSmoothSphereIs) {
    // Per pixel centre, the model: the ray's hit q on the true unit sphere, lit where
    // q·L > 0 (L toward the light). A pixel there comes out shadowed if it differs from the
    // same render without shadows (shadow factor 0: a shadowed light adds nothing).
    // Excused: pixels within a quarter of a facet (22.5°/4 of arc) of the true terminator,
    // and rays passing farther than 0.9 from the centre (near the silhouette a ray may miss
    // the mesh, which lies inside the sphere, and meet the floor). Without the lift,
    // shadow rays from the facets next to the terminator enter the mesh: pixels up to 14°
    // into the lit side came out shadowed (98 pixels over these lights); every such pixel
    // lies on a facet the terminator crosses, so "one facet" would excuse all of them.
    constexpr double kMarginDegrees = 22.5 / 4;
    const sr::PlacedScene scene = srtest::placed_from_text(ball_on_floor());
    const int w = 160, h = 120;
    for (const sr::raca::Accel accel : {sr::raca::Accel::Bvh, sr::raca::Accel::Spheres})
        for (const dvec3 light : {dvec3(7, 3, -2), dvec3(6, 4, 3), dvec3(6, 0.5, -4), dvec3(-6, 5, -1), dvec3(3, 7, -1)}) {
            SCOPED_TRACE(::testing::Message() << "light " << vec(light)
                                              << (accel == sr::raca::Accel::Spheres ? " spheres" : " bvh"));
            Params s;
            s.eye = {0, 0.3, 4.5};
            s.fov = 40;
            s.lights = {{light, 1.0}};
            s.ambient = 0.1;
            s.kd = 0.8;
            s.ks = 0;
            s.shadow = 0;
            const sr::UserSettings user = srtest::user_from_text(s.text());
            sr::raca::Options o = raca_opts(sr::raca::Antialias::None, true, 1, accel);
            o.smooth = true;
            const sr::Image with = no_fp_exceptions([&] { return sr::raca::render(scene, user, w, h, o); });
            o.shadows = false;
            const sr::Image without = no_fp_exceptions([&] { return sr::raca::render(scene, user, w, h, o); });
            const View v(s, w, h);
            int checked = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const dvec3 d = glm::normalize(v.dir(x + 0.5, y + 0.5));
                    const double along = glm::dot(s.eye, d);
                    const double miss = glm::length(s.eye - along * d);  // the ray's distance from the centre
                    if (miss > 0.9) continue;
                    const dvec3 q = s.eye + (-along - std::sqrt(1 - miss * miss)) * d;
                    const double lit = glm::dot(q, glm::normalize(light - q));
                    if (std::asin(std::min(lit, 1.0)) * 180 / M_PI <= kMarginDegrees) continue;
                    ++checked;
                    EXPECT_EQ(with.at(x, y), without.at(x, y)) << "shadowed at pixel " << x << "," << y << ", "
                                                               << std::asin(lit) * 180 / M_PI << "° from the terminator";
                }
            EXPECT_GT(checked, 40);  // some of the lit side is in view
        }
}

}  // namespace
