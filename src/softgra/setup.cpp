// softgra's set-up: each copy in view placed and projected, its polygons measured, culled,
// clipped and shaded at their corners, then each band's list of the polygons reaching into
// it (order.cpp; each band sorts its own by top row as its scan starts). Every step runs
// on the worker pool in chunks, in the scene's order, so the result does not depend on the
// thread count. Only the copies in view are placed, and their world positions are dropped
// once the set-up is done.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>

#include "setup.h"
#include "sr/geometry/polygon_shape.h"
#include "sr/util/numerics.h"
#include "sr/util/parallel.h"

namespace sr::softgra {

Grid::Grid(int width, int height, const Options& opt)
    : ss(std::max(1, opt.supersample)), w(width), h(height), sh(height * ss), win(opt.window.or_whole(width, height)) {
    // Wireframe compares each sample with the samples up to one pixel to its left and
    // above, so it scans that margin too.
    const int margin = opt.wireframe ? ss : 0;
    sx0 = win.x0 * ss;
    sx1 = win.x1 * ss;
    sy0 = win.y0 * ss;
    cbase = std::max(0, sx0 - margin);
}

Frame::Frame(const PlacedScene& s, const UserSettings& u, int width, int height, const Options& o)
    : scene(s), user(u), opt(o), grid(width, height, o), cam(u, width, height), lighting(u), crease(u.crease) {}

glm::dvec3 Frame::corner_normal(const ScreenPolygon& sp, std::uint32_t k) const {
    const glm::dvec3& n = smooth_normal(sp.placement, corner_index(sp, k));
    return static_cast<double>(sp.facing) * (n == glm::dvec3(0.0) ? plane(sp).normal : n);
}

glm::vec3 Frame::shade_point(const glm::dvec3& p, const glm::dvec3& n, const glm::vec3& c, ShadeCounts& counts) const {
    // The eye on the point itself (a polygon through the eye, shaded flat at its centre):
    // no direction to it, so the view is taken along the normal.
    const glm::dvec3 to_eye = user.eye - p;
    const double len = glm::length(to_eye);
    return illuminate(lighting, p, n, len > 0 ? to_eye / len : n, c, NoShadows{}, counts);
}

namespace {

/// Ranges of at most `chunk` items over the copies in view, in scene order.
std::vector<Range> ranges(const std::vector<std::uint32_t>& visible, const PlacedScene& s, bool polygons,
                          std::uint32_t chunk) {
    std::vector<Range> out;
    for (std::uint32_t p : visible) {
        const StoredObject& o = s.objects()[s.placements()[p].object];
        const std::uint32_t n = polygons ? o.polygon_count() : static_cast<std::uint32_t>(o.positions.size());
        for (std::uint32_t b = 0; b < n; b += chunk) out.push_back({p, b, std::min(n, b + chunk)});
    }
    return out;
}

}  // namespace

SetUp::SetUp(Frame& f) : f_(f), g_(f.grid), s_(f.scene) {
    // The scene's extent seen from the eye: near plane and guard band scale with it.
    Box all = box_of({});
    for (std::size_t i = 0; i < s_.placements().size(); ++i) {
        if (s_.objects()[s_.placements()[i].object].positions.empty()) continue;
        const Box b = s_.world_box(i);
        all.lo = glm::min(all.lo, b.lo);
        all.hi = glm::max(all.hi, b.hi);
    }
    const glm::dvec3 centre = 0.5 * all.lo + 0.5 * all.hi;
    const double radius = all.empty() ? 0.0 : glm::length(all.hi - centre);
    // Near plane: a tiny fraction of the scene's extent seen from the eye, so it scales
    // with the scene and clips only what is practically at the eye.
    near_ = numerics::kNearPlane * (glm::length(f.user.eye - centre) + radius);
    if (!(near_ > 0)) near_ = numerics::kTinyLength;
    guard_ = numerics::kGuardBandSamples / (f.cam.scale() * g_.ss);
    // The view is the window (plus the wireframe's margin to its left and above), as
    // slopes x/z and y/z in camera space.
    const double m = f.opt.wireframe ? 1.0 : 0.0, sc = 1.0 / f.cam.scale();
    left_ = (g_.win.x0 - m - 0.5 * g_.w) * sc;
    right_ = (g_.win.x1 - 0.5 * g_.w) * sc;
    top_ = (0.5 * g_.h - (g_.win.y0 - m)) * sc;
    bottom_ = (0.5 * g_.h - g_.win.y1) * sc;
    shading_ = f.opt.wireframe ? Mode::Wire : f.opt.shading == Shading::Flat ? Mode::Flat
                                             : f.opt.shading == Shading::Gouraud ? Mode::Gouraud
                                                                                 : Mode::Phong;
}

void SetUp::run(Counts& c) {
    using clock = std::chrono::steady_clock;
    const int threads = f_.opt.threads;
    c.work[Count::PolygonsIn] = s_.placed_polygons();
    visible_copies(c);
    if (plane_count_ > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
        throw std::length_error("more than 2^31 polygons in view");
    // Arrays over the copies in view: each copy's vertices placed once and projected (those
    // behind the near plane are never read), its attributes, its polygons' slots.
    const std::vector<Range> vranges = ranges(visible_, s_, false, 16384);
    const std::vector<Range> pranges = ranges(visible_, s_, true, 8192);
    world_.resize(vertex_count_);
    codes_.resize(vertex_count_);
    f_.projected.resize(vertex_count_);
    const bool smooth = shading_ == Mode::Gouraud || shading_ == Mode::Phong, gouraud = shading_ == Mode::Gouraud;
    if (smooth) attributes_set_up();
    f_.screen.resize(plane_count_);
    if (shading_ == Mode::Flat) f_.flat.resize(plane_count_);
    std::vector<Part> parts(pranges.size());
    std::uint32_t at = 0;
    for (std::size_t k = 0; k < pranges.size(); ++k) {
        parts[k].drawn.begin = at;
        at += pranges[k].end - pranges[k].begin;
    }
    std::vector<ShadeCounts> shaded(vranges.size());
    // A copy's steps in turn: its vertices placed; for Gouraud and Phong its planes, its
    // vertex normals (which need all its planes) and for Gouraud its vertex intensities; its
    // polygons, each range into its own slots. A copy of one range of vertices and one of
    // polygons (nearly all) is one task that takes the steps back to back, in cache, with
    // no wait between them for the other threads (a worker that has lost its core for a
    // while holds up every such wait); a larger copy takes each step over its ranges on
    // every thread.
    struct Copy {
        std::uint32_t placement, v0, v1, p0, p1;  // its ranges in vranges and pranges
    };
    std::vector<Copy> whole, large;
    for (std::size_t v = 0, p = 0; v < vranges.size();) {
        Copy cp{vranges[v].placement, static_cast<std::uint32_t>(v), 0, static_cast<std::uint32_t>(p), 0};
        while (v < vranges.size() && vranges[v].placement == cp.placement) ++v;
        while (p < pranges.size() && pranges[p].placement == cp.placement) ++p;
        cp.v1 = static_cast<std::uint32_t>(v);
        cp.p1 = static_cast<std::uint32_t>(p);
        (cp.v1 - cp.v0 == 1 && cp.p1 - cp.p0 == 1 ? whole : large).push_back(cp);
    }
    std::vector<CopyScratch> scratch(static_cast<std::size_t>(std::max(1, threads)));
    parallel_for(static_cast<int>(whole.size()), threads, [&](int k, int worker) {
        const Copy& cp = whole[k];
        const CopyArrays a = scratch_arrays(cp.placement, scratch[static_cast<std::size_t>(worker)]);
        place(vranges[cp.v0], a);
        if (smooth) {
            planes_of(pranges[cp.p0], a);
            normals_of(cp.placement, a);
            if (gouraud) values_of(vranges[cp.v0], a, shaded[cp.v0]);
        }
        prepare(pranges[cp.p0], a, parts[cp.p0]);
    });
    scratch = {};
    if (!large.empty()) {
        std::vector<std::uint32_t> lv, lp;  // the large copies' ranges
        for (const Copy& cp : large) {
            for (std::uint32_t v = cp.v0; v < cp.v1; ++v) lv.push_back(v);
            for (std::uint32_t p = cp.p0; p < cp.p1; ++p) lp.push_back(p);
        }
        auto each = [&](const std::vector<std::uint32_t>& items, auto&& fn) {
            parallel_for(static_cast<int>(items.size()), threads, [&](int k, int) { fn(items[k]); });
        };
        auto arrays = [&](const Range& r) { return frame_arrays(r.placement); };
        each(lv, [&](std::uint32_t v) { place(vranges[v], arrays(vranges[v])); });
        if (smooth) {
            each(lp, [&](std::uint32_t p) { planes_of(pranges[p], arrays(pranges[p])); });
            parallel_for(static_cast<int>(large.size()), threads,
                         [&](int k, int) { normals_of(large[k].placement, frame_arrays(large[k].placement)); });
            if (gouraud) each(lv, [&](std::uint32_t v) { values_of(vranges[v], arrays(vranges[v]), shaded[v]); });
        }
        each(lp, [&](std::uint32_t p) { prepare(pranges[p], arrays(pranges[p]), parts[p]); });
    }
    for (const ShadeCounts& s : shaded) c.shade += s;
    join(parts, c);
    // What the scan does not read.
    world_ = {};
    codes_ = {};
    f_.vertex_polygon = {};
    f_.vertex_facing = {};
    if (shading_ != Mode::Phong) {
        f_.normals = {};
        f_.corner_normals = {};
        f_.planes = {};
    }
    const auto t0 = clock::now();
    std::vector<Slots> drawn(parts.size());
    std::vector<BandReach> reach(parts.size());
    for (std::size_t k = 0; k < parts.size(); ++k) {
        drawn[k] = parts[k].drawn;
        reach[k] = std::move(parts[k].reach);
    }
    make_band_lists(f_, drawn, std::move(reach));
    c.sort_seconds = std::chrono::duration<double>(clock::now() - t0).count();
}

/// Which copies can show anything: the box of a copy wholly behind the near plane, or
/// wholly beyond one side of the view, culls all its polygons at once.
void SetUp::visible_copies(Counts& c) {
    const auto& pl = s_.placements();
    std::vector<std::uint8_t> keep(pl.size(), 0);
    parallel_for(static_cast<int>((pl.size() + 1023) / 1024), f_.opt.threads, [&](int k, int) {
        for (std::size_t i = k * std::size_t{1024}; i < std::min(pl.size(), (k + std::size_t{1}) * 1024); ++i) {
            const StoredObject& o = s_.objects()[pl[i].object];
            if (o.polygon_count() == 0) continue;
            const Box b = s_.world_box(i);
            std::uint8_t all = 0xff, any = 0;  // the box corners' view codes, as a polygon's
            for (int corner = 0; corner < 8; ++corner) {
                const std::uint8_t code = view_code(f_.cam.to_camera(glm::dvec3(corner & 1 ? b.hi.x : b.lo.x,
                                                                                corner & 2 ? b.hi.y : b.lo.y,
                                                                                corner & 4 ? b.hi.z : b.lo.z)));
                all &= code;
                any |= code;
            }
            keep[i] = !(any & kInFront) ? 2 : (all & kOutside) ? 3 : 1;
        }
    });
    f_.vertex_base.assign(pl.size(), 0);
    f_.plane_base.assign(pl.size(), 0);
    for (std::size_t i = 0; i < pl.size(); ++i) {
        const StoredObject& o = s_.objects()[pl[i].object];
        if (keep[i] == 1) {
            visible_.push_back(static_cast<std::uint32_t>(i));
            f_.vertex_base[i] = vertex_count_;
            f_.plane_base[i] = plane_count_;
            vertex_count_ += o.positions.size();
            plane_count_ += o.polygon_count();
        } else if (keep[i] > 1) {
            ++c.work[Count::CopiesCulled];
            c.work[keep[i] == 2 ? Count::CulledBehind : Count::CulledOutside] += o.polygon_count();
        }
    }
}

CopyArrays SetUp::frame_arrays(std::uint32_t pi) {
    const std::uint64_t vb = f_.vertex_base[pi], pb = f_.plane_base[pi];
    CopyArrays a;
    a.world = world_.data() + vb;
    a.codes = codes_.data() + vb;
    if (!f_.planes.empty()) a.planes = f_.planes.data() + pb;
    if (!f_.normals.empty()) a.normals = f_.normals.data() + vb;
    if (!f_.vertex_polygon.empty()) a.vertex_polygon = f_.vertex_polygon.data() + vb;
    if (!f_.vertex_facing.empty()) a.vertex_facing = f_.vertex_facing.data() + vb;
    return a;
}

CopyArrays SetUp::scratch_arrays(std::uint32_t pi, CopyScratch& s) {
    // Phong's scan reads the planes and the normals; nothing reads the rest once set up.
    const StoredObject& o = s_.objects()[s_.placements()[pi].object];
    CopyArrays a = frame_arrays(pi);
    s.world.resize(o.positions.size());
    s.codes.resize(o.positions.size());
    a.world = s.world.data();
    a.codes = s.codes.data();
    if (shading_ == Mode::Gouraud) {
        s.planes.resize(o.polygon_count());
        s.normals.resize(o.positions.size());
        s.vertex_polygon.resize(o.positions.size());
        s.vertex_facing.resize(o.positions.size());
        a.planes = s.planes.data();
        a.normals = s.normals.data();
        a.vertex_polygon = s.vertex_polygon.data();
        a.vertex_facing = s.vertex_facing.data();
    }
    return a;
}

void SetUp::place(const Range& r, const CopyArrays& a) {
    const Placement& pl = s_.placements()[r.placement];
    const StoredObject& o = s_.objects()[pl.object];
    const std::uint64_t base = f_.vertex_base[r.placement];
    for (std::uint32_t v = r.begin; v < r.end; ++v) {
        const glm::dvec3 w = place_point(pl.matrix, o.positions[v]);
        a.world[v] = w;
        const glm::dvec3 q = f_.cam.to_camera(w);
        a.codes[v] = view_code(q);
        if (!(a.codes[v] & kInFront)) continue;
        const glm::dvec2 sxy = f_.cam.to_image(q) * static_cast<double>(g_.ss);
        f_.projected[base + v] = {sxy.x, sxy.y, 1.0 / q.z};
    }
}

/// The corners of polygon `k` of a copy, in drawing order.
void SetUp::corners_of(const Placement& pl, const StoredObject& o, std::uint32_t k, const glm::dvec3* world,
                   std::vector<glm::dvec3>& out) const {
    out.clear();
    const std::uint32_t n = o.starts[k + 1] - o.starts[k];
    for (std::uint32_t i = 0; i < n; ++i)
        out.push_back(world[o.corners[pl.mirrored ? o.starts[k + 1] - 1 - i : o.starts[k] + i]]);
}

/// The ranges' counts summed, and their outlines and corner values gathered into the
/// frame's arrays (the screen polygons' indices moved with them).
void SetUp::join(std::vector<Part>& parts, Counts& c) {
    const std::size_t np = parts.size();
    std::vector<std::uint64_t> extra_at(np + 1, 0), values_at(np + 1, 0);
    for (std::size_t k = 0; k < np; ++k) {
        const Counts& pc = parts[k].counts;
        c += pc;
        extra_at[k + 1] = extra_at[k] + parts[k].extra.size();
        values_at[k + 1] = values_at[k] + parts[k].corner_values.size();
    }
    if (extra_at[np] >= kNone || values_at[np] >= kNone)
        throw std::length_error("more than 2^32 corners of clipped or shaded polygons");
    f_.extra.resize(extra_at[np]);
    f_.corner_values.resize(values_at[np]);
    // Only the polygons that index the few outlines and values are visited, and those
    // copied: at 1M polygons a pass over all drawn ones would read 30 MB.
    std::uint64_t moved = 0;
    for (const Part& part : parts) moved += part.indexing.size() + part.extra.size() + part.corner_values.size();
    parallel_for(static_cast<int>(np), moved < kAloneBelow ? 1 : f_.opt.threads, [&](int k, int) {
        Part& part = parts[k];
        for (const std::uint32_t i : part.indexing) {
            ScreenPolygon& sp = f_.screen[i];
            if (sp.extra != kNone) sp.extra += static_cast<std::uint32_t>(extra_at[k]);
            if (sp.corner_base != kNone) sp.corner_base += static_cast<std::uint32_t>(values_at[k]);
        }
        part.indexing = {};
        std::copy(part.extra.begin(), part.extra.end(), f_.extra.begin() + static_cast<std::ptrdiff_t>(extra_at[k]));
        std::copy(part.corner_values.begin(), part.corner_values.end(),
                  f_.corner_values.begin() + static_cast<std::ptrdiff_t>(values_at[k]));
        part.extra = {};
        part.corner_values = {};
    });
}

void set_up(Frame& f, Counts& counts) { SetUp(f).run(counts); }

}  // namespace sr::softgra
