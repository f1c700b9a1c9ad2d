// The crease angle (docs/user-file.md, `crease`): one rule for the smooth normals of
// softgra's Gouraud and Phong and raca's interpolated normals, both of raca's hierarchies.
// A mesh whose polygons share their vertices, with a crease below its edges' angles,
// renders bit for bit as the same polygons made apart; 180 is the paper's rule; an angle
// that every edge is within takes the per-corner path and still makes the paper's bits.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;

constexpr int kW = 96, kH = 72;

/// One way of rendering smooth normals.
struct Renderer {
    const char* name;  ///< as a file name
    std::function<sr::Image(const sr::PlacedScene&, const sr::UserSettings&)> render;
};

std::vector<Renderer> smooth_renderers() {
    auto softgra = [](sr::softgra::Shading shading) {
        return [shading](const sr::PlacedScene& s, const sr::UserSettings& u) {
            return sr::softgra::render(s, u, kW, kH, soft_opts(shading, 3));
        };
    };
    auto raca = [](sr::raca::Accel accel) {
        return [accel](const sr::PlacedScene& s, const sr::UserSettings& u) {
            sr::raca::Options o = raca_opts(sr::raca::Antialias::Adaptive, true, 1, accel);
            o.smooth = true;
            return sr::raca::render(s, u, kW, kH, o);
        };
    };
    return {{"softgra_gouraud", softgra(sr::softgra::Shading::Gouraud)},
            {"softgra_phong", softgra(sr::softgra::Shading::Phong)},
            {"raca_interpolated_bvh", raca(sr::raca::Accel::Bvh)},
            {"raca_interpolated_spheres", raca(sr::raca::Accel::Spheres)}};
}

/// `r` on object-file text `scene` seen with `view`, plus the user-file lines `extra`.
sr::Image render(const Renderer& r, const std::string& scene, const Params& view, const std::string& extra = "") {
    const sr::PlacedScene placed = srtest::placed_from_text(scene);
    const sr::UserSettings user = srtest::user_from_text(view.text() + extra);
    return no_fp_exceptions([&] { return r.render(placed, user); });
}

// The cube on the checkerboard, its faces sharing the cube's 8 corners and the floor's
// squares sharing theirs: at 30 degrees no two faces of the cube average (they meet at 90),
// the coplanar squares do (their normals are the same), so the image is the one of the
// separate polygons.
TEST(Crease, ASharedVertexCubeWithACreaseIsTheCubeOfSeparateFaces) {
    const Mesh m = cube_on_checker();
    const Params view = cube_on_checker_view();
    for (const Renderer& r : smooth_renderers()) {
        SCOPED_TRACE(r.name);
        const sr::Image apart = render(r, m.text(), view);
        const sr::Image soft = render(r, m.shared_text(), view);
        EXPECT_FALSE(identical(soft, apart)) << "shared vertices must round the cube without a crease";
        EXPECT_TRUE(identical(render(r, m.shared_text(), view, "crease 30\n"), apart));
        EXPECT_TRUE(identical(render(r, m.text(), view, "crease 30\n"), apart));  // nothing to split
        dump(std::string("crease_cube_") + r.name, soft);
    }
}

// 180 degrees lets every polygon in: the paper's rule, the same bits. So does an angle
// wider than any edge of a smooth globe (the per-corner path, which sums the same normals
// in the same order); one narrower than its edges makes it faceted.
TEST(Crease, AnAngleEveryEdgeIsWithinIsThePapersRule) {
    const Mesh cube = cube_on_checker(), ball = globe({0, 0.8, 0}, 1.6, 8, 16, rgb(200, 180, 90));
    const Params view = cube_on_checker_view();
    for (const Renderer& r : smooth_renderers()) {
        SCOPED_TRACE(r.name);
        const sr::Image cube_paper = render(r, cube.shared_text(), view);
        EXPECT_TRUE(identical(render(r, cube.shared_text(), view, "crease 180\n"), cube_paper));
        const sr::Image ball_paper = render(r, ball.shared_text(), view);
        EXPECT_TRUE(identical(render(r, ball.shared_text(), view, "crease 179\n"), ball_paper));
        // Its polygons sharing a vertex are at most some 32 degrees apart, the pole's fans 4.4.
        EXPECT_TRUE(identical(render(r, ball.shared_text(), view, "crease 40\n"), ball_paper));
        const sr::Image faceted = render(r, ball.shared_text(), view, "crease 2\n");
        EXPECT_FALSE(identical(faceted, ball_paper));
        EXPECT_TRUE(identical(faceted, render(r, ball.text(), view)));
        dump(std::string("crease_globe_") + r.name, ball_paper);
        dump(std::string("crease_globe_faceted_") + r.name, faceted);
    }
}

}  // namespace
