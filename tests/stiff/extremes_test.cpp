// Numbers at the ends of the double range: a field of view of 1e-300°, camera vectors of
// 1e±300, polygons 1e±120 across. Each works in both renderers (checked against the
// reference model), or is refused with a located error; never a wrong image.
#include <gtest/gtest.h>

#include "support/image_checks.h"
#include "support/input_errors.h"
#include "support/render.h"
#include "support/scenes.h"

namespace {

using namespace ref;
using sr::raca::Antialias;
using sr::softgra::Shading;

/// Both renderers, several modes, against the ray-cast reference at stable pixel centres.
void expect_both_right(const Mesh& m, const Params& s, int w, int h, int min_checked, dvec3 t = dvec3(0),
                       double k = 1) {
    const sr::Image phong = softgra(m, s, w, h, soft_opts(Shading::Phong), nullptr, t, k);
    const sr::Image gouraud = softgra(m, s, w, h, soft_opts(Shading::Gouraud, 3), nullptr, t, k);
    const sr::Image none = raca(m, s, w, h, raca_opts(Antialias::None), nullptr, t, k);
    const sr::Image adaptive = raca(m, s, w, h, raca_opts(Antialias::Adaptive), nullptr, t, k);
    for (const sr::Image* img : {&phong, &gouraud, &none, &adaptive}) EXPECT_EQ(bad_pixels(*img), 0);
    // The reference sees the same scene in its own units (it has no scale to undo). softgra
    // casts no shadows: its pixels are checked wherever the polygon hit is clear.
    compare_centres(phong, m, s, false, 1e-5, "softgra phong");
    EXPECT_GE(compare_centres(none, m, s, true, 1e-5, "raca").checked, min_checked);
}

// softgra used to draw only background from fov 1e-40° down (a screen coordinate of 1e52
// overflowed single precision: NaN); now its guard band clips such polygons.
TEST(Extremes, TinyFieldsOfView) {
    const Mesh m = cube_on_checker();
    for (double fov : {1e-20, 1e-50, 1e-150, 1e-300}) {
        SCOPED_TRACE("fov " + num(fov));
        Params s = cube_on_checker_view();
        s.fov = fov;
        expect_both_right(m, s, 16, 12, 16 * 12);  // one polygon fills the view
        // The view centred on the cube's right edge (at x = 0.2 + 0.7, as the cube computes
        // it): its front face on the left, background on the right, in both.
        Params edge = s;
        edge.eye = {0.2 + 0.7, 0.7, 5};
        edge.look = {0.2 + 0.7, 0.7, 0};
        const sr::Image a = softgra(m, edge, 16, 12, soft_opts(Shading::Phong));
        const sr::Image b = raca(m, edge, 16, 12, raca_opts(Antialias::None, false));
        EXPECT_LE(image_diff(a, b), 1e-6);
        EXPECT_NE(a.at(0, 6), glm::vec3(s.background.value));
        EXPECT_EQ(a.at(15, 6), glm::vec3(s.background.value));
    }
}

// Polygons so large or small that the square of their size, or its fourth power (the
// Newell vector's length), overflows or underflows: the zero-area rule used to call a
// square scaled by 1e77 degenerate; it is the same at every scale now.
TEST(Extremes, HugeAndTinyScenes) {
    const Mesh m = cube_on_checker();
    const Params s = cube_on_checker_view();
    for (double k : {1e77, 1e120, 1e-77, 1e-120}) {
        SCOPED_TRACE("scaled by " + num(k));
        const sr::Scene scene = srtest::scene_from_text(m.text(dvec3(0), k));
        EXPECT_EQ(scene.degenerate_polygons, 0u);
        expect_both_right(m, s, 24, 18, 200, dvec3(0), k);
    }
}

// Directions need only be finite and not all zero: their size is scaled away before they
// are normalised (these were refused as zero, equal or parallel).
TEST(Extremes, CameraVectorsOfAnySize) {
    struct Case {
        const char* text;
        glm::dvec3 forward, up;
    };
    const double r = 1 / std::sqrt(2.0);
    for (const Case& c : {Case{"eye 0 0 5\ndir 0 0 -1e308\n", {0, 0, -1}, {0, 1, 0}},
                          Case{"eye 0 0 5\ndir 1e-200 0 -1e-200\n", {r, 0, -r}, {0, 1, 0}},
                          Case{"eye 0 0 5\ndir 1 0 0\nup 0 1e300 1e300\n", {1, 0, 0}, {0, r, r}},
                          Case{"eye 0 0 5\ndir 0 0 -1\nup 1e-200 1e-200 0\n", {0, 0, -1}, {r, r, 0}},
                          Case{"eye 1e140 0 0\nlook -1e140 0 0\n", {-1, 0, 0}, {0, 1, 0}}}) {
        SCOPED_TRACE(c.text);
        const sr::UserSettings u = srtest::user_from_text(c.text);
        EXPECT_NEAR(glm::distance(u.forward, c.forward), 0, 1e-15);
        EXPECT_NEAR(glm::distance(u.up, c.up), 0, 1e-15);
    }
    // A square seen along such a direction renders right in both.
    Mesh square;
    square.poly(rgb(255, 255, 255), {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
    const std::string user = "eye 0 0 5\ndir 1e-200 1e-200 -1e-198\nsize 8 6\nambient 0.5\n";
    const sr::Image a = sr::softgra::render(srtest::placed_from_text(square.text()), srtest::user_from_text(user), 8, 6,
                                            soft_opts(Shading::Flat));
    const sr::Image b = sr::raca::render(srtest::scene_from_text(square.text()), srtest::user_from_text(user), 8, 6, raca_opts(Antialias::None));
    EXPECT_EQ(a.at(4, 3).r, 0.5f);
    EXPECT_EQ(b.at(4, 3).r, 0.5f);
    // A position beyond what the renderers compute with is refused with the true reason.
    EXPECT_EQ(srtest::user_error("eye 0 0 1e155\nlook 0 0 0\n"),
              "user.txt:1:9: error: 'eye' coordinate 1e155 is beyond 1e+150, the largest the renderers compute with");
}

// Transforms and coordinates that overflow are errors where they arise (they used to be
// dropped in silence).
TEST(Extremes, OverflowingPlacementsAreErrorsAtTheCall) {
    const std::string square = "define sq V1 -1 -1 0; V2 1 -1 0; V3 1 1 0; V4 -1 1 0; P white V1 V2 V3 V4; defend;\n";
    EXPECT_EQ(srtest::object_error(square + "define scene\n  call sq scale 1e200 scale 1e200;\ndefend;\n"),
              "test.obj:3:3: error: the transforms of this call overflow a double (a factor or an offset reaches infinity)");
    EXPECT_EQ(srtest::object_error(square + "define scene\n  call sq translate 1e308 0 0 scale 10;\ndefend;\n"),
              "test.obj:3:3: error: the transforms of this call overflow a double (a factor or an offset reaches infinity)");
    EXPECT_EQ(srtest::object_error(square + "define a\n  call sq scale 1e200;\ndefend;\n"
                                               "define scene\n  call a scale 1e200;\ndefend;\n"),
              "test.obj:3:3: error: placed here, 'sq' is transformed beyond what a double holds (the transforms of "
              "the calls that lead here multiply up)");
    EXPECT_EQ(srtest::object_error(square + "define scene\n  call sq scale 1e160;\ndefend;\n"),
              "test.obj:3:3: error: placed here, vertex 'V1' of 'sq' has a coordinate of 1e+160, beyond the 1e+150 the "
              "renderers compute with");
    // The rendered object's own vertex: at the vertex (it used to be at the define).
    EXPECT_EQ(srtest::object_error("define big V1 1e308 0 0; V2 0 1e308 0; V3 0 0 1e308; P red V1 V2 V3; defend;\n"),
              "test.obj:1:12: error: vertex 'V1' of 'big' has a coordinate of 1e+308, beyond the 1e+150 the renderers "
              "compute with");
    EXPECT_EQ(srtest::object_error("define a\n  V1 0 0 0;\n  V2 1 0 0;\n  V3 0 -1e200 0;\n  P red V1 V2 V3;\ndefend;\n"),
              "test.obj:4:3: error: vertex 'V3' of 'a' has a coordinate of 1e+200, beyond the 1e+150 the renderers "
              "compute with");
    EXPECT_EQ(srtest::object_error(square + "define scene\n  call sq scale 1e149;\ndefend;\n"), "no error");
}

}  // namespace
