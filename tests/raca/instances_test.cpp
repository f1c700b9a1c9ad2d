// raca's placed-scene tracer (copies kept as matrices, --accel bvh) against the flattened
// scene's tree of spheres (--accel spheres): the same image to the bit, whatever the
// copies' transforms, and memory for the stored polygons only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <vector>

#include "sr/file/library.h"
#include "sr/file/parser.h"
#include "sr/geometry/flatten.h"
#include "sr/raca/instances.h"
#include "sr/raca/raycast.h"
#include "sr/raca/tracer.h"
#include "support/image_checks.h"
#include "support/render.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace {

using sr::raca::Accel;
using sr::raca::Antialias;

// A cube with shared vertices and a pyramid, placed by every kind of transform the format
// has: translated, rotated about each axis, scaled unevenly, mirrored (which reverses the
// corners), nested two deep, far from the origin and very small.
const char* kScene = R"(
define cube
  V1 -1 -1 -1; V2 1 -1 -1; V3 1 1 -1; V4 -1 1 -1;
  V5 -1 -1 1; V6 1 -1 1; V7 1 1 1; V8 -1 1 1;
  P #C04040 V1 V4 V3 V2; P #40C040 V5 V6 V7 V8; P #4040C0 V1 V2 V6 V5;
  P #C0C040 V4 V8 V7 V3; P #C040C0 V1 V5 V8 V4; P #40C0C0 V2 V3 V7 V6;
defend;
define pyramid
  V1 -1 0 -1; V2 1 0 -1; V3 1 0 1; V4 -1 0 1; V5 0 1.5 0;
  P #E0E0E0 V1 V2 V3 V4; P #D08030 V1 V5 V2; P #30D080 V2 V5 V3; P #8030D0 V3 V5 V4; P #D0D030 V4 V5 V1;
defend;
define pair
  call cube scale 0.5 0.5 0.5 translate -1 0 0;
  call pyramid rotate y 30 mirror x translate 1 -0.5 0;
defend;
define scene
  call cube scale 6 0.2 6 translate 0 -1.8 0;
  call pair rotate x 20 translate -2.5 0 0;
  call pair rotate z -35 scale 1 1.7 0.6 translate 2.5 0.3 0;
  call pyramid scale 0.7 0.7 0.7 rotate x -15 rotate y 70 translate 0 0.2 2;
  call cube mirror y scale 0.3 0.3 0.3 translate 0 1.6 -1.5;
  call cube scale 1e-6 1e-6 1e-6 translate 0.1 0.1 2.8;
defend;
)";

// A cube of six colours, its vertices shared.
const char* kCube = R"(
define cube
  V1 -1 -1 -1; V2 1 -1 -1; V3 1 1 -1; V4 -1 1 -1;
  V5 -1 -1 1; V6 1 -1 1; V7 1 1 1; V8 -1 1 1;
  P red V1 V4 V3 V2; P green V5 V6 V7 V8; P blue V1 V2 V6 V5;
  P yellow V4 V8 V7 V3; P magenta V1 V5 V8 V4; P cyan V2 V3 V7 V6;
defend;
)";

const char* kUser = R"(
eye 1.5 4 9
look 0 -0.4 -1
fov 45
size 64 48
light -6 8 6 0.8
light 5 3 4 0.5
ambient 0.15
kd 0.6
ks 0.35
gloss 12
shadow 0.3
)";

sr::raca::Options options(Antialias aa, Accel accel, bool smooth, int threads) {
    sr::raca::Options o = ref::raca_opts(aa, true, threads, accel);
    o.smooth = smooth;
    return o;
}

// The tracers keep a reference to their scene: one made from a temporary would dangle, so
// that does not compile (checked here at compile time).
TEST(RacaTracers, KeepTheirSceneSoATemporaryCannotBeGiven) {
    static_assert(std::is_constructible_v<sr::raca::Tracer, const sr::Scene&, sr::raca::Accel>);
    static_assert(!std::is_constructible_v<sr::raca::Tracer, sr::Scene&&, sr::raca::Accel>);
    static_assert(std::is_constructible_v<sr::raca::InstanceTracer, const sr::PlacedScene&>);
    static_assert(!std::is_constructible_v<sr::raca::InstanceTracer, sr::PlacedScene&&>);
    static_assert(!std::is_constructible_v<sr::raca::Tracer, sr::Scene&&, sr::raca::Accel, int>);
    static_assert(!std::is_constructible_v<sr::raca::InstanceTracer, sr::PlacedScene&&, int>);
    SUCCEED();
}

TEST(RacaInstances, TheSameBitsAsTheFlattenedScene) {
    const sr::PlacedScene scene = srtest::placed_from_text(kScene);
    const sr::UserSettings user = srtest::user_from_text(kUser);
    ASSERT_GT(scene.placements().size(), 8u);
    for (Antialias aa : {Antialias::None, Antialias::Adaptive})
        for (bool smooth : {false, true})
            for (int threads : {1, 2}) {
                sr::raca::Counts flat, kept;
                const sr::Image a = sr::raca::render(scene, user, 64, 48, options(aa, Accel::Spheres, smooth, 1), &flat);
                const sr::Image b = sr::raca::render(scene, user, 64, 48, options(aa, Accel::Bvh, smooth, threads), &kept);
                EXPECT_TRUE(ref::identical(a, b)) << "aa " << static_cast<int>(aa) << " smooth " << smooth << " threads " << threads;
                EXPECT_EQ(flat.work[sr::raca::Count::PrimaryRays], kept.work[sr::raca::Count::PrimaryRays]);
                EXPECT_EQ(flat.work[sr::raca::Count::ShadowRaysBlocked], kept.work[sr::raca::Count::ShadowRaysBlocked]);
                EXPECT_GT(kept.trace[sr::raca::TraceCount::InstanceEntries], 0u) << "the copies were entered";
                EXPECT_EQ(flat.trace[sr::raca::TraceCount::InstanceEntries], 0u);
            }
}

TEST(RacaInstances, ALargeObjectOfTrianglesAndQuadsHitsWhatTheFlattenedOneHits) {
    // An object of more than 65,536 polygons (built on every thread, its candidates listed
    // on them, a triangle's vertices in its candidate, a quad's read from the object): a
    // corrugated sheet of 58,480 triangles and
    // 14,960 quads (every third row; planar: bent ones are bent_polygons_test.cpp's), its
    // vertices shared, placed plainly and mirrored and
    // turned, lit so that each copy shadows the other. The flattened scene through the
    // one-level hierarchy is the reference (the paper's spheres would test every polygon).
    const std::string text =
        ref::sheet_definition("sheet", 340, 130, 0.01, [](int i, int) { return 0.05 * std::sin(i * 0.3); },
                              [](int j) { return j % 3 == 0; }) +
        "define scene\n  call sheet translate -1.7 -0.5 0;\n"
        "  call sheet mirror x rotate x 40 translate 1.7 -0.2 0.6;\ndefend;\n";
    const sr::PlacedScene scene = srtest::placed_from_text(text);
    ASSERT_GT(scene.objects()[scene.placements()[1].object].polygon_count(), 65536u);
    const sr::UserSettings user = srtest::user_from_text("eye 0 0.3 4\nlook 0 -0.05 -1\nfov 50\nsize 64 48\n"
                                                          "light 3 4 5 0.8\nlight -4 1 3 0.5\nambient 0.15\n"
                                                          "kd 0.6\nks 0.3\ngloss 10\nshadow 0.3\n");
    sr::raca::Counts flat, kept;
    const sr::Scene flattened = sr::flatten(scene);
    const sr::Image a = sr::raca::render(flattened, user, 64, 48, options(Antialias::Adaptive, Accel::Bvh, true, 1), &flat);
    const sr::Image b = sr::raca::render(scene, user, 64, 48, options(Antialias::Adaptive, Accel::Bvh, true, 2), &kept);
    EXPECT_TRUE(ref::identical(a, b));
    EXPECT_EQ(flat.work[sr::raca::Count::ShadowRaysBlocked], kept.work[sr::raca::Count::ShadowRaysBlocked]);
    EXPECT_GT(kept.work[sr::raca::Count::ShadowRaysBlocked], 0u) << "a copy shadows the other";
}

TEST(RacaInstances, TheZeroAreaPolygonsAreCountedAsFlatteningCountsThem) {
    // 20,000 triangles (more than one chunk of the count on several threads), every 7th
    // with its third corner midway between the other two; placed three times.
    std::string text = "define strip\n";
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const double x = i % 200, z = i / 200;
        const double top = i % 7 == 0 ? 0 : 1;
        text += "  V" + std::to_string(3 * i + 1) + " " + std::to_string(x) + " 0 " + std::to_string(z) + "; V" +
                std::to_string(3 * i + 2) + " " + std::to_string(x + 1) + " 0 " + std::to_string(z) + "; V" +
                std::to_string(3 * i + 3) + " " + std::to_string(x + 0.5) + " " + std::to_string(top) + " " +
                std::to_string(z) + ";\n";
        if (i % 7 == 0) text += "  V" + std::to_string(3 * i + 3) + "b " + std::to_string(x + 0.5) + " 0 " + std::to_string(z) + ";\n";
        text += "  P #808080 V" + std::to_string(3 * i + 1) + " V" + std::to_string(3 * i + 2) + " V" + std::to_string(3 * i + 3) +
                (i % 7 == 0 ? "b" : "") + ";\n";
    }
    text += "defend;\ndefine scene\n  call strip scale 0.05 0.05 0.05;\n  call strip scale 0.05 0.05 0.05 translate 0 1 0;\n"
            "  call strip mirror x scale 0.05 0.05 0.05;\ndefend;\n";
    const sr::PlacedScene scene = srtest::placed_from_text(text);
    const sr::UserSettings user = srtest::user_from_text(kUser);
    const std::uint64_t expected = 3 * ((n + 6) / 7);
    sr::raca::Counts flat;
    sr::raca::render(scene, user, 8, 6, options(Antialias::None, Accel::Spheres, false, 1), &flat);
    EXPECT_EQ(flat.degenerate_polygons, expected);
    for (int threads : {1, 2, 3}) {
        sr::raca::Counts kept;
        sr::raca::render(scene, user, 8, 6, options(Antialias::None, Accel::Bvh, false, threads), &kept);
        EXPECT_EQ(kept.degenerate_polygons, expected) << threads;
    }
}

TEST(RacaInstances, AFarAndTinyCopyIsHitWhereTheFlattenedOneIs) {
    // Copies 1e6 away and 1e-4 in size: the object-space rays and boxes must still meet
    // exactly the polygons the world-space test hits.
    const std::string text = std::string(kCube) + R"(
define scene
  call cube scale 1e-4 2e-4 1e-4 rotate y 33 translate 1e6 2e6 -1e6;
  call cube scale 3e-4 1e-4 1e-4 rotate x 21 translate 1000000.0003 2e6 -1e6;
defend;
)";
    const sr::PlacedScene scene = srtest::placed_from_text(text);
    sr::UserSettings user = srtest::user_from_text(
        "eye 1000000.0002 2000000.001 -999999.999\ndir 0 -1 -1\nfov 30\nsize 48 36\nlight 1000001 2000003 -999998 1\n");
    for (bool smooth : {false, true}) {
        const sr::Image a = sr::raca::render(scene, user, 48, 36, options(Antialias::Corners, Accel::Spheres, smooth, 1));
        const sr::Image b = sr::raca::render(scene, user, 48, 36, options(Antialias::Corners, Accel::Bvh, smooth, 1));
        EXPECT_TRUE(ref::identical(a, b)) << "smooth " << smooth;
        int lit = 0;
        for (const glm::vec3& p : b.pixels) lit += p != user.background;
        EXPECT_GT(lit, 20) << "the copies are in view";
    }
}

TEST(RacaInstances, RaysAtEdgesAndCornersFindWhatTheFlattenedSceneFinds) {
    // Rays aimed at the corners and edges of far, rotated, scaled copies (in their own
    // coordinates the faces are flat boxes, the hardest case for a box test): every ray
    // must find the polygon, and the t, that the flattened scene's tracer finds.
    const std::string text = std::string(kCube) + R"(
define scene
  call cube scale 3 0.001 2 rotate x 17 rotate y 41 translate 12345.678 -9876.5 4321;
  call cube mirror z scale 0.01 0.02 0.03 rotate z 73 translate 12346.9 -9876.5 4321.2;
  call cube scale 1e-5 1e-5 1e-5 rotate y 5 translate 12344 -9875 4322;
defend;
)";
    const sr::PlacedScene placed = srtest::placed_from_text(text);
    const sr::Scene flat = sr::flatten(placed);
    const sr::raca::Tracer spheres(flat, Accel::Spheres);
    const sr::raca::InstanceTracer instances(placed);
    std::uint64_t seed = 12345;
    auto next = [&] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(seed >> 11) * 0x1p-53;
    };
    sr::raca::TraceCounts c;
    sr::raca::PlacedPolygons memory;
    int hits = 0, rays = 0;
    for (const sr::Polygon& p : flat.polygons)
        for (std::uint32_t k = 0; k < p.count; ++k) {
            const glm::dvec3 a = flat.corner_position(p, k), b = flat.corner_position(p, (k + 1) % p.count);
            for (int r = 0; r < 200; ++r) {
                // A point on the edge (or at a corner), seen from a random place nearby.
                const double u = r < 20 ? 0.0 : next();
                const glm::dvec3 target = a + u * (b - a);
                const glm::dvec3 from = target + 2.0 * glm::dvec3(next() - 0.5, next() - 0.5, next() - 0.5) +
                                        glm::dvec3(0, 0, 0.5) * p.normal;
                const sr::Ray ray{from, target - from};
                const sr::raca::Hit want = spheres.nearest(ray, 0.0, c), got = instances.nearest(ray, 0.0, memory, c);
                ++rays;
                hits += want.polygon >= 0;
                ASSERT_EQ(want.polygon, got.polygon) << "ray " << rays;
                if (want.polygon >= 0) {
                    ASSERT_EQ(want.t, got.t) << "ray " << rays;
                }
                const bool wb = spheres.blocked(ray, 0.0, 1.0 + 1e-9, -1, c), gb = instances.blocked(ray, 0.0, 1.0 + 1e-9, -1, memory, c);
                ASSERT_EQ(wb, gb) << "shadow ray " << rays;
            }
        }
    EXPECT_GT(hits, rays / 4);
}

TEST(RacaInstances, AHundredMillionPlacedPolygonsTakeTheMemoryOfTheStoredOnes) {
    // 10^8 polygons placed from 1000 stored (a 10-by-100 sheet placed 10^5 times, five
    // levels of ten; flattened, some 12 GB): the placed scene holds the copies' matrices
    // and no placed polygon; with --accel bvh the polygon limit counts the stored polygons.
    std::string text = "define sheet\n";
    auto add = [&](std::initializer_list<std::string> parts) {
        for (const std::string& p : parts) text += p;
    };
    for (int j = 0; j <= 10; ++j)
        for (int i = 0; i <= 100; ++i)
            add({"  V", std::to_string(j * 101 + i), " ", std::to_string(i * 0.01), " 0 ", std::to_string(j * 0.01), ";\n"});
    for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 100; ++i) {
            auto v = [&](int a, int b) { return std::string(" V") + std::to_string((j + b) * 101 + i + a); };
            add({"  P #80C080", v(0, 0), v(0, 1), v(1, 1), v(1, 0), ";\n"});
        }
    text += "defend;\n";
    std::string inner = "sheet";
    for (int level = 1; level <= 5; ++level) {
        const std::string name = "l" + std::to_string(level);
        add({"define ", name, "\n"});
        for (int k = 0; k < 10; ++k) add({"  call ", inner, " translate 0 ", std::to_string(-0.001 * k), " 0;\n"});
        text += "defend;\n";
        inner = name;
    }
    sr::Limits limits;
    limits.max_polygons = 10'000;  // stored: 1000
    sr::ObjectLibrary lib(limits);
    sr::parse_object_text(text, "sheets.obj", lib);
    const sr::PlacedScene scene(lib, sr::PlacedScene::PolygonLimit::Stored);
    EXPECT_EQ(scene.placed_polygons(), 100'000'000u);
    EXPECT_EQ(scene.stored_polygons(), 1000u);
    const sr::UserSettings user = srtest::user_from_text("eye 0.5 0.2 0.05\ndir 0 -1 -0.001\nfov 20\nsize 16 12\nlight 0.5 3 0.5 1\n");
    sr::raca::Counts counts;
    const sr::Image img = sr::raca::render(scene, user, 16, 12, options(Antialias::None, Accel::Bvh, false, 1), &counts);
    EXPECT_EQ(counts.work[sr::raca::Count::PrimaryRays], 16u * 12u);
    int sheet = 0;
    for (const glm::vec3& p : img.pixels) sheet += p.g > p.r;
    EXPECT_EQ(sheet, 16 * 12) << "the sheet fills the view";
    // The same scene counted as placed polygons is over the limit.
    EXPECT_THROW(sr::PlacedScene(lib, sr::PlacedScene::PolygonLimit::Placed), sr::InputError);
}

TEST(RacaInstances, TheWorkersMemoryHoldsWhatPlacingAnewGives) {
    // A triangle, a quad and a 10-gon (too wide for a slot) placed 300 times, some copies
    // mirrored: 900 polygons through 512 slots, asked in random order, with and without
    // their plane, between rays and packets that fill the slots through the walks (which
    // read a triangle's corners from the hierarchy's candidates, another polygon's from the
    // object). Every answer is what a fresh memory gives, corner for corner.
    std::string text = "define shape\n  V1 0 0 0; V2 1 0 0; V3 1 1 0.2; V4 0 1 0.1;\n";
    for (int k = 0; k < 10; ++k)
        text += "  V" + std::to_string(10 + k) + " " + std::to_string(std::cos(k * 0.628) + 3) + " " +
                std::to_string(std::sin(k * 0.628)) + " " + std::to_string(0.05 * k) + ";\n";
    text += "  P red V1 V2 V3; P green V1 V2 V3 V4; P blue";
    for (int k = 0; k < 10; ++k) text += " V" + std::to_string(10 + k);
    text += ";\ndefend;\ndefine scene\n";
    for (int i = 0; i < 300; ++i)
        text += "  call shape" + std::string(i % 3 == 0 ? " mirror x" : "") + " rotate z " + std::to_string(i) +
                " translate " + std::to_string(i % 17) + " " + std::to_string(i / 17) + " 0;\n";
    text += "defend;\n";
    sr::ObjectLibrary lib{sr::Limits{}};
    sr::parse_object_text(text, "shapes.obj", lib);
    const sr::PlacedScene scene(lib, sr::PlacedScene::PolygonLimit::Stored);
    const sr::raca::InstanceTracer tracer(scene);
    std::vector<std::uint32_t> copies;  // the placements of the shape (the scene's own has no polygon)
    for (std::uint32_t i = 0; i < scene.placements().size(); ++i)
        if (scene.objects()[scene.placements()[i].object].polygon_count() == 3) copies.push_back(i);
    ASSERT_EQ(copies.size(), 300u);
    sr::raca::PlacedPolygons memory;
    std::mt19937 rng(17);
    std::uniform_int_distribution<std::uint32_t> placement(0, 299), local(0, 2), coin(0, 1);
    std::uniform_real_distribution<double> across(-2.0, 22.0);
    sr::raca::TraceCounts counts;
    std::uint64_t hits = 0;
    for (int q = 0; q < 20000; ++q) {
        if (q % 4 == 0) {  // a ray down onto the copies, or a row of 8 as a packet
            const glm::dvec3 o(across(rng), across(rng) - 1.0, 5.0), d(0.01, 0.02, -1.0);
            if (coin(rng)) {
                hits += tracer.nearest(sr::Ray{o, d}, 0.0, memory, counts).polygon >= 0;
            } else {
                sr::Ray row[8];
                sr::raca::Hit found[8];
                for (int k = 0; k < 8; ++k) row[k] = sr::Ray{o + glm::dvec3(0.03 * k, 0, 0), d};
                tracer.nearest(row, 8, 0.0, found, memory, counts);
                for (const sr::raca::Hit& h : found) hits += h.polygon >= 0;
            }
        }
        const std::uint32_t pl = copies[placement(rng)], k = local(rng);
        const bool plane = coin(rng);
        const sr::raca::PlacedPolygons::Polygon& got = tracer.placed(pl, k, plane, memory);
        sr::raca::PlacedPolygons fresh;
        const sr::raca::PlacedPolygons::Polygon& want = tracer.placed(pl, k, true, fresh);
        ASSERT_EQ(got.count, want.count) << q;
        ASSERT_EQ(got.count, k == 0 ? 3u : k == 1 ? 4u : 10u);
        for (std::uint32_t c = 0; c < got.count; ++c) ASSERT_EQ(got.corners[c], want.corners[c]) << q << " corner " << c;
        if (plane) {
            ASSERT_TRUE(got.planed) << q;
            ASSERT_EQ(got.normal, want.normal) << q;
            ASSERT_EQ(got.offset, want.offset) << q;
            ASSERT_NE(got.normal, glm::dvec3(0.0)) << q;
        }
    }
    EXPECT_GT(hits, 1000u) << "the rays met the copies";
    EXPECT_GT(counts[sr::raca::TraceCount::PolygonTests], hits);
}

// Packets of neighbouring rays walk the hierarchies together (the corner grid's rows): each
// ray must meet what it meets alone, polygon and t to the bit, whether its packet stays
// together (coherent rows), splits in a copy whose rotation turns the rays apart, is
// refused (random directions, a flat axis) or is short.
TEST(RacaPackets, EveryRayOfAPacketHitsWhatItHitsAlone) {
    const sr::PlacedScene scene = srtest::placed_from_text(std::string(kScene) + R"(
define rows
  call scene;
  call cube scale 0.4 0.4 0.4 rotate z 45 rotate x 45 translate 0 0.5 4.2;
defend;
)");
    const sr::raca::InstanceTracer tracer(scene);
    sr::raca::PlacedPolygons alone, together;
    sr::raca::TraceCounts c;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1, 1);
    int packets = 0, hits = 0, rays = 0, segments_blocked = 0;
    auto check = [&](const sr::Ray* r, unsigned n) {
        sr::raca::Hit got[sr::raca::kPacketRays];
        tracer.nearest(r, n, 0.0, got, together, c);
        double tmax[sr::raca::kPacketRays];
        std::int64_t skip[sr::raca::kPacketRays];
        bool blocked[sr::raca::kPacketRays];
        for (unsigned k = 0; k < n; ++k) {
            const sr::raca::Hit want = tracer.nearest(r[k], 0.0, alone, c);
            ASSERT_EQ(want.polygon, got[k].polygon) << "packet " << packets << " ray " << k;
            ASSERT_EQ(want.t, got[k].t) << "packet " << packets << " ray " << k;
            hits += want.polygon >= 0;
            // As segments: some end before their hit, some skip it (a shadow ray's own polygon).
            tmax[k] = k % 2 == 0 ? 1.0 : want.t * 0.999;
            skip[k] = k % 3 == 0 ? want.polygon : -1;
        }
        tracer.blocked(r, n, 0.0, tmax, skip, blocked, together, c);
        for (unsigned k = 0; k < n; ++k) {
            ASSERT_EQ(tracer.blocked(r[k], 0.0, tmax[k], skip[k], alone, c), blocked[k])
                << "packet " << packets << " segment " << k << " of " << n << " tmax " << tmax[k] << " skip " << skip[k]
                << " hit " << got[k].polygon << " t " << got[k].t << " o " << r[k].origin.x << " " << r[k].origin.y << " " << r[k].origin.z
                << " d " << r[k].direction.x << " " << r[k].direction.y << " " << r[k].direction.z;
            segments_blocked += blocked[k];
        }
        ++packets;
        rays += static_cast<int>(n);
    };
    // Rows of a 400x300 view (as raca casts its corners), every packet length.
    const sr::UserSettings user = srtest::user_from_text(kUser);
    const sr::Camera cam(user, 400, 300);
    for (int y = 0; y <= 300; y += 3)
        for (int x = 0, n = 1 + y % 8; x <= 400; x += n) {
            sr::Ray r[sr::raca::kPacketRays];
            const unsigned m = static_cast<unsigned>(std::min(n, 401 - x));
            for (unsigned k = 0; k < m; ++k) r[k] = cam.ray(x + static_cast<int>(k), y);
            check(r, m);
        }
    EXPECT_GT(hits, rays / 3) << "the scene fills the view";
    // Bundles aimed at the rotated cube from all around (some straddle an axis there), and
    // packets of random rays, some with a flat axis.
    for (int b = 0; b < 3000; ++b) {
        const glm::dvec3 target(unit(rng) * 0.4, 0.5 + unit(rng) * 0.4, 4.2 + unit(rng) * 0.4);
        const glm::dvec3 from = target + 5.0 * glm::dvec3(unit(rng), unit(rng), unit(rng));
        const double spread = b % 3 == 0 ? 1.0 : 0.02;
        sr::Ray r[sr::raca::kPacketRays];
        for (auto& ray : r) {
            ray = {from, target - from + spread * glm::dvec3(unit(rng), unit(rng), unit(rng))};
            if (b % 7 == 0) ray.direction.y = 0;
        }
        check(r, sr::raca::kPacketRays);
    }
    // Shadow rays: from neighbouring points of the floor to one light, as raca casts them.
    for (int b = 0; b < 2000; ++b) {
        const glm::dvec3 light(unit(rng) * 4, 3 + unit(rng), unit(rng) * 4), corner(unit(rng) * 5, -1.59, unit(rng) * 5);
        sr::Ray r[sr::raca::kPacketRays];
        for (unsigned k = 0; k < sr::raca::kPacketRays; ++k) {
            const glm::dvec3 from = corner + glm::dvec3(0.01 * k, 0, 0.003 * k);
            r[k] = {from, light - from};
        }
        check(r, 1 + static_cast<unsigned>(b) % sr::raca::kPacketRays);
    }
    EXPECT_GT(segments_blocked, 1000) << "blocked segments were tried";
}

}  // namespace
