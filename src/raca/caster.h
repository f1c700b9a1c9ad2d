#pragma once
/// raca's caster (paper §5): the rays of an image, their shading and shadow rays, the
/// corner grid and its adaptive refinement, for either view of the scene (views.h). The
/// library's entry points (raycast.cpp) make the view and run it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#if defined(__x86_64__)
#include <x86intrin.h>
#endif

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sr/geometry/shading.h"
#include "sr/raca/raycast.h"
#include "sr/raca/sample_cache.h"
#include "sr/util/big_array.h"
#include "sr/util/numerics.h"
#include "sr/util/parallel.h"
#include "sr/util/progress.h"
#include "unoccludable.h"
#include "views.h"

namespace sr::raca::cast {

using Clock = std::chrono::steady_clock;

inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A cheap clock for timing single samples: the time-stamp counter (a few ns to read), or
/// elsewhere the steady clock in nanoseconds; converted to seconds over the whole render.
inline std::uint64_t ticks() {
#if defined(__x86_64__)
    return __rdtsc();
#else
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count());
#endif
}

template <class View>
struct alignas(64) Worker {  // a cache line of its own: no false sharing of the counters
    Counts counts;
    SampleCache cache;  // sub-pixel samples of one row
    typename View::Scratch scratch;
    /// A packet's samples, per sample and light: the light's path there, and what became
    /// of it (Light).
    std::vector<LightPath> paths;
    std::vector<std::uint8_t> light;
};

template <class View>
class Caster {
public:
    using Worker = cast::Worker<View>;
    Caster(const View& view, const UserSettings& u, int w, int h, const Options& o)
        : view_(view), user_(u), opt_(o), cam_(u, w, h), lighting_(u), win_(o.window.or_whole(w, h)) {
        // The scene's size: the sphere about its vertices' box.
        const Box box = view.bounds();
        const glm::dvec3 centre = box.empty() ? glm::dvec3(0.0) : 0.5 * (box.lo + box.hi);
        const double radius = box.empty() ? 0.0 : 0.5 * glm::length(box.hi - box.lo);
        scene_size_ = radius + glm::length(centre - u.eye);
        // The whole scene one convex solid (or flat): nothing in it can shadow its outside.
        convex_ = view.convex_scene(numerics::kConvexTolerance * radius);
        if (opt_.shadows && !convex_) unoccludable_ = find_unoccludable(view, lighting_.lights, radius, opt_.threads);
    }

    /// The colour seen along the ray through image point (x, y).
    glm::vec3 sample(double x, double y, Worker& wr) const {
        if (!opt_.timing) return shade(x, y, wr, nullptr);
        SampleTimes& t = wr.counts.times;
        const std::uint64_t t0 = ticks();
        const glm::vec3 v = shade(x, y, wr, &t);
        t.sample += ticks() - t0;
        return v;
    }

    /// The colour seen along the ray through image point (x, y); with `times`, the time its
    /// traces take added there.
    glm::vec3 shade(double x, double y, Worker& wr, SampleTimes* times) const {
        const Ray ray = cam_.ray(x, y);
        const std::uint64_t t0 = times ? ticks() : 0;
        const Hit hit = view_.nearest(ray, wr.scratch, wr.counts.trace);
        if (times) times->primary += ticks() - t0;
        return lit(ray, hit, wr, times);
    }

    /// The pixel corners (x, y) .. (x + n - 1, y) into out[0..n), in packets of neighbours
    /// (sample_packet).
    void corner_row(int x, int y, int n, glm::vec3* out, Worker& wr) const {
        for (int i = 0; i < n; i += static_cast<int>(kPacketRays)) {
            const unsigned m = static_cast<unsigned>(std::min(n - i, static_cast<int>(kPacketRays)));
            double xs[kPacketRays], ys[kPacketRays];
            for (unsigned k = 0; k < m; ++k) {
                xs[k] = x + i + static_cast<int>(k);
                ys[k] = y;
            }
            sample_packet(xs, ys, m, out + i, wr);
        }
    }

    /// The samples at image points (xs[k], ys[k]), k < m <= kPacketRays, into out: their
    /// primary rays traced as one packet (neighbours meet mostly the same boxes), then
    /// their shadow rays toward each light as one packet, then each shaded. The same
    /// values as sample() gives each.
    void sample_packet(const double* xs, const double* ys, unsigned m, glm::vec3* out, Worker& wr) const {
        SampleTimes* times = opt_.timing ? &wr.counts.times : nullptr;
        const std::size_t lights = lighting_.lights.size();
        wr.paths.resize(kPacketRays * lights);
        wr.light.resize(kPacketRays * lights);
        Ray rays[kPacketRays];
        Hit hits[kPacketRays];
        Lit lit[kPacketRays];
        for (unsigned k = 0; k < m; ++k) rays[k] = cam_.ray(xs[k], ys[k]);
        const std::uint64_t t0 = times ? ticks() : 0;
        view_.nearest(rays, m, hits, wr.scratch, wr.counts.trace);
        const std::uint64_t t1 = times ? ticks() : 0;
        if (times) times->primary += t1 - t0;
        for (unsigned k = 0; k < m; ++k) prepare(rays[k], hits[k], wr, lit[k]);
        // Per light, the shadow rays of the samples it can light, as one packet.
        for (std::size_t l = 0; l < lights; ++l) {
            Ray srays[kPacketRays];
            double tmax[kPacketRays];
            std::int64_t skip[kPacketRays];
            bool blocked[kPacketRays];
            unsigned of[kPacketRays], count = 0;
            for (unsigned k = 0; k < m; ++k) {
                if (!lit[k].cast) continue;
                std::uint8_t& state = wr.light[k * lights + l];
                state = light_reaches(lighting_, l, lit[k].point, lit[k].n, wr.paths[k * lights + l]) ? kLit : kDark;
                if (state == kDark || !needs_ray(l, lit[k], wr)) continue;
                srays[count] = shadow_ray(l, lit[k]);
                tmax[count] = 1.0 - numerics::kShadowSegmentEnd;
                skip[count] = lit[k].polygon;
                of[count++] = k;
            }
            if (count == 0) continue;
            const std::uint64_t t2 = times ? ticks() : 0;
            view_.blocked(srays, count, tmax, skip, blocked, wr.scratch, wr.counts.trace);
            if (times) times->shadow += ticks() - t2;
            for (unsigned q = 0; q < count; ++q) {
                if (blocked[q]) wr.light[of[q] * lights + l] = kBlocked;
                wr.counts.work[Count::ShadowRaysBlocked] += blocked[q];
            }
        }
        for (unsigned k = 0; k < m; ++k) {
            const Lit& h = lit[k];
            if (!h.cast) {
                out[k] = shade_lit(h, wr, NoShadows{});
                continue;
            }
            // The lights' paths as the shadow pass made them (no light: empty vectors).
            const LightPath* paths = wr.paths.data() + k * lights;
            const std::uint8_t* state = wr.light.data() + k * lights;
            auto reach = [&](std::size_t l, LightPath& path) {
                path = paths[l];
                return state[l] != kDark;
            };
            auto shadow = [&](std::size_t l, const glm::dvec3&) { return state[l] == kBlocked ? user_.shadow : 1.0; };
            out[k] = illuminate_paths(lighting_, h.n, h.v, h.surface.color, reach, shadow, wr.counts.shade);
        }
        if (times) times->sample += ticks() - t0;
    }

    /// What a light does at a sample of a packet: it cannot contribute (light_reaches), it
    /// lights it, or its shadow ray is blocked.
    enum : std::uint8_t { kDark, kLit, kBlocked };

    /// A primary hit as shading takes it.
    struct Lit {
        bool hit = false;        ///< else the background
        bool cast = false;       ///< whether shadow rays are cast at all
        std::int64_t polygon = -1;
        Surface surface;
        glm::dvec3 point, n, v;  ///< the point, its normal toward the eye, the unit vector to the eye
        glm::dvec3 origin;       ///< where its shadow rays start
        double side = 1;         ///< 1: the polygon's front faces the eye
    };

    /// The shading of a primary hit, up to its shadow rays; counts the ray.
    void prepare(const Ray& ray, const Hit& hit, Worker& wr, Lit& out) const {
        ++wr.counts.work[Count::PrimaryRays];
        out.hit = hit.polygon >= 0;
        if (!out.hit) return;
        out.polygon = hit.polygon;
        out.surface = view_.surface(hit, wr.scratch);
        out.point = ray.origin + hit.t * ray.direction;
        // Two-sided lighting: the normal turned toward the eye.
        out.side = glm::dot(out.surface.normal, ray.direction) < 0 ? 1.0 : -1.0;
        // Where shadow rays leave from: the hit point, or with smooth normals the point
        // lifted toward the smooth surface (Hanika's terminator fix, interpolate.h).
        glm::dvec3 from = out.point;
        out.n = out.side * (opt_.smooth ? view_.smooth_normal(hit, out.point, wr.scratch,
                                                              opt_.shadows ? &from : nullptr, out.side)
                                        : out.surface.normal);
        out.v = glm::normalize(-ray.direction);
        // A convex scene cannot shadow the outside of itself: a point on its front side,
        // lit from in front of its polygon's plane, sees the light past every other plane
        // too. (Its inside, seen from an eye within, can be shadowed: rays are cast there.)
        out.cast = opt_.shadows && !lighting_.lights.empty() && !(convex_ && out.side > 0);
        if (!out.cast) return;
        // Shadow rays start a little off the surface, on the lit side, by an amount that
        // grows with the point's magnitude (its rounding error) and the scene's size.
        const double mag = std::max({std::abs(from.x), std::abs(from.y), std::abs(from.z)});
        const double offset = numerics::kShadowOffsetScene * scene_size_ + numerics::kShadowOffsetUlps * numerics::kEpsilon * mag;
        out.origin = from + offset * out.n;
    }

    /// Whether light l, which reaches the hit (light_reaches), needs a shadow ray there:
    /// not where nothing can lie between them. Counts the rays cast and spared.
    bool needs_ray(std::size_t l, const Lit& h, Worker& wr) const {
        if (h.side > 0 && !unoccludable_.empty() && unoccludable_[l * view_.groups() + h.surface.group]) {
            ++wr.counts.work[Count::ShadowRaysUnoccludable];
            return false;
        }
        ++wr.counts.work[Count::ShadowRays];
        return true;
    }

    /// The segment to light l, stopping just short of it (a light on a surface is not
    /// shadowed by that surface): t in (0, 1 - kShadowSegmentEnd).
    Ray shadow_ray(std::size_t l, const Lit& h) const { return {h.origin, lighting_.lights[l].position - h.origin}; }

    /// The colour of a prepared hit, shadow(l, to_light) giving each light's factor.
    template <class Shadow>
    glm::vec3 shade_lit(const Lit& h, Worker& wr, Shadow&& shadow) const {
        if (!h.hit) return user_.background;
        if (!h.cast) return illuminate(lighting_, h.point, h.n, h.v, h.surface.color, NoShadows{}, wr.counts.shade);
        return illuminate(lighting_, h.point, h.n, h.v, h.surface.color, shadow, wr.counts.shade);
    }

    /// The colour seen along `ray`, which meets `hit`; with `times`, the time its shadow
    /// rays take added there.
    glm::vec3 lit(const Ray& ray, const Hit& hit, Worker& wr, SampleTimes* times) const {
        Lit h;
        prepare(ray, hit, wr, h);
        return shade_lit(h, wr, [&](std::size_t l, const glm::dvec3&) {
            if (!needs_ray(l, h, wr)) return 1.0;
            const std::uint64_t t1 = times ? ticks() : 0;
            const bool blocked = view_.blocked(shadow_ray(l, h), 1.0 - numerics::kShadowSegmentEnd, h.polygon,
                                               wr.scratch, wr.counts.trace);
            if (times) times->shadow += ticks() - t1;
            if (!blocked) return 1.0;
            ++wr.counts.work[Count::ShadowRaysBlocked];
            return user_.shadow;
        });
    }

    Image run(Counts* out, std::vector<int>* depth_map) {
        const Clock::time_point start = Clock::now();
        const std::uint64_t start_ticks = ticks();
        const int threads = opt_.threads;
        std::vector<Worker> workers(static_cast<std::size_t>(std::max(1, threads)));
        // Window-relative indices i, j; image-plane positions x0 + i, y0 + j of the full image.
        const int w = win_.width(), h = win_.height(), x0 = win_.x0, y0 = win_.y0;
        // Every pixel and corner is written by the loops below: nothing is zeroed first (on
        // one thread, 9 MiB each at 1024x768, in fresh pages: measured 20-40 ms).
        Image img = Image::unfilled(w, h);
        if (depth_map) depth_map->assign(static_cast<std::size_t>(w) * h, 0);
        if (opt_.aa == Antialias::None || opt_.aa == Antialias::Grid) {
            // One ray per stratum centre: n = 1 is the pixel centre.
            const int n = opt_.aa == Antialias::None ? 1 : std::max(1, opt_.samples);
            const float norm = 1.0f / static_cast<float>(n * n);
            Progress progress("raca", static_cast<std::uint64_t>(h), opt_.progress);
            parallel_for(h, threads, [&](int j, int wk) {
                for (int i = 0; i < w; ++i) {
                    glm::vec3 sum(0.0f);
                    for (int b = 0; b < n; ++b)
                        for (int a = 0; a < n; ++a)
                            sum += sample(x0 + i + (a + 0.5) / n, y0 + j + (b + 0.5) / n, workers[wk]);
                    img.at(i, j) = sum * norm;
                }
                progress.advance();
            });
        } else {
            // Paper §5: one ray through each of the (w+1)×(h+1) pixel corners, computed once.
            Progress progress("raca", static_cast<std::uint64_t>(2 * h + 1), opt_.progress);
            const int cw = w + 1;
            BigArray<glm::vec3> corners;
            corners.resize(static_cast<std::size_t>(cw) * (h + 1));
            parallel_for(h + 1, threads, [&](int j, int wk) {
                corner_row(x0, y0 + j, cw, &corners[static_cast<std::size_t>(j) * cw], workers[wk]);
                progress.advance();
            });
            parallel_for(h, threads, [&](int j, int wk) {
                Worker& wr = workers[wk];
                wr.cache.clear();
                for (int i = 0; i < w; ++i) {
                    const std::size_t c = static_cast<std::size_t>(j) * cw + i;
                    const glm::vec3 c00 = corners[c], c10 = corners[c + 1], c01 = corners[c + cw], c11 = corners[c + cw + 1];
                    int reached = 0;
                    if (opt_.aa == Antialias::Corners) {
                        img.at(i, j) = (c00 + c10 + c01 + c11) * 0.25f;
                    } else {
                        img.at(i, j) = refine(x0 + i, y0 + j, 1u << opt_.depth, 0, c00, c10, c01, c11, 0, reached, wr);
                        if (reached > 0) ++wr.counts.work[Count::PixelsSubdivided];
                    }
                    if (depth_map) (*depth_map)[static_cast<std::size_t>(j) * w + i] = reached;
                }
                progress.advance();
            });
        }
        if (out) {
            *out = {};
            for (const Worker& wr : workers) *out += wr.counts;
            const double seconds = since(start);
            out->sampling_thread_seconds = seconds * threads;
            const std::uint64_t elapsed = ticks() - start_ticks;
            if (opt_.timing && elapsed > 0) out->seconds_per_tick = seconds / static_cast<double>(elapsed);
            out->shadow_rays_skipped = out->shade[ShadeCount::Evaluations] * lighting_.lights.size() - out->work[Count::ShadowRays];
            if (!opt_.shadows) out->shadow_rays_skipped = 0;
            out->convex_scene = convex_;
            out->unoccludable_pairs = static_cast<std::uint64_t>(std::count(unoccludable_.begin(), unoccludable_.end(), 1));
        }
        return img;
    }

private:
    static float spread(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d) {
        const glm::vec3 hi = glm::max(glm::max(a, b), glm::max(c, d)), lo = glm::min(glm::min(a, b), glm::min(c, d));
        return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    }

    /// The samples at fine-grid points (fx[k], fy[k]), k < count <= kPacketRays, of pixel
    /// (x, y), fine grid of `n` steps per pixel, into out: each computed once per row and
    /// shared by the neighbouring sub-pixels and pixels; those not yet made, as one packet.
    void fine_samples(int x, int y, unsigned n, const unsigned* fx, const unsigned* fy, unsigned count,
                      glm::vec3* out, Worker& wr) const {
        double xs[kPacketRays], ys[kPacketRays];
        std::uint64_t keys[kPacketRays];
        unsigned of[kPacketRays], missing = 0;
        for (unsigned k = 0; k < count; ++k) {
            // Column (< 2^31 · 2^8) times the n + 1 row positions, plus the row: unique in 64 bits.
            const std::uint64_t key = (static_cast<std::uint64_t>(x) * n + fx[k]) * (n + 1) + fy[k];
            if (const glm::vec3* kept = wr.cache.find(key)) {
                out[k] = *kept;
                continue;
            }
            xs[missing] = x + static_cast<double>(fx[k]) / n;
            ys[missing] = y + static_cast<double>(fy[k]) / n;
            keys[missing] = key;
            of[missing++] = k;
        }
        if (missing == 0) return;
        glm::vec3 made[kPacketRays];
        sample_packet(xs, ys, missing, made, wr);
        for (unsigned q = 0; q < missing; ++q) {
            wr.cache.insert(keys[q], made[q]);
            out[of[q]] = made[q];
        }
    }

    /// The value of the square at fine-grid offset (fx, fy) of side `side` fine steps, with
    /// corner values c00 c10 c01 c11. Where the corners agree, their mean; else split it into 4
    /// and take (paper §5, Adaptive) the mean of 8 values, the 4 corners and the 4 sub-squares'
    /// values, or (Refine) the mean of the 4 sub-squares' values: each weighted by its area.
    glm::vec3 refine(int x, int y, unsigned n, unsigned fx, const glm::vec3& c00, const glm::vec3& c10,
                     const glm::vec3& c01, const glm::vec3& c11, int level, int& reached, Worker& wr,
                     unsigned fy = 0, unsigned side = 0) const {
        if (side == 0) side = n;
        if (level >= opt_.depth || spread(c00, c10, c01, c11) <= opt_.threshold)
            return (c00 + c10 + c01 + c11) * 0.25f;
        reached = std::max(reached, level + 1);
        const unsigned h = side / 2;
        // Top, bottom, left, right, centre.
        const unsigned px[5] = {fx + h, fx + h, fx, fx + side, fx + h}, py[5] = {fy, fy + side, fy + h, fy + h, fy + h};
        glm::vec3 v[5];
        fine_samples(x, y, n, px, py, 5, v, wr);
        const glm::vec3 &top = v[0], &bottom = v[1], &left = v[2], &right = v[3], &centre = v[4];
        const glm::vec3 s00 = refine(x, y, n, fx, c00, top, left, centre, level + 1, reached, wr, fy, h);
        const glm::vec3 s10 = refine(x, y, n, fx + h, top, c10, centre, right, level + 1, reached, wr, fy, h);
        const glm::vec3 s01 = refine(x, y, n, fx, left, centre, c01, bottom, level + 1, reached, wr, fy + h, h);
        const glm::vec3 s11 = refine(x, y, n, fx + h, centre, right, bottom, c11, level + 1, reached, wr, fy + h, h);
        if (opt_.aa == Antialias::Refine) return (s00 + s10 + s01 + s11) * 0.25f;
        return (c00 + c10 + c01 + c11 + s00 + s10 + s01 + s11) * 0.125f;
    }

    const View& view_;
    const UserSettings& user_;
    Options opt_;
    Camera cam_;
    Lighting lighting_;
    PixelWindow win_;
    double scene_size_;
    bool convex_ = false;
    /// [light · groups + group]: 1 where no polygon can lie between that light and a point on
    /// that placed copy's front side (empty: not computed).
    std::vector<std::uint8_t> unoccludable_;
};

}  // namespace sr::raca::cast
