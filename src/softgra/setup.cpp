// softgra's set-up: each copy in view placed and projected, its polygons measured, culled,
// clipped and shaded at their corners, then sorted by top row into the bands' lists
// (order.cpp). Every step runs on the worker pool in chunks, in the scene's order, so the
// result does not depend on the thread count. Only the copies in view are placed, and
// their world positions are dropped once the set-up is done.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "clip.h"
#include "frame.h"
#include "sr/geometry/polygon_shape.h"
#include "sr/geometry/vertex_normals.h"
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

/// A piece of work: a range of one copy's vertices or polygons.
struct Range {
    std::uint32_t placement, begin, end;
};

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

/// What preparing one range of polygons produced besides its screen polygons (written to
/// its own slots of Frame::screen): the few outlines and corner values they need.
struct Part {
    Slots drawn{0, 0};
    std::vector<SVtx> extra;
    std::vector<glm::vec3> corner_values;
    Counts counts;
};

class SetUp {
public:
    SetUp(Frame& f) : f_(f), g_(f.grid), s_(f.scene) {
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

    void run(Counts& c) {
        using clock = std::chrono::steady_clock;
        const int threads = f_.opt.threads;
        c.work[Count::PolygonsIn] = s_.placed_polygons();
        visible_copies(c);
        // Each copy's vertices placed once and projected (those behind the near plane are
        // never read), into arrays over the copies in view.
        const std::vector<Range> vranges = ranges(visible_, s_, false, 16384);
        world_.resize(vertex_count_);
        f_.projected.resize(vertex_count_);
        parallel_for(static_cast<int>(vranges.size()), threads, [&](int k, int) { place(vranges[k]); });
        const std::vector<Range> pranges = ranges(visible_, s_, true, 8192);
        if (shading_ == Mode::Gouraud || shading_ == Mode::Phong) vertex_normals(pranges, vranges, c);
        // The polygons, range by range, each into its own slots.
        if (plane_count_ > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
            throw std::length_error("more than 2^31 polygons in view");
        f_.screen.resize(plane_count_);
        std::vector<Part> parts(pranges.size());
        std::uint32_t at = 0;
        for (std::size_t k = 0; k < pranges.size(); ++k) {
            parts[k].drawn.begin = at;
            at += pranges[k].end - pranges[k].begin;
        }
        parallel_for(static_cast<int>(pranges.size()), threads, [&](int k, int) { prepare(pranges[k], parts[k]); });
        join(parts, c);
        // What the scan does not read.
        world_ = {};
        f_.vertex_polygon = {};
        f_.vertex_facing = {};
        if (shading_ != Mode::Phong) {
            f_.normals = {};
            f_.corner_normals = {};
            f_.planes = {};
        }
        const auto t0 = clock::now();
        std::vector<Slots> drawn(parts.size());
        for (std::size_t k = 0; k < parts.size(); ++k) drawn[k] = parts[k].drawn;
        make_band_lists(f_, drawn);
        c.sort_seconds = std::chrono::duration<double>(clock::now() - t0).count();
    }

private:
    enum class Mode { Flat, Gouraud, Phong, Wire };

    /// Which copies can show anything: the box of a copy wholly behind the near plane, or
    /// wholly beyond one side of the view, culls all its polygons at once.
    void visible_copies(Counts& c) {
        const auto& pl = s_.placements();
        std::vector<std::uint8_t> keep(pl.size(), 0);
        parallel_for(static_cast<int>((pl.size() + 1023) / 1024), f_.opt.threads, [&](int k, int) {
            for (std::size_t i = k * std::size_t{1024}; i < std::min(pl.size(), (k + std::size_t{1}) * 1024); ++i) {
                const StoredObject& o = s_.objects()[pl[i].object];
                if (o.polygon_count() == 0) continue;
                const Box b = s_.world_box(i);
                bool behind = true, out_l = true, out_r = true, out_t = true, out_b = true;
                for (int corner = 0; corner < 8; ++corner) {
                    const glm::dvec3 q = f_.cam.to_camera(glm::dvec3(corner & 1 ? b.hi.x : b.lo.x,
                                                                     corner & 2 ? b.hi.y : b.lo.y,
                                                                     corner & 4 ? b.hi.z : b.lo.z));
                    behind = behind && !(q.z >= near_);
                    out_r = out_r && q.x > right_ * q.z;
                    out_l = out_l && q.x < left_ * q.z;
                    out_t = out_t && q.y > top_ * q.z;
                    out_b = out_b && q.y < bottom_ * q.z;
                }
                keep[i] = behind ? 2 : (out_l || out_r || out_t || out_b) ? 3 : 1;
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

    void place(const Range& r) {
        const Placement& pl = s_.placements()[r.placement];
        const StoredObject& o = s_.objects()[pl.object];
        const std::uint64_t base = f_.vertex_base[r.placement];
        for (std::uint32_t v = r.begin; v < r.end; ++v) {
            const glm::dvec3 w = place_point(pl.matrix, o.positions[v]);
            world_[base + v] = w;
            const glm::dvec3 q = f_.cam.to_camera(w);
            if (!(q.z >= near_)) continue;
            const glm::dvec2 sxy = f_.cam.to_image(q) * static_cast<double>(g_.ss);
            f_.projected[base + v] = {sxy.x, sxy.y, 1.0 / q.z};
        }
    }

    /// The corners of polygon `k` of a copy, in drawing order.
    void corners_of(const Placement& pl, const StoredObject& o, std::uint32_t k, std::uint64_t base,
                    std::vector<glm::dvec3>& out) const {
        out.clear();
        const std::uint32_t n = o.starts[k + 1] - o.starts[k];
        for (std::uint32_t i = 0; i < n; ++i)
            out.push_back(world_[base + o.corners[pl.mirrored ? o.starts[k + 1] - 1 - i : o.starts[k] + i]]);
    }

    /// Gouraud and Phong: every copy's planes, then each vertex's normal — the normalized sum
    /// of the unit normals of its copy's polygons around it, summed in polygon order as the
    /// paper's flattening sums them (vertex_normals.h), or with a crease each corner's — and
    /// for Gouraud the intensity at each vertex, for the colour, side and normal of the first
    /// polygon around it (other polygons shade it themselves where theirs differ).
    void vertex_normals(const std::vector<Range>& pranges, const std::vector<Range>& vranges, Counts& c) {
        const int threads = f_.opt.threads;
        f_.planes.resize(plane_count_);
        parallel_for(static_cast<int>(pranges.size()), threads, [&](int k, int) {
            const Range& r = pranges[k];
            const Placement& pl = s_.placements()[r.placement];
            const StoredObject& o = s_.objects()[pl.object];
            std::vector<glm::dvec3> pts;
            for (std::uint32_t p = r.begin; p < r.end; ++p) {
                corners_of(pl, o, p, f_.vertex_base[r.placement], pts);
                const PolygonShape shape = polygon_shape(pts.data(), pts.size(), false);
                f_.planes[f_.plane_base[r.placement] + p] = {shape.normal, shape.offset};
            }
        });
        const bool gouraud = shading_ == Mode::Gouraud;
        std::vector<VertexPolygons> around;
        if (!f_.crease.none()) crease_set_up(around);
        f_.normals.resize(vertex_count_);
        if (gouraud) f_.vertex_polygon.resize(vertex_count_);
        parallel_for(static_cast<int>(visible_.size()), threads, [&](int k, int) {
            const std::uint32_t pi = visible_[k];
            const Placement& pl = s_.placements()[pi];
            const StoredObject& o = s_.objects()[pl.object];
            const std::uint64_t vb = f_.vertex_base[pi], pb = f_.plane_base[pi];
            std::fill_n(f_.normals.begin() + static_cast<std::ptrdiff_t>(vb), o.positions.size(), glm::dvec3(0.0));
            if (gouraud) std::fill_n(f_.vertex_polygon.begin() + static_cast<std::ptrdiff_t>(vb), o.positions.size(), kNone);
            for (std::uint32_t p = 0; p < o.polygon_count(); ++p) {
                const Plane& pp = f_.planes[pb + p];
                if (pp.normal == glm::dvec3(0.0)) continue;
                for (std::uint32_t i = o.starts[p]; i < o.starts[p + 1]; ++i) {
                    f_.normals[vb + o.corners[i]] += pp.normal;
                    if (gouraud && f_.vertex_polygon[vb + o.corners[i]] == kNone) f_.vertex_polygon[vb + o.corners[i]] = p;
                }
            }
            for (std::uint64_t v = vb; v < vb + o.positions.size(); ++v) f_.normals[v] = unit_normal(f_.normals[v]);
            if (!f_.crease.none()) crease_normals(pi, around[pl.object]);
        });
        if (!gouraud) return;
        f_.vertex_value.resize(vertex_count_);
        f_.vertex_facing.resize(vertex_count_);
        std::vector<ShadeCounts> shaded(vranges.size());
        parallel_for(static_cast<int>(vranges.size()), threads, [&](int k, int) {
            const Range& r = vranges[k];
            const StoredObject& o = s_.objects()[s_.placements()[r.placement].object];
            const std::uint64_t vb = f_.vertex_base[r.placement], pb = f_.plane_base[r.placement];
            for (std::uint32_t v = r.begin; v < r.end; ++v) {
                const std::uint32_t first = f_.vertex_polygon[vb + v];
                f_.vertex_facing[vb + v] = 0;  // no value kept
                if (first == kNone || f_.normals[vb + v] == glm::dvec3(0.0)) continue;
                const double facing = facing_of(f_.planes[pb + first]);
                f_.vertex_value[vb + v] =
                    f_.shade_point(world_[vb + v], facing * f_.normals[vb + v], o.colors[first], shaded[k]);
                f_.vertex_facing[vb + v] = static_cast<std::int8_t>(facing);
            }
        });
        for (const ShadeCounts& s : shaded) c.shade += s;
    }

    /// With a crease: the polygons at each vertex of every object in view (`around`), and
    /// the frame's room for the normals of the corners in view.
    void crease_set_up(std::vector<VertexPolygons>& around) {
        const std::vector<StoredObject>& objects = s_.objects();
        std::vector<std::uint8_t> in_view(objects.size(), 0);
        f_.corner_base.assign(s_.placements().size(), 0);
        std::uint64_t corners = 0;
        for (std::uint32_t pi : visible_) {
            const std::uint32_t object = s_.placements()[pi].object;
            in_view[object] = 1;
            f_.corner_base[pi] = corners;
            corners += objects[object].corners.size();
        }
        f_.corner_normals.resize(corners);
        std::vector<std::uint32_t> needed;
        for (std::uint32_t i = 0; i < objects.size(); ++i)
            if (in_view[i]) needed.push_back(i);
        around.resize(objects.size());
        parallel_for(static_cast<int>(needed.size()), f_.opt.threads,
                     [&](int k, int) { around[needed[k]] = VertexPolygons(objects[needed[k]]); });
    }

    /// With a crease: the normal at each corner of copy `pi` from its planes; for Gouraud,
    /// each vertex's normal becomes the one at its first polygon's corner.
    void crease_normals(std::uint32_t pi, const VertexPolygons& around) {
        const StoredObject& o = s_.objects()[s_.placements()[pi].object];
        const std::uint64_t vb = f_.vertex_base[pi], pb = f_.plane_base[pi], cb = f_.corner_base[pi];
        auto normal_of = [&](std::uint32_t q) { return f_.planes[pb + q].normal; };
        for (std::uint32_t p = 0; p < o.polygon_count(); ++p) {
            const glm::dvec3& own = f_.planes[pb + p].normal;
            for (std::uint32_t i = o.starts[p]; i < o.starts[p + 1]; ++i) {
                const std::uint32_t v = o.corners[i];
                f_.corner_normals[cb + i] = own == glm::dvec3(0.0) ? own
                                          : corner_normal(around.at(v), around.count(v), p, own, f_.crease, normal_of);
            }
        }
        if (shading_ != Mode::Gouraud) return;
        for (std::uint32_t v = 0; v < o.positions.size(); ++v) {
            const std::uint32_t first = f_.vertex_polygon[vb + v];
            if (first == kNone) continue;
            std::uint32_t i = o.starts[first];
            while (o.corners[i] != v) ++i;
            f_.normals[vb + v] = f_.corner_normals[cb + i];
        }
    }

    /// Which side of a polygon the eye sees: +1 the front, -1 the back.
    double facing_of(const Plane& p) const { return glm::dot(p.normal, f_.user.eye) - p.offset >= 0 ? 1.0 : -1.0; }

    /// Gouraud: whether placed vertex `v` keeps the intensity of a polygon of `color` seen
    /// from side `facing` (its value was shaded for that colour and side: the same bits).
    bool keeps_value(std::uint64_t v, const glm::vec3& color, double facing, const StoredObject& o) const {
        return f_.vertex_facing[v] == static_cast<std::int8_t>(facing) && o.colors[f_.vertex_polygon[v]] == color;
    }

    /// Gouraud: the intensity at placed vertex `v`, normal `n` (Frame::smooth_normal), for a
    /// polygon of `color`, plane `p`, seen from side `facing` (shaded here where the vertex
    /// keeps no value for it).
    glm::vec3 corner_value(std::uint64_t v, const glm::dvec3& n, const glm::vec3& color, double facing, const Plane& p,
                           const StoredObject& o, ShadeCounts& c) const {
        if (n == glm::dvec3(0.0)) return f_.shade_point(world_[v], facing * p.normal, color, c);
        if (n == f_.normals[v] && keeps_value(v, color, facing, o)) return f_.vertex_value[v];
        return f_.shade_point(world_[v], facing * n, color, c);
    }

    // Culling, near clipping, vertex shading and the rows of one range of polygons.
    void prepare(const Range& r, Part& out) {
        const Placement& pl = s_.placements()[r.placement];
        const StoredObject& o = s_.objects()[pl.object];
        const std::uint64_t vb = f_.vertex_base[r.placement], pb = f_.plane_base[r.placement];
        Counts& c = out.counts;
        std::vector<CamVertex> in, clipped;
        std::vector<glm::dvec3> pts;
        for (std::uint32_t k = r.begin; k < r.end; ++k) {
            const std::uint32_t n = o.starts[k + 1] - o.starts[k];
            auto corner = [&](std::uint32_t i) { return pl.mirrored ? o.starts[k + 1] - 1 - i : o.starts[k] + i; };
            auto vertex = [&](std::uint32_t i) { return vb + o.corners[corner(i)]; };
            Plane plane;
            glm::dvec3 centre(0.0);
            if (shading_ == Mode::Gouraud || shading_ == Mode::Phong) {
                plane = f_.planes[pb + k];
            } else {
                corners_of(pl, o, k, vb, pts);
                const PolygonShape shape = polygon_shape(pts.data(), pts.size(), false);
                plane = {shape.normal, shape.offset};
                centre = shape.sphere.center;
            }
            if (plane.normal == glm::dvec3(0.0) || n < 3) {
                ++c.work[Count::CulledDegenerate];
                continue;
            }
            in.clear();
            bool any_front = false, any_behind = false, beyond = false;
            bool out_l = true, out_r = true, out_t = true, out_b = true;
            for (std::uint32_t i = 0; i < n; ++i) {
                const glm::dvec3 q = f_.cam.to_camera(world_[vertex(i)]);
                (q.z >= near_ ? any_front : any_behind) = true;
                beyond = beyond || (q.z >= near_ && beyond_guard(q, guard_));
                out_r = out_r && q.x > right_ * q.z;
                out_l = out_l && q.x < left_ * q.z;
                out_t = out_t && q.y > top_ * q.z;
                out_b = out_b && q.y < bottom_ * q.z;
                in.push_back({q, glm::dvec3(0.0)});
            }
            if (!any_front) {
                ++c.work[Count::CulledBehind];
                continue;
            }
            if (out_l || out_r || out_t || out_b) {
                ++c.work[Count::CulledOutside];
                continue;
            }
            // Two-sided lighting: the side the eye sees decides which way normals turn.
            const double facing = facing_of(plane);
            const glm::vec3& color = o.colors[k];
            ScreenPolygon sp{0, 0, r.placement, k, kNone, kNone, 0, color, static_cast<float>(facing)};
            const bool clip = any_behind || beyond;
            if (shading_ == Mode::Flat) {
                sp.flat = f_.shade_point(centre, facing * plane.normal, color, c.shade);
            } else if (shading_ == Mode::Gouraud) {
                // Values of its own only where a vertex's does not serve (and not for a
                // clipped polygon: its outline carries them).
                bool own = false;
                for (std::uint32_t i = 0; i < n; ++i) {
                    const std::uint64_t v = vertex(i);
                    const glm::dvec3& vn = f_.crease.none() ? f_.normals[v] : f_.smooth_normal(r.placement, corner(i));
                    const bool kept = vn != glm::dvec3(0.0) && vn == f_.normals[v] && keeps_value(v, color, facing, o);
                    in[i].attr = glm::dvec3(kept ? f_.vertex_value[v] : corner_value(v, vn, color, facing, plane, o, c.shade));
                    own = own || !kept;
                }
                if (own && !clip) {
                    sp.corner_base = static_cast<std::uint32_t>(out.corner_values.size());
                    for (std::uint32_t i = 0; i < n; ++i) out.corner_values.push_back(glm::vec3(in[i].attr));
                }
            } else if (shading_ == Mode::Phong && clip) {  // the normals are read at the scan, but for clipping
                for (std::uint32_t i = 0; i < n; ++i) in[i].attr = f_.corner_normal(sp, i);
            }
            double y_lo, y_hi;
            std::size_t extra_size = out.extra.size();
            if (clip) {
                if (any_behind) clip_near(in, near_, clipped);
                else clipped = in;
                if (std::any_of(clipped.begin(), clipped.end(), [&](const CamVertex& v) { return beyond_guard(v.cam, guard_); }))
                    clip_guard(clipped, guard_, in);
                if (clipped.size() < 3) {  // nothing of it within the guard band
                    ++c.work[Count::CulledOutside];
                    continue;
                }
                ++c.work[Count::Clipped];
                sp.extra = static_cast<std::uint32_t>(out.extra.size());
                sp.extra_count = static_cast<std::uint32_t>(clipped.size());
                for (const CamVertex& v : clipped) {
                    const glm::dvec2 sxy = f_.cam.to_image(v.cam) * static_cast<double>(g_.ss);
                    out.extra.push_back({sxy.x, sxy.y, 1.0 / v.cam.z, v.attr});
                }
                y_lo = y_hi = out.extra[sp.extra].y;
                for (std::uint32_t i = 1; i < sp.extra_count; ++i) {
                    y_lo = std::min(y_lo, out.extra[sp.extra + i].y);
                    y_hi = std::max(y_hi, out.extra[sp.extra + i].y);
                }
            } else {
                y_lo = y_hi = f_.projected[vertex(0)].y;
                for (std::uint32_t i = 1; i < n; ++i) {
                    y_lo = std::min(y_lo, f_.projected[vertex(i)].y);
                    y_hi = std::max(y_hi, f_.projected[vertex(i)].y);
                }
            }
            // Sample rows whose centre lies in [y_lo, y_hi): the rows its edges will cross.
            sp.top = g_.row_of(y_lo);
            sp.bottom = g_.row_of(y_hi);
            if (sp.top < sp.bottom) {
                f_.screen[out.drawn.begin + out.drawn.count++] = sp;
                ++c.work[Count::Drawn];
            } else {
                out.extra.resize(extra_size);
                if (sp.corner_base != kNone) out.corner_values.resize(sp.corner_base);
            }
        }
    }

    /// The ranges' counts summed, and their outlines and corner values gathered into the
    /// frame's arrays (the screen polygons' indices moved with them).
    void join(std::vector<Part>& parts, Counts& c) {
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
        parallel_for(static_cast<int>(np), f_.opt.threads, [&](int k, int) {
            Part& part = parts[k];
            for (std::uint32_t i = part.drawn.begin; i < part.drawn.begin + part.drawn.count; ++i) {
                ScreenPolygon& sp = f_.screen[i];
                if (sp.extra != kNone) sp.extra += static_cast<std::uint32_t>(extra_at[k]);
                if (sp.corner_base != kNone) sp.corner_base += static_cast<std::uint32_t>(values_at[k]);
            }
            std::copy(part.extra.begin(), part.extra.end(), f_.extra.begin() + static_cast<std::ptrdiff_t>(extra_at[k]));
            std::copy(part.corner_values.begin(), part.corner_values.end(),
                      f_.corner_values.begin() + static_cast<std::ptrdiff_t>(values_at[k]));
            part.extra = {};
            part.corner_values = {};
        });
    }

    Frame& f_;
    const Grid& g_;
    const PlacedScene& s_;
    Mode shading_;
    double near_, guard_, left_, right_, top_, bottom_;
    std::vector<std::uint32_t> visible_;  // the copies in view, in scene order
    std::uint64_t vertex_count_ = 0, plane_count_ = 0;
    BigArray<glm::dvec3> world_;          // per vertex of a copy in view
};

}  // namespace

void set_up(Frame& f, Counts& counts) { SetUp(f).run(counts); }

}  // namespace sr::softgra
