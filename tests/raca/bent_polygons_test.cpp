// A polygon whose corners are not in one plane (a bent quad of a rippled sheet): every
// tracer must find the same hits on it — the paper's spheres, the hierarchy over the
// flattened polygons and the copies kept — so the image and the blocked shadow rays are the
// same bits whichever `--accel` renders it.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sr/geometry/flatten.h"
#include "sr/raca/raycast.h"
#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace {

using sr::raca::Accel;
using sr::raca::Antialias;

// A rippled sheet of quads, its height a wave along both axes (so no quad is planar: its
// corners lie up to some 1e-3 off its Newell plane, a tenth of a per cent of its size) with
// a row of triangles every third row, placed twice: plainly and mirrored, turned, so that
// each copy shadows the other and grazing shadow rays leave one quad past its bent
// neighbours.
std::string rippled_sheet() {
    return ref::sheet_definition("sheet", 160, 90, 0.02,
                                 [](int i, int j) { return 0.06 * std::sin(i * 0.35) * std::cos(j * 0.45); },
                                 [](int j) { return j % 3 != 2; }) +
           "define scene\n  call sheet translate -1.6 -0.5 0;\n"
           "  call sheet mirror x rotate x 40 translate 1.6 -0.2 0.6;\ndefend;\n";
}

TEST(RacaBentPolygons, EveryTracerFindsTheSameHits) {
    const sr::PlacedScene scene = srtest::placed_from_text(rippled_sheet());
    const sr::Scene flattened = sr::flatten(scene);
    const sr::UserSettings user = srtest::user_from_text("eye 0 0.3 4\nlook 0 -0.05 -1\nfov 50\nsize 96 72\n"
                                                          "light 3 4 5 0.8\nlight -4 1 3 0.5\nambient 0.15\n"
                                                          "kd 0.6\nks 0.3\ngloss 10\nshadow 0.3\n");
    for (Antialias aa : {Antialias::None, Antialias::Adaptive}) {
        sr::raca::Counts spheres, flat, kept;
        sr::raca::Options o = ref::raca_opts(aa, true, 2, Accel::Spheres);
        const sr::Image a = sr::raca::render(flattened, user, 96, 72, o, &spheres);
        o.accel = Accel::Bvh;
        const sr::Image b = sr::raca::render(flattened, user, 96, 72, o, &flat);
        const sr::Image c = sr::raca::render(scene, user, 96, 72, o, &kept);
        const auto blocked = [](const sr::raca::Counts& k) { return k.work[sr::raca::Count::ShadowRaysBlocked]; };
        EXPECT_GT(blocked(kept), 0u) << "a copy shadows the other";
        EXPECT_EQ(blocked(spheres), blocked(kept)) << "aa " << static_cast<int>(aa);
        EXPECT_EQ(blocked(flat), blocked(kept)) << "aa " << static_cast<int>(aa);
        EXPECT_TRUE(ref::identical(a, c)) << "spheres against the copies kept, aa " << static_cast<int>(aa);
        EXPECT_TRUE(ref::identical(b, c)) << "the flattened hierarchy against the copies kept, aa " << static_cast<int>(aa);
    }
}

}  // namespace
