// Only the work a scene needs: the renderers' counters prove what was skipped.
#include <gtest/gtest.h>

#include "sr/raca/raycast.h"
#include "sr/softgra/scanline.h"
#include "support/test_support.h"

namespace {

const char* kSquare = "define sq V1 -1 -1 0; V2 1 -1 0; V3 1 1 0; V4 -1 1 0; P white V1 V2 V3 V4; defend;";

sr::raca::Counts raca_counts(const sr::Scene& s, const sr::UserSettings& u, sr::raca::Options o = {}) {
    sr::raca::Counts c;
    sr::raca::render(s, u, 32, 24, o, &c);
    return c;
}

sr::softgra::Counts softgra_counts(const std::string& scene, const sr::UserSettings& u, sr::softgra::Options o = {}) {
    sr::softgra::Counts c;
    sr::softgra::render(srtest::placed_from_text(scene), u, 32, 24, o, &c);
    return c;
}

TEST(SkippedWork, NoSpecularTermWhenKsIsZero) {
    const sr::Scene s = srtest::scene_from_text(kSquare);
    const sr::UserSettings glossy = srtest::user_from_text("eye 0 0 4\nlook 0 0 0\nlight 0 0 4 1\n");
    const sr::UserSettings matte = srtest::user_from_text("eye 0 0 4\nlook 0 0 0\nlight 0 0 4 1\nks 0\n");
    EXPECT_GT(raca_counts(s, glossy).shade[sr::ShadeCount::Specular], 0u);
    EXPECT_EQ(raca_counts(s, matte).shade[sr::ShadeCount::Specular], 0u);
    sr::softgra::Options phong;
    phong.shading = sr::softgra::Shading::Phong;
    EXPECT_GT(softgra_counts(kSquare, glossy, phong).shade[sr::ShadeCount::Specular], 0u);
    EXPECT_EQ(softgra_counts(kSquare, matte, phong).shade[sr::ShadeCount::Specular], 0u);
    EXPECT_GT(softgra_counts(kSquare, matte, phong).shade[sr::ShadeCount::Diffuse], 0u);
}

TEST(SkippedWork, NoShadowRaysForAConvexObjectAlone) {
    srtest::RunResult ball = srtest::run_program("sphere", "1 12 24");
    ASSERT_EQ(ball.status, 0);
    const sr::UserSettings u = srtest::user_from_text("eye 0 0 5\nlook 0 0 0\nlight 3 3 3 1\nlight -3 1 2 0.5\n");
    const sr::raca::Counts alone = raca_counts(srtest::scene_from_text(ball.out), u);
    EXPECT_TRUE(alone.convex_scene);
    EXPECT_EQ(alone.work[sr::raca::Count::ShadowRays], 0u);
    EXPECT_GT(alone.shadow_rays_skipped, 0u);
    // The same ball over a floor can shadow the floor: now rays are cast.
    const std::string with_floor = ball.out +
                                   "define floor V1 -4 -1 4; V2 4 -1 4; V3 4 -1 -4; V4 -4 -1 -4; P grey V1 V2 V3 V4; defend;\n"
                                   "define scene call sphere; call floor; defend;\n";
    const sr::raca::Counts floor = raca_counts(srtest::scene_from_text(with_floor), u);
    EXPECT_FALSE(floor.convex_scene);
    EXPECT_GT(floor.work[sr::raca::Count::ShadowRays], 0u);
}

// Two balls side by side, the light straight above one: neither ball can shadow the
// other (each lies outside the other's cone to the light), and neither shadows itself (it is
// convex), so no shadow ray is cast although the scene is not convex. A third, small ball
// between the light and the first one puts it back in the cone: rays are cast there, and they
// find the shadow.
TEST(SkippedWork, NoShadowRaysFromObjectsNothingCanOcclude) {
    srtest::RunResult ball = srtest::run_program("sphere", "1 12 24");
    ASSERT_EQ(ball.status, 0);
    const std::string two = ball.out + "define scene call sphere translate -3 0 0; call sphere translate 3 0 0; defend;\n";
    const sr::UserSettings u = srtest::user_from_text("eye 0 2 10\nlook 0 0 0\nlight -3 10 0 1\n");
    sr::raca::Options lit, unlit;
    unlit.shadows = false;
    sr::raca::Counts c;
    const sr::Scene scene = srtest::scene_from_text(two);
    const sr::Image img = sr::raca::render(scene, u, 48, 32, lit, &c);
    EXPECT_FALSE(c.convex_scene);
    EXPECT_EQ(c.unoccludable_pairs, 2u);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRays], 0u);
    EXPECT_GT(c.work[sr::raca::Count::ShadowRaysUnoccludable], 100u);
    EXPECT_LE(c.work[sr::raca::Count::ShadowRaysUnoccludable], c.shadow_rays_skipped);
    const sr::Image plain = sr::raca::render(scene, u, 48, 32, unlit);
    EXPECT_EQ(img.pixels, plain.pixels);  // nothing was in shadow to begin with

    const std::string three = ball.out + "define scene call sphere translate -3 0 0; call sphere translate 3 0 0;"
                                         " call sphere scale 0.5 translate -3 4 0; defend;\n";
    const sr::Scene blocked_scene = srtest::scene_from_text(three);
    const sr::Image shadowed = sr::raca::render(blocked_scene, u, 48, 32, lit, &c);
    EXPECT_EQ(c.unoccludable_pairs, 2u);  // the right ball, and the small ball itself
    EXPECT_GT(c.work[sr::raca::Count::ShadowRays], 0u);
    EXPECT_GT(c.work[sr::raca::Count::ShadowRaysBlocked], 0u);  // the left ball's top is in the small ball's shadow
    const sr::Image unshadowed = sr::raca::render(blocked_scene, u, 48, 32, unlit);
    int darker = 0;
    for (std::size_t i = 0; i < shadowed.pixels.size(); ++i) darker += shadowed.pixels[i].g < unshadowed.pixels[i].g;
    EXPECT_GT(darker, 5);
}

// More copies than one item of the analysis' parallel work (64): 130 balls in a row, far
// apart under a light high above, none in another's cone to it; a small ball over ball 100
// makes that one occludable (and is unoccludable itself). Both kinds of scene, at any thread
// count, find the same 130 pairs.
TEST(SkippedWork, TheShadowAnalysisIsTheSameOnAnyThreadCount) {
    srtest::RunResult ball = srtest::run_program("sphere", "1 6 12");
    ASSERT_EQ(ball.status, 0);
    std::string scene = ball.out + "define scene";
    for (int i = 0; i < 130; ++i) scene += " call sphere translate " + std::to_string(3 * i) + " 0 0;";
    scene += " call sphere scale 0.3 translate 300 3 0; defend;\n";
    const sr::UserSettings u = srtest::user_from_text("eye 195 40 200\nlook 195 0 0\nlight 195 100000 0 1\n");
    for (int threads : {1, 2, 5}) {
        SCOPED_TRACE(threads);
        sr::raca::Options o;
        o.threads = threads;
        sr::raca::Counts flat, placed;
        sr::raca::render(srtest::scene_from_text(scene), u, 32, 24, o, &flat);
        sr::raca::render(srtest::placed_from_text(scene), u, 32, 24, o, &placed);
        EXPECT_EQ(flat.unoccludable_pairs, 130u);
        EXPECT_EQ(placed.unoccludable_pairs, 130u);
    }
}

TEST(SkippedWork, TheInsideOfAConvexObjectIsStillShadowed) {
    srtest::RunResult ball = srtest::run_program("sphere", "1 12 24");
    ASSERT_EQ(ball.status, 0);
    // Eye inside the ball, light outside: every wall the eye sees is in the ball's shadow.
    const sr::UserSettings u = srtest::user_from_text("eye 0 0 0.5\nlook 0 0 -1\nlight 0 0 3 1\nshadow 0\nambient 0\n");
    sr::raca::Counts c;
    const sr::Image img = sr::raca::render(srtest::scene_from_text(ball.out), u, 16, 12, {}, &c);
    EXPECT_GT(c.work[sr::raca::Count::ShadowRays], 0u);
    for (const glm::vec3& p : img.pixels) EXPECT_EQ(p, glm::vec3(0.0f));
}

TEST(SkippedWork, NoShadowRaysWhenOffOrWhenTheLightIsBehind) {
    const sr::Scene s = srtest::scene_from_text(
        std::string(kSquare) + "define wall V1 -3 -3 -1; V2 3 -3 -1; V3 3 3 -1; V4 -3 3 -1; P grey V1 V2 V3 V4; defend;"
                               "define scene call sq; call wall; defend;");
    const sr::UserSettings front = srtest::user_from_text("eye 0 0 4\nlook 0 0 0\nlight 1 1 3 1\n");
    EXPECT_GT(raca_counts(s, front).work[sr::raca::Count::ShadowRays], 0u);
    sr::raca::Options off;
    off.shadows = false;
    EXPECT_EQ(raca_counts(s, front, off).work[sr::raca::Count::ShadowRays], 0u);
    // The light behind both planes: no point faces it, so no shadow ray is needed.
    const sr::UserSettings behind = srtest::user_from_text("eye 0 0 4\nlook 0 0 0\nlight 0 0 -5 1\n");
    const sr::raca::Counts c = raca_counts(s, behind);
    EXPECT_EQ(c.work[sr::raca::Count::ShadowRays], 0u);
    EXPECT_EQ(c.shade[sr::ShadeCount::Diffuse], 0u);
}

TEST(SkippedWork, NoSubdivisionWhereCornersAgree) {
    // A wall filling the view under a far light: neighbouring corners differ by far less
    // than the threshold, so no pixel is split.
    const sr::Scene s = srtest::scene_from_text(
        "define wall V1 -50 -50 0; V2 50 -50 0; V3 50 50 0; V4 -50 50 0; P white V1 V2 V3 V4; defend;");
    const sr::UserSettings u = srtest::user_from_text("eye 0 0 4\nlook 0 0 0\nlight 0 0 1000 0.5\nks 0\n");
    EXPECT_EQ(raca_counts(s, u).work[sr::raca::Count::PixelsSubdivided], 0u);
    // A square's silhouette on the background is subdivided.
    const sr::raca::Counts edge = raca_counts(srtest::scene_from_text(kSquare), u);
    EXPECT_GT(edge.work[sr::raca::Count::PixelsSubdivided], 0u);
    EXPECT_LT(edge.work[sr::raca::Count::PixelsSubdivided], 32u * 24u / 2);
}

TEST(SkippedWork, SoftgraCullsBeforeSortingAndClipsOnlyWhatCrossesTheNearPlane) {
    const std::string s =
        std::string(kSquare) +
        "define behind V1 -1 -1 9; V2 1 -1 9; V3 1 1 9; V4 -1 1 9; P red V1 V2 V3 V4; defend;"
        "define aside V1 30 -1 0; V2 32 -1 0; V3 32 1 0; V4 30 1 0; P red V1 V2 V3 V4; defend;"
        "define across V1 -1 -0.5 -2; V2 1 -0.5 -2; V3 1 -0.5 9; V4 -1 -0.5 9; P blue V1 V2 V3 V4; defend;"
        "define scene call sq; call behind; call aside; call across; defend;";
    const sr::UserSettings u = srtest::user_from_text("eye 0 0 4\nlook 0 0 0\n");
    const sr::softgra::Counts c = softgra_counts(s, u);
    EXPECT_EQ(c.work[sr::softgra::Count::PolygonsIn], 4u);
    EXPECT_EQ(c.work[sr::softgra::Count::CulledBehind], 1u);
    EXPECT_EQ(c.work[sr::softgra::Count::CulledOutside], 1u);
    EXPECT_EQ(c.work[sr::softgra::Count::Clipped], 1u);
    EXPECT_EQ(c.work[sr::softgra::Count::Drawn], 2u);
}

TEST(SkippedWork, NoPerSampleShadingInFlatOrGouraud) {
    const std::string s = kSquare;
    const sr::UserSettings u = srtest::user_from_text("eye 0 0 4\nlook 0 0 0\nlight 0 0 4 1\n");
    sr::softgra::Options o;
    o.shading = sr::softgra::Shading::Flat;
    const sr::softgra::Counts flat = softgra_counts(s, u, o);
    EXPECT_EQ(flat.work[sr::softgra::Count::SamplesShaded], 0u);
    EXPECT_EQ(flat.shade[sr::ShadeCount::Evaluations], 1u);  // once for the polygon
    o.shading = sr::softgra::Shading::Gouraud;
    const sr::softgra::Counts gouraud = softgra_counts(s, u, o);
    EXPECT_EQ(gouraud.work[sr::softgra::Count::SamplesShaded], 0u);
    EXPECT_EQ(gouraud.shade[sr::ShadeCount::Evaluations], 4u);  // once per vertex
    o.shading = sr::softgra::Shading::Phong;
    EXPECT_EQ(softgra_counts(s, u, o).work[sr::softgra::Count::SamplesShaded], softgra_counts(s, u, o).shade[sr::ShadeCount::Evaluations]);
}

}  // namespace
