// sr-micro: Google Benchmark micro-benchmarks of the hot loops, on tiny in-memory scenes:
// ray–sphere culling, ray–polygon tests and shadow rays through sr::raca::Tracer (both
// culling modes), and softgra's scan conversion (edge stepping and span filling) as a whole.
// Run: build/bin/sr-micro [--benchmark_filter=REGEX] [--benchmark_min_time=0.2]
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "sr/raca/raycast.h"
#include "sr/geometry/flatten.h"
#include "sr/file/parser.h"
#include "sr/raca/tracer.h"
#include "sr/file/library.h"
#include "sr/file/user_file.h"
#include "sr/softgra/scanline.h"

namespace {

sr::Scene scene_from(const std::string& text) {
    sr::ObjectLibrary lib;
    sr::parse_object_text(text, "<micro>", lib);
    return sr::flatten(lib);
}

sr::PlacedScene placed_from(const std::string& text) {
    sr::ObjectLibrary lib;
    sr::parse_object_text(text, "<micro>", lib);
    return sr::PlacedScene(lib, sr::PlacedScene::PolygonLimit::Placed);
}

/// A regular n-gon of radius 1 in the z = 0 plane, facing +z.
std::string ngon(int n) {
    std::ostringstream s;
    s << "define poly\n";
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        s << "  V" << i << " " << std::cos(a) << " " << std::sin(a) << " 0;\n";
    }
    s << "  P white";
    for (int i = 0; i < n; ++i) s << " V" << i;
    s << ";\ndefend;\n";
    return s.str();
}

/// A torus (ring radius R, tube r, nu × nv quads) about the y axis, and optionally a
/// checkerboard floor of nf × nf squares below it: the benchmark scenes in miniature.
std::string torus_scene(int nu, int nv, int nf) {
    std::ostringstream s;
    s.precision(17);
    const double R = 1.0, r = 0.35;
    s << "define torus\n";
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
            s << "  V" << i << "_" << j << " " << (R + r * std::cos(v)) * std::cos(u) << " " << r * std::sin(v) << " "
              << -(R + r * std::cos(v)) * std::sin(u) << ";\n";
        }
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const int i1 = (i + 1) % nu, j1 = (j + 1) % nv;
            s << "  P #C04030 V" << i << "_" << j << " V" << i1 << "_" << j << " V" << i1 << "_" << j1 << " V" << i
              << "_" << j1 << ";\n";
        }
    s << "defend;\n";
    if (nf > 0) {
        s << "define floor\n";
        for (int i = 0; i <= nf; ++i)
            for (int j = 0; j <= nf; ++j)
                s << "  V" << i << "_" << j << " " << -2.0 + 4.0 * i / nf << " 0 " << -2.0 + 4.0 * j / nf << ";\n";
        for (int i = 0; i < nf; ++i)
            for (int j = 0; j < nf; ++j)
                s << "  P " << ((i + j) % 2 ? "black" : "white") << " V" << i << "_" << j << " V" << i << "_" << j + 1
                  << " V" << i + 1 << "_" << j + 1 << " V" << i + 1 << "_" << j << ";\n";
        s << "defend;\n";
    }
    s << "define scene\n  call torus rotate x 30 translate 0 1 0;\n";
    if (nf > 0) s << "  call floor;\n";
    s << "defend;\n";
    return s.str();
}

sr::UserSettings small_view(int w, int h) {
    return sr::parse_user_text(
        "eye 0 3 5\nlook 0 0.6 0\nfov 40\nsize " + std::to_string(w) + " " + std::to_string(h) +
            "\nlight -3 6 4 0.7\nlight 4 5 1 0.5\nshadow 0\n",
        "<micro>");
}

sr::raca::Accel accel_of(const benchmark::State& st) {
    return st.range(0) ? sr::raca::Accel::Bvh : sr::raca::Accel::Spheres;
}

/// Rays from z = 5 toward the scene through a 64 × 64 grid over [-span, span]².
std::vector<sr::Ray> ray_grid(double span) {
    std::vector<sr::Ray> rays;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i)
            rays.push_back({{0.0, 0.0, 5.0}, {span * (i - 31.5) / 32.0 / 5.0, span * (j - 31.5) / 32.0 / 5.0, -1.0}});
    return rays;
}

// Ray–sphere: rays that miss the object's bounding sphere (the first cull of paper §4).
void BM_RaySphereMiss(benchmark::State& st) {
    const sr::Scene scene = scene_from(ngon(4));
    const sr::raca::Tracer tracer(scene, accel_of(st));
    std::vector<sr::Ray> rays = ray_grid(1.0);
    for (sr::Ray& r : rays) r.origin.x += 10.0;  // well off to the side
    sr::raca::TraceCounts c;
    for (auto _ : st)
        for (const sr::Ray& r : rays) benchmark::DoNotOptimize(tracer.nearest(r, 0.0, c));
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(rays.size()));
}
BENCHMARK(BM_RaySphereMiss)->Arg(0)->Arg(1)->ArgName("bvh");

// Ray–polygon: one n-gon filling most of the grid; args: bvh, corners.
void BM_RayPolygon(benchmark::State& st) {
    const sr::Scene scene = scene_from(ngon(static_cast<int>(st.range(1))));
    const sr::raca::Tracer tracer(scene, accel_of(st));
    const std::vector<sr::Ray> rays = ray_grid(1.0);
    sr::raca::TraceCounts c;
    for (auto _ : st)
        for (const sr::Ray& r : rays) benchmark::DoNotOptimize(tracer.nearest(r, 0.0, c));
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(rays.size()));
}
BENCHMARK(BM_RayPolygon)->ArgsProduct({{0, 1}, {3, 4, 32}})->ArgNames({"bvh", "corners"});

// Nearest hit on a 24 × 12 torus over a floor (288 + 64 polygons), rays from the eye.
void BM_NearestTorus(benchmark::State& st) {
    const sr::Scene scene = scene_from(torus_scene(24, 12, 8));
    const sr::raca::Tracer tracer(scene, accel_of(st));
    const sr::UserSettings u = small_view(64, 48);
    const sr::Camera cam(u, 64, 48);
    std::vector<sr::Ray> rays;
    for (int y = 0; y <= 48; ++y)
        for (int x = 0; x <= 64; ++x) rays.push_back(cam.ray(x, y));
    sr::raca::TraceCounts c;
    for (auto _ : st)
        for (const sr::Ray& r : rays) benchmark::DoNotOptimize(tracer.nearest(r, 0.0, c));
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(rays.size()));
}
BENCHMARK(BM_NearestTorus)->Arg(0)->Arg(1)->ArgName("bvh");

// Shadow rays: from floor points toward a light above the torus; about half are blocked.
void BM_ShadowRays(benchmark::State& st) {
    const sr::Scene scene = scene_from(torus_scene(24, 12, 8));
    const sr::raca::Tracer tracer(scene, accel_of(st));
    const glm::dvec3 light(0.3, 6.0, 0.2);
    std::vector<sr::Ray> rays;
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i) {
            const glm::dvec3 p(-1.9 + 3.8 * i / 31.0, 1e-7, -1.9 + 3.8 * j / 31.0);
            rays.push_back({p, light - p});
        }
    sr::raca::TraceCounts c;
    std::int64_t blocked = 0;
    for (auto _ : st)
        for (const sr::Ray& r : rays) blocked += tracer.blocked(r, 0.0, 1.0 - 1e-9, -1, c);
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(rays.size()));
    st.counters["blocked"] = static_cast<double>(blocked) / (st.iterations() * rays.size());
}
BENCHMARK(BM_ShadowRays)->Arg(0)->Arg(1)->ArgName("bvh");

// softgra: projection, edge set-up, edge stepping and span filling with the depth test,
// one thread, on the small scene (96 × 48 torus over a 16 × 16 floor). Args: shading
// (0 flat, 1 Gouraud, 2 Phong), supersampling (1 or 3).
void BM_SoftgraRender(benchmark::State& st) {
    const sr::PlacedScene scene = placed_from(torus_scene(96, 48, 16));
    const sr::UserSettings u = small_view(320, 240);
    sr::softgra::Options opt;
    opt.shading = static_cast<sr::softgra::Shading>(st.range(0));
    opt.supersample = static_cast<int>(st.range(1));
    opt.threads = 1;
    sr::softgra::Counts counts;
    for (auto _ : st) benchmark::DoNotOptimize(sr::softgra::render(scene, u, 320, 240, opt, &counts));
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(counts.work[sr::softgra::Count::SamplesTested]));
    st.counters["spans"] = static_cast<double>(counts.work[sr::softgra::Count::Spans]);
    st.counters["samples"] = static_cast<double>(counts.work[sr::softgra::Count::SamplesTested]);
}
BENCHMARK(BM_SoftgraRender)->ArgsProduct({{0, 1, 2}, {1, 3}})->ArgNames({"shading", "ss"})->Unit(benchmark::kMillisecond);

// raca on the same scene for scale: corner rays, shadows, adaptive AA, one thread.
void BM_RacaRender(benchmark::State& st) {
    const sr::Scene scene = scene_from(torus_scene(96, 48, 16));
    const sr::UserSettings u = small_view(320, 240);
    sr::raca::Options opt;
    opt.aa = static_cast<sr::raca::Antialias>(st.range(1));
    opt.accel = accel_of(st);
    opt.threads = 1;
    sr::raca::Counts counts;
    for (auto _ : st) benchmark::DoNotOptimize(sr::raca::render(scene, u, 320, 240, opt, &counts));
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(counts.work[sr::raca::Count::PrimaryRays] + counts.work[sr::raca::Count::ShadowRays]));
}
BENCHMARK(BM_RacaRender)
    ->Args({1, 0})
    ->Args({1, 2})
    ->Args({0, 2})
    ->ArgNames({"bvh", "aa"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
