// embree_rays: raca's intersection core (sr::raca::InstanceTracer, the default, or the
// flattened scene's sr::raca::Tracer) against Embree 3 on the same rays:
// the (w+1)×(h+1) pixel-corner rays raca casts, then the shadow rays raca would cast from
// their hits toward each light. Prints `key: value` lines (rays/s of both, their ratio, how
// often the two agree) and, with --table, appends a markdown row.
//
// raca's instance tracer takes them as raca casts them: in packets of up to 8 neighbours
// of one row, and their shadow rays per light in packets from the hits of one primary
// packet. Embree gets the polygons fan-triangulated into one triangle geometry (single
// precision, as Embree stores it) and is called through its single-ray API, rtcIntersect1
// and rtcOccluded1, on the same rays in the same order, from the same worker threads and
// the same work split.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <embree3/rtcore.h>

#include "bench_util.h"
#include "sr/raca/instances.h"
#include "sr/raca/tracer.h"
#include "sr/util/parallel.h"
#include "sr/app/load.h"
#include "sr/geometry/flatten.h"

namespace {

struct ShadowRay {
    sr::Ray ray;            ///< from just off the hit point to the light: t in (0, 1 - 1e-9)
    std::int64_t skip;      ///< the polygon it starts on
};

/// The shadow ray raca casts for a primary hit toward light l, if it casts one (raycast.cpp:
/// where the light can contribute, from point + offset·n, n turned toward the eye).
void shadow_ray_for(const sr::Scene& scene, const sr::UserSettings& user, double scene_size, const sr::Ray& ray,
                    const sr::raca::Hit& hit, std::size_t l, std::vector<ShadowRay>& out) {
    if (hit.polygon < 0) return;
    const sr::Polygon& p = scene.polygons[static_cast<std::size_t>(hit.polygon)];
    const glm::dvec3 point = ray.origin + hit.t * ray.direction;
    const glm::dvec3 n = (glm::dot(p.normal, ray.direction) < 0 ? 1.0 : -1.0) * p.normal;
    const double mag = std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z)});
    const double offset = 1e-9 * scene_size + 1024 * std::numeric_limits<double>::epsilon() * mag;
    const glm::dvec3 origin = point + offset * n;
    const sr::Light& light = user.lights[l];
    if (light.intensity == 0) return;
    const glm::dvec3 to_light = light.position - point;
    const double dist = glm::length(to_light);
    if (!(dist > 0) || glm::dot(to_light / dist, n) <= 0) return;
    out.push_back({{origin, light.position - origin}, hit.polygon});
}

void embree_error(void*, RTCError code, const char* what) {
    std::fprintf(stderr, "embree error %d: %s\n", static_cast<int>(code), what ? what : "");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"embree_rays: raca's Tracer against Embree 3 on raca's corner rays and shadow rays", "embree_rays"};
    std::string obj, user_path, label, table;
    std::vector<int> size;
    int threads = 2, runs = 5;
    std::string accel_name = "instances";
    app.add_option("scene", obj, "Object file")->required();
    app.add_option("user", user_path, "User file")->required();
    app.add_option("--size", size, "Image size (default: the user file's)")->expected(2);
    app.add_option("--threads", threads, "Worker threads for both")->capture_default_str();
    app.add_option("--runs", runs, "Timed runs of each pass (median)")->capture_default_str();
    app.add_option("--accel", accel_name,
                   "Our tracer: instances (raca's: copies kept), bvh (one hierarchy over the flattened "
                   "polygons) or spheres (the paper's tree)")
        ->check(CLI::IsMember({"instances", "bvh", "spheres"}))
        ->capture_default_str();
    app.add_option("--label", label, "Scene label for --table");
    app.add_option("--table", table, "Append a markdown table row to this file");
    CLI11_PARSE(app, argc, argv);

    const std::optional<sr::SceneInput> loaded = bench::load(obj, user_path);
    if (!loaded) return 2;
    const sr::SceneInput& in = *loaded;
    const sr::Scene scene = sr::flatten(in.scene);
    const int w = size.empty() ? in.user.width : size[0], h = size.empty() ? in.user.height : size[1];
    const sr::Camera cam(in.user, w, h);
    // The scene's size as raca takes it: the sphere about the vertices' box.
    const sr::Box box = sr::box_of(scene.positions);
    const double scene_size = 0.5 * glm::length(box.hi - box.lo) + glm::length(0.5 * (box.lo + box.hi) - in.user.eye);

    // --- builds -----------------------------------------------------------------------
    double t0 = bench::now_seconds();
    std::optional<sr::raca::InstanceTracer> instances;
    std::optional<sr::raca::Tracer> flat;
    // On the threads Embree builds on (it is given them below), as raca builds.
    if (accel_name == "instances") instances.emplace(in.scene, threads);
    else flat.emplace(scene, accel_name == "bvh" ? sr::raca::Accel::Bvh : sr::raca::Accel::Spheres, threads);
    const double our_build = bench::now_seconds() - t0;
    // Each worker's memory of the placed polygons it tested (the instance tracer's).
    std::vector<sr::raca::PlacedPolygons> memory(static_cast<std::size_t>(threads));
    // raca's corner rays go in packets of neighbours along a row (raycast.cpp), the instance
    // tracer's packet walk; the flattened scene's tracers take them one by one.
    auto nearest = [&](const sr::Ray* r, unsigned n, sr::raca::Hit* hits, int wk, sr::raca::TraceCounts& c) {
        if (instances) instances->nearest(r, n, 0.0, hits, memory[wk], c);
        else
            for (unsigned k = 0; k < n; ++k) hits[k] = flat->nearest(r[k], 0.0, c);
    };
    // Their shadow rays likewise: a packet per light from the hits of one primary packet.
    auto blocked = [&](const sr::Ray* r, unsigned n, const double* tmax, const std::int64_t* skip, bool* out, int wk,
                       sr::raca::TraceCounts& c) {
        if (instances) instances->blocked(r, n, 0.0, tmax, skip, out, memory[wk], c);
        else
            for (unsigned k = 0; k < n; ++k) out[k] = flat->blocked(r[k], 0.0, tmax[k], skip[k], c);
    };

    const std::vector<bench::FanTriangle> tris = bench::fan_triangles(scene);
    const std::string config = "threads=" + std::to_string(threads);
    RTCDevice device = rtcNewDevice(config.c_str());
    if (!device) {
        std::cerr << "embree_rays: rtcNewDevice failed\n";
        return 1;
    }
    rtcSetDeviceErrorFunction(device, embree_error, nullptr);
    t0 = bench::now_seconds();
    RTCScene escene = rtcNewScene(device);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), scene.positions.size()));
    for (std::size_t i = 0; i < scene.positions.size(); ++i) {
        vb[3 * i + 0] = static_cast<float>(scene.positions[i].x);
        vb[3 * i + 1] = static_cast<float>(scene.positions[i].y);
        vb[3 * i + 2] = static_cast<float>(scene.positions[i].z);
    }
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(unsigned), tris.size()));
    for (std::size_t i = 0; i < tris.size(); ++i) {
        const sr::Polygon& p = scene.polygons[tris[i].polygon];
        ib[3 * i + 0] = scene.corners[p.first];
        ib[3 * i + 1] = scene.corners[p.first + tris[i].k1];
        ib[3 * i + 2] = scene.corners[p.first + tris[i].k1 + 1];
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(escene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(escene);
    const double embree_build = bench::now_seconds() - t0;

    // --- primary rays: the corner grid ----------------------------------------------------
    const int cw = w + 1, ch = h + 1;
    const std::size_t nprimary = static_cast<std::size_t>(cw) * ch;
    std::vector<sr::Ray> rays(nprimary);
    for (int y = 0; y < ch; ++y)
        for (int x = 0; x < cw; ++x) rays[static_cast<std::size_t>(y) * cw + x] = cam.ray(x, y);
    std::vector<sr::raca::Hit> ours(nprimary);
    std::vector<std::int64_t> theirs(nprimary);
    // One cache line per worker's counters: adjacent counters would be falsely shared.
    struct alignas(64) PaddedCounts : sr::raca::TraceCounts {};
    std::vector<PaddedCounts> counts(static_cast<std::size_t>(threads));
    constexpr std::size_t kChunk = 256;  // rays per unit of parallel work (both engines)

    auto our_primary = [&] {
        sr::parallel_chunks(nprimary, kChunk, threads, [&](std::size_t first, std::size_t end, int, int wk) {
            for (std::size_t i = first; i < end;) {
                // A packet of up to 8 neighbours, never across a row's end.
                const std::size_t row_end = (i / cw + 1) * cw;
                const unsigned n = static_cast<unsigned>(std::min({end, row_end, i + sr::raca::kPacketRays}) - i);
                nearest(&rays[i], n, &ours[i], wk, counts[wk]);
                i += n;
            }
        });
    };
    auto embree_primary = [&] {
        sr::parallel_chunks(nprimary, kChunk, threads, [&](std::size_t first, std::size_t end, int, int) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            for (std::size_t i = first; i < end; ++i) {
                RTCRayHit rh;
                rh.ray.org_x = static_cast<float>(rays[i].origin.x);
                rh.ray.org_y = static_cast<float>(rays[i].origin.y);
                rh.ray.org_z = static_cast<float>(rays[i].origin.z);
                rh.ray.dir_x = static_cast<float>(rays[i].direction.x);
                rh.ray.dir_y = static_cast<float>(rays[i].direction.y);
                rh.ray.dir_z = static_cast<float>(rays[i].direction.z);
                rh.ray.tnear = 0.0f;
                rh.ray.tfar = std::numeric_limits<float>::infinity();
                rh.ray.mask = ~0u;
                rh.ray.flags = 0;
                rh.ray.time = 0;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(escene, &ctx, &rh);
                theirs[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? std::int64_t{-1}
                                                                     : std::int64_t{tris[rh.hit.primID].polygon};
            }
        });
    };
    // Alternate the two engines run by run, so that a load change hits both alike.
    std::vector<double> t_our_primary, t_emb_primary;
    for (int r = 0; r < runs; ++r) {
        t0 = bench::now_seconds();
        our_primary();
        t_our_primary.push_back(bench::now_seconds() - t0);
        t0 = bench::now_seconds();
        embree_primary();
        t_emb_primary.push_back(bench::now_seconds() - t0);
    }
    std::size_t primary_agree = 0, primary_hits = 0, only_ours = 0, only_theirs = 0;
    for (std::size_t i = 0; i < nprimary; ++i) {
        primary_agree += ours[i].polygon == theirs[i];
        primary_hits += ours[i].polygon >= 0;
        only_ours += ours[i].polygon >= 0 && theirs[i] < 0;
        only_theirs += ours[i].polygon < 0 && theirs[i] >= 0;
    }
    sr::raca::TraceCounts primary_counts;
    for (const auto& c : counts) primary_counts += c;

    // --- shadow rays from our hits ------------------------------------------------------
    // In raca's order: per primary packet (up to 8 neighbours of a row), per light.
    std::vector<ShadowRay> shadow;
    std::vector<std::size_t> packet_start;
    for (std::size_t i = 0; i < nprimary;) {
        const std::size_t row_end = (i / cw + 1) * cw;
        const std::size_t end = std::min(row_end, i + sr::raca::kPacketRays);
        for (std::size_t l = 0; l < in.user.lights.size(); ++l) {
            const std::size_t start = shadow.size();
            for (std::size_t k = i; k < end; ++k) shadow_ray_for(scene, in.user, scene_size, rays[k], ours[k], l, shadow);
            if (shadow.size() > start) packet_start.push_back(start);
        }
        i = end;
    }
    const std::size_t nshadow = shadow.size(), npackets = packet_start.size();
    packet_start.push_back(nshadow);
    std::vector<char> our_blocked(nshadow), emb_blocked(nshadow);
    constexpr std::size_t kPacketChunk = kChunk / 8;  // shadow packets per unit of parallel work
    for (auto& c : counts) c = {};
    auto our_shadow = [&] {
        sr::parallel_chunks(npackets, kPacketChunk, threads, [&](std::size_t first, std::size_t end, int, int wk) {
            for (std::size_t q = first; q < end; ++q) {
                sr::Ray r[sr::raca::kPacketRays];
                double tmax[sr::raca::kPacketRays];
                std::int64_t skip[sr::raca::kPacketRays];
                bool out[sr::raca::kPacketRays];
                const std::size_t b = packet_start[q];
                const unsigned n = static_cast<unsigned>(packet_start[q + 1] - b);
                for (unsigned k = 0; k < n; ++k) {
                    r[k] = shadow[b + k].ray;
                    tmax[k] = 1.0 - 1e-9;
                    skip[k] = shadow[b + k].skip;
                }
                blocked(r, n, tmax, skip, out, wk, counts[wk]);
                for (unsigned k = 0; k < n; ++k) our_blocked[b + k] = out[k];
            }
        });
    };
    // Embree cannot skip one primitive without a filter callback; it starts the segment a
    // small distance off the surface instead (1e-4 of the scene's size), the usual practice.
    const double start_offset = 1e-4 * scene_size;
    auto embree_shadow = [&] {
        sr::parallel_chunks(npackets, kPacketChunk, threads, [&](std::size_t q0, std::size_t q1, int, int) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            for (std::size_t i = packet_start[q0]; i < packet_start[q1]; ++i) {
                const sr::Ray& s = shadow[i].ray;
                RTCRay r;
                r.org_x = static_cast<float>(s.origin.x);
                r.org_y = static_cast<float>(s.origin.y);
                r.org_z = static_cast<float>(s.origin.z);
                r.dir_x = static_cast<float>(s.direction.x);
                r.dir_y = static_cast<float>(s.direction.y);
                r.dir_z = static_cast<float>(s.direction.z);
                r.tnear = static_cast<float>(start_offset / glm::length(s.direction));
                r.tfar = static_cast<float>(1.0 - 1e-9);
                r.mask = ~0u;
                r.flags = 0;
                r.time = 0;
                rtcOccluded1(escene, &ctx, &r);
                emb_blocked[i] = r.tfar == -std::numeric_limits<float>::infinity();
            }
        });
    };
    std::vector<double> t_our_shadow, t_emb_shadow;
    for (int r = 0; r < runs; ++r) {
        t0 = bench::now_seconds();
        our_shadow();
        t_our_shadow.push_back(bench::now_seconds() - t0);
        t0 = bench::now_seconds();
        embree_shadow();
        t_emb_shadow.push_back(bench::now_seconds() - t0);
    }
    std::size_t shadow_agree = 0, shadow_blocked = 0;
    for (std::size_t i = 0; i < nshadow; ++i) {
        shadow_agree += our_blocked[i] == emb_blocked[i];
        shadow_blocked += our_blocked[i] != 0;
    }
    sr::raca::TraceCounts shadow_counts;
    for (const auto& c : counts) shadow_counts += c;
    rtcReleaseScene(escene);
    rtcReleaseDevice(device);

    const double our_p = bench::median(t_our_primary), emb_p = bench::median(t_emb_primary);
    const double our_s = bench::median(t_our_shadow), emb_s = bench::median(t_emb_shadow);
    const double our_prate = nprimary / our_p, emb_prate = nprimary / emb_p;
    const double our_srate = nshadow / our_s, emb_srate = nshadow / emb_s;
    const double pagree = 100.0 * primary_agree / nprimary, sagree = nshadow ? 100.0 * shadow_agree / nshadow : 100.0;
    std::printf("polygons: %zu\ntriangles: %zu\nthreads: %d\nruns: %d\naccel: %s\n", scene.polygons.size(), tris.size(),
                threads, runs, accel_name.c_str());
    std::printf("build.ours_s: %.6f\nbuild.embree_s: %.6f\n", our_build, embree_build);
    std::printf("primary.rays: %zu\nprimary.hits: %zu\nprimary.ours_s: %.6f\nprimary.embree_s: %.6f\n", nprimary,
                primary_hits, our_p, emb_p);
    std::printf("primary.ours_mrays_s: %.3f\nprimary.embree_mrays_s: %.3f\nprimary.ratio_ours_embree: %.3f\n",
                our_prate / 1e6, emb_prate / 1e6, our_prate / emb_prate);
    std::printf("primary.agree_percent: %.4f\nprimary.hit_only_ours: %zu\nprimary.hit_only_embree: %zu\n", pagree,
                only_ours, only_theirs);
    std::printf("primary.ours_ns_per_ray: %.1f\n", 1e9 * our_p * threads / nprimary);
    std::printf("primary.ours_box_tests_per_ray: %.2f\nprimary.ours_polygon_tests_per_ray: %.2f\n",
                static_cast<double>(primary_counts[sr::raca::TraceCount::BoxTests] + primary_counts[sr::raca::TraceCount::ObjectSphereTests] +
                                    primary_counts[sr::raca::TraceCount::PolygonSphereTests]) / (runs * nprimary),
                static_cast<double>(primary_counts[sr::raca::TraceCount::PolygonTests]) / (runs * nprimary));
    std::printf("shadow.rays: %zu\nshadow.blocked: %zu\nshadow.ours_s: %.6f\nshadow.embree_s: %.6f\n", nshadow,
                shadow_blocked, our_s, emb_s);
    std::printf("shadow.ours_mrays_s: %.3f\nshadow.embree_mrays_s: %.3f\nshadow.ratio_ours_embree: %.3f\n",
                our_srate / 1e6, emb_srate / 1e6, our_srate / emb_srate);
    std::printf("shadow.agree_percent: %.4f\n", sagree);
    std::printf("shadow.ours_box_tests_per_ray: %.2f\nshadow.ours_polygon_tests_per_ray: %.2f\n"
                "shadow.ours_instance_entries_per_ray: %.2f\n",
                static_cast<double>(shadow_counts[sr::raca::TraceCount::BoxTests]) / (runs * nshadow),
                static_cast<double>(shadow_counts[sr::raca::TraceCount::PolygonTests]) / (runs * nshadow),
                static_cast<double>(shadow_counts[sr::raca::TraceCount::InstanceEntries]) / (runs * nshadow));
    if (!table.empty()) {
        std::ofstream t(table, std::ios::app);
        char row[512];
        std::snprintf(row, sizeof row,
                      "| %s | %zu | %.1f / %.1f | %.2f | %.2f | %.2f | %.3f | %.2f | %.2f | %.2f | %.3f |\n",
                      label.c_str(), scene.polygons.size(), 1e3 * our_build, 1e3 * embree_build, our_prate / 1e6,
                      emb_prate / 1e6, our_prate / emb_prate, pagree, our_srate / 1e6, emb_srate / 1e6,
                      our_srate / emb_srate, sagree);
        t << row;
    }
    const bool ok = pagree >= 99.9 && sagree >= 99.9;
    if (!ok) std::fprintf(stderr, "embree_rays: agreement below 99.9%%\n");
    return ok ? 0 : 3;
}
