#include "sr/softgra/scanline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <cmath>

#include <glm/geometric.hpp>

#include "sr/util/parallel.h"
#include "sr/util/progress.h"
#include "sr/geometry/camera.h"
#include "sr/util/numerics.h"

namespace sr::softgra {

namespace {

/// A polygon corner in camera space, with what is interpolated across the polygon.
struct CamVertex {
    glm::dvec3 cam;   ///< (right, up, depth)
    glm::dvec3 attr;  ///< Gouraud: intensity; Phong: normal turned toward the eye
};

/// A polygon edge on the sample grid. Each quantity q at sample row centre yc is
/// q0 + (yc - y0)·dq, evaluated from the edge's top each row rather than accumulated, so a
/// band that starts mid-edge computes the same bits as one that started at its top.
struct Edge {
    int row0, row1;     ///< sample rows whose centres it crosses: [row0, row1)
    double y0, x0, dx;  ///< top vertex; dx/dy
    double iz0, diz;    ///< 1/depth, linear in screen space
    glm::vec3 a0, da;   ///< attribute (screen-space linear, as the paper interpolates); float
                        ///< is ample for an intensity or a normal and keeps edges small
};

/// A corner on the sample grid: position, 1/depth, attribute.
struct SVtx {
    double x, y, iz;
    glm::dvec3 a;
};

/// The projection of a scene vertex onto the sample grid, shared by its polygons.
struct Projected {
    double x, y, iz;
};

constexpr std::uint32_t kNoExtra = ~0u;

/// A polygon ready for scanning. Its edges are made when it enters a band's active list,
/// from its vertices' shared projections — or, if the near plane clipped it, from the
/// clipped outline kept for it (Renderer::extra_) — so no edge list of the whole scene is kept.
struct ScreenPolygon {
    int top, bottom;  ///< sample rows [top, bottom)
    std::uint32_t polygon;      ///< index in the scene (tie rule: the lower index wins)
    std::uint32_t extra;        ///< a clipped outline's first corner in extra_, or kNoExtra
    std::uint32_t extra_count;  ///< and its corner count
    glm::vec3 flat;             ///< flat intensity, or the polygon's colour for wireframe
    float facing;               ///< +1 if the eye sees the front, -1 the back
};

struct Crossing {
    double x, iz;
    glm::vec3 a;
};

/// Per-thread scratch: one sample row of depth, polygon and attribute, and a pixel row sum.
struct Scratch {
    std::vector<double> iz;
    std::vector<std::int32_t> id;
    std::vector<glm::vec3> attr;
    std::vector<std::vector<std::int32_t>> history;  // wireframe: the previous rows' ids
    std::vector<glm::vec3> sum;
    struct Active {
        std::uint32_t polygon;             // in screen_
        std::uint32_t first_edge, count;   // in edges
    };
    std::vector<Active> active;  // the active polygon list
    std::vector<Edge> edges;     // the active polygons' edges (this band's)
    std::vector<SVtx> sv;        // one polygon's corners while its edges are made
    std::vector<Crossing> crossings;    // the active edges of one polygon on this row
    Counts counts;
};

constexpr int kBandRows = 8;  // pixel rows per unit of parallel work

class Renderer {
public:
    Renderer(const Scene& s, const UserSettings& u, int w, int h, const Options& o)
        : scene_(s), user_(u), opt_(o), cam_(u, w, h), lighting_(u), ss_(std::max(1, o.supersample)),
          w_(w), h_(h), sh_(h * ss_), win_(o.window.or_whole(w, h)) {
        // Sample columns and rows of the window. Wireframe compares each sample with the
        // samples up to one pixel to its left and above, so it scans that margin too.
        const int margin = opt_.wireframe ? ss_ : 0;
        sx0_ = win_.x0 * ss_;
        sx1_ = win_.x1 * ss_;
        sy0_ = win_.y0 * ss_;
        cbase_ = std::max(0, sx0_ - margin);
        const Sphere& world = s.nodes.empty() ? Sphere{} : s.nodes[0].sphere;
        // Near plane: a tiny fraction of the scene's extent seen from the eye, so it scales
        // with the scene and clips only what is practically at the eye.
        near_ = numerics::kNearPlane * (glm::length(u.eye - world.center) + world.radius);
        if (!(near_ > 0)) near_ = 1e-300;
        guard_ = numerics::kGuardBandSamples / (cam_.scale() * ss_);
    }

    Image run(Counts* out) {
        Counts prep;
        const auto t0 = std::chrono::steady_clock::now();
        prepare(prep);
        index_of_.assign(scene_.polygons.size(), 0);
        for (std::uint32_t i = 0; i < screen_.size(); ++i) index_of_[screen_[i].polygon] = i;
        const int bands = (win_.height() + kBandRows - 1) / kBandRows;
        bucket(bands);
        const auto t1 = std::chrono::steady_clock::now();
        Image img(win_.width(), win_.height(), user_.background);
        std::vector<Scratch> scratch(static_cast<std::size_t>(std::min(opt_.threads, bands)));
        Progress progress("softgra", static_cast<std::uint64_t>(bands), opt_.progress);
        parallel_for(bands, opt_.threads, [&](int band, int worker) {
            scan_band(band, scratch[worker], img);
            progress.advance();
        });
        const auto t2 = std::chrono::steady_clock::now();
        if (out) {
            *out = prep;
            out->prepare_seconds = std::chrono::duration<double>(t1 - t0).count();
            out->scan_seconds = std::chrono::duration<double>(t2 - t1).count();
            for (const Scratch& sc : scratch) {
                out->sub_lines += sc.counts.sub_lines;
                out->spans += sc.counts.spans;
                out->samples_tested += sc.counts.samples_tested;
                out->samples_shaded += sc.counts.samples_shaded;
                out->shade.add(sc.counts.shade);
            }
        }
        return img;
    }

private:
    glm::vec3 shade_point(const glm::dvec3& p, const glm::dvec3& n, const glm::vec3& color, ShadeCounts& c) const {
        // The eye on the point itself (a polygon through the eye, shaded flat at its centre):
        // no direction to it, so the view is taken along the normal.
        const glm::dvec3 to_eye = user_.eye - p;
        const double len = glm::length(to_eye);
        return illuminate(lighting_, p, n, len > 0 ? to_eye / len : n, color, NoShadows{}, c);
    }

    // Projection, culling, near clipping and edge set-up, in scene order.
    /// What preparing one chunk of polygons produces, and its scratch space.
    struct Prepared {
        std::vector<ScreenPolygon> screen;
        std::vector<SVtx> extra;  // the outlines of the polygons the near plane clipped
        Counts counts;
        std::vector<CamVertex> in, clipped;
    };

    // Chunks of polygons are prepared in parallel, then joined in chunk order, so the
    // result is the same for any thread count.
    void prepare(Counts& c) {
        const bool gouraud = opt_.shading == Shading::Gouraud && !opt_.wireframe;
        if (gouraud) {
            vertex_shade_ = std::make_unique<VertexShade[]>(scene_.positions.size());
            corner_intensity_.resize(scene_.corners.size());
        }
        // Every vertex projected once (those behind the near plane are never read).
        const std::size_t nv = scene_.positions.size();
        constexpr std::size_t kVertexChunk = 65536;
        projected_.resize(nv);
        parallel_for(static_cast<int>((nv + kVertexChunk - 1) / kVertexChunk), opt_.threads, [&](int k, int) {
            for (std::size_t v = k * kVertexChunk; v < std::min(nv, (k + 1) * kVertexChunk); ++v) {
                const glm::dvec3 q = cam_.to_camera(scene_.positions[v]);
                if (!(q.z >= near_)) continue;
                const glm::dvec2 sxy = cam_.to_image(q) * static_cast<double>(ss_);
                projected_[v] = {sxy.x, sxy.y, 1.0 / q.z};
            }
        });
        constexpr std::uint32_t kChunk = 8192;
        const std::uint32_t n = static_cast<std::uint32_t>(scene_.polygons.size());
        const int chunks = static_cast<int>((n + kChunk - 1) / kChunk);
        parts_.resize(static_cast<std::size_t>(chunks));
        parallel_for(chunks, opt_.threads, [&](int k, int) {
            prepare_range(k * kChunk, std::min(n, (k + 1) * kChunk), parts_[k]);
        });
        // The polygons and clipped outlines are joined in chunk order.
        std::size_t polys = 0;
        for (const Prepared& part : parts_) polys += part.screen.size();
        screen_.reserve(polys);
        c.polygons_in = n;
        for (Prepared& part : parts_) {
            const std::uint32_t offset = static_cast<std::uint32_t>(extra_.size());
            extra_.insert(extra_.end(), part.extra.begin(), part.extra.end());
            for (ScreenPolygon& sp : part.screen)
                if (sp.extra != kNoExtra) sp.extra += offset;
            screen_.insert(screen_.end(), part.screen.begin(), part.screen.end());
            c.culled_degenerate += part.counts.culled_degenerate;
            c.culled_behind += part.counts.culled_behind;
            c.culled_outside += part.counts.culled_outside;
            c.clipped += part.counts.clipped;
            c.drawn += part.counts.drawn;
            c.shade.add(part.counts.shade);
            part = {};
        }
        vertex_shade_.reset();
        // The paper's sort: by the polygon's top row (its maximum y), ties in scene order.
        std::sort(screen_.begin(), screen_.end(), [](const ScreenPolygon& a, const ScreenPolygon& b) {
            return a.top != b.top ? a.top < b.top : a.polygon < b.polygon;
        });
    }

    // Culling, near clipping, vertex shading and the rows of polygons [begin, end), in
    // scene order.
    void prepare_range(std::uint32_t begin, std::uint32_t end, Prepared& out) {
        Counts& c = out.counts;
        out.screen.reserve(end - begin);
        std::vector<CamVertex>& in = out.in;
        std::vector<CamVertex>& clipped = out.clipped;
        // The view is the window (plus the wireframe's margin to its left and above), as
        // slopes x/z and y/z in camera space.
        const double m = opt_.wireframe ? 1.0 : 0.0, s = 1.0 / cam_.scale();
        const double left = (win_.x0 - m - 0.5 * w_) * s, right = (win_.x1 - 0.5 * w_) * s;
        const double top = (0.5 * h_ - (win_.y0 - m)) * s, bottom = (0.5 * h_ - win_.y1) * s;
        for (std::uint32_t pi = begin; pi < end; ++pi) {
            const Polygon& p = scene_.polygons[pi];
            if (p.degenerate() || p.count < 3) {
                ++c.culled_degenerate;
                continue;
            }
            in.clear();
            bool any_front = false, any_behind = false, beyond_guard = false;
            bool out_l = true, out_r = true, out_t = true, out_b = true;
            for (std::uint32_t k = 0; k < p.count; ++k) {
                glm::dvec3 q = cam_.to_camera(scene_.corner_position(p, k));
                (q.z >= near_ ? any_front : any_behind) = true;
                beyond_guard = beyond_guard || (q.z >= near_ && beyond(q));
                out_r = out_r && q.x > right * q.z;
                out_l = out_l && q.x < left * q.z;
                out_t = out_t && q.y > top * q.z;
                out_b = out_b && q.y < bottom * q.z;
                in.push_back({q, glm::dvec3(0.0)});
            }
            if (!any_front) {
                ++c.culled_behind;
                continue;
            }
            if (out_l || out_r || out_t || out_b) {
                ++c.culled_outside;
                continue;
            }
            // Two-sided lighting: the side the eye sees decides which way normals turn.
            const double facing = facing_of(p);
            ScreenPolygon sp{0, 0, pi, kNoExtra, 0, p.color, static_cast<float>(facing)};
            if (opt_.wireframe) {
                sp.flat = p.color;
            } else if (opt_.shading == Shading::Flat) {
                sp.flat = shade_point(p.sphere.center, facing * p.normal, p.color, c.shade);
            } else if (opt_.shading == Shading::Gouraud) {
                for (std::uint32_t k = 0; k < p.count; ++k) in[k].attr = glm::dvec3(vertex_intensity(p, pi, k, facing, c.shade));
            } else if (any_behind || beyond_guard) {  // Phong normals: read from the scene, but for clipping
                for (std::uint32_t k = 0; k < p.count; ++k) in[k].attr = facing * scene_.corner_normal(p, k);
            }
            double y_lo, y_hi;
            if (any_behind || beyond_guard) {
                if (any_behind) clip_near(in, clipped);
                else clipped = in;
                if (std::any_of(clipped.begin(), clipped.end(), [&](const CamVertex& v) { return beyond(v.cam); }))
                    clip_guard(clipped, in);
                if (clipped.size() < 3) {  // nothing of it within the guard band
                    ++c.culled_outside;
                    continue;
                }
                ++c.clipped;
                sp.extra = static_cast<std::uint32_t>(out.extra.size());
                sp.extra_count = static_cast<std::uint32_t>(clipped.size());
                for (const CamVertex& v : clipped) {
                    const glm::dvec2 sxy = cam_.to_image(v.cam) * static_cast<double>(ss_);
                    out.extra.push_back({sxy.x, sxy.y, 1.0 / v.cam.z, v.attr});
                }
                y_lo = y_hi = out.extra[sp.extra].y;
                for (std::uint32_t k = 1; k < sp.extra_count; ++k) {
                    y_lo = std::min(y_lo, out.extra[sp.extra + k].y);
                    y_hi = std::max(y_hi, out.extra[sp.extra + k].y);
                }
            } else {
                y_lo = y_hi = projected_[scene_.corners[p.first]].y;
                for (std::uint32_t k = 1; k < p.count; ++k) {
                    y_lo = std::min(y_lo, projected_[scene_.corners[p.first + k]].y);
                    y_hi = std::max(y_hi, projected_[scene_.corners[p.first + k]].y);
                }
            }
            // Sample rows whose centre lies in [y_lo, y_hi): the rows its edges will cross.
            sp.top = row_of(y_lo);
            sp.bottom = row_of(y_hi);
            if (sp.top < sp.bottom) {
                out.screen.push_back(sp);
                ++c.drawn;
            } else if (sp.extra != kNoExtra) {
                out.extra.resize(sp.extra);
            }
        }
    }

    /// The first sample row whose centre is at or below y (the top-left fill rule), in [0, sh_].
    int row_of(double y) const { return static_cast<int>(std::clamp(std::ceil(y - 0.5), 0.0, static_cast<double>(sh_))); }

    /// Which side of polygon p the eye sees: +1 the front, -1 the back.
    double facing_of(const Polygon& p) const { return glm::dot(p.normal, user_.eye) - p.offset >= 0 ? 1.0 : -1.0; }

    /// Gouraud: the intensity at corner k of polygon p (scene index pi), also stored at that
    /// corner in corner_intensity_. A vertex is shared
    /// by several polygons, so it is shaded once and kept, for the polygons that agree with
    /// the one that shaded it in colour and side; the others shade it themselves. Chunks
    /// prepared in parallel may race to fill an entry: the first claims it, any other just
    /// computes — the value is the same bits either way.
    glm::vec3 vertex_intensity(const Polygon& p, std::uint32_t pi, std::uint32_t k, double facing, ShadeCounts& c) {
        const std::uint32_t v = scene_.corners[p.first + k];
        const glm::dvec3& pos = scene_.positions[v];
        glm::vec3& mine = corner_intensity_[p.first + k];  // read by others only once published
        if (scene_.normals[v] == glm::dvec3(0.0)) return mine = shade_point(pos, facing * p.normal, p.color, c);
        VertexShade& e = vertex_shade_[v];
        if (e.state.load(std::memory_order_acquire) == 2) {
            const Polygon& q = scene_.polygons[e.polygon];
            if (q.color == p.color && facing_of(q) == facing) {
                // The value is kept at that polygon's corner on this vertex.
                std::uint32_t j = 0;
                while (scene_.corners[q.first + j] != v) ++j;
                return mine = corner_intensity_[q.first + j];
            }
        }
        const glm::vec3 value = shade_point(pos, facing * scene_.normals[v], p.color, c);
        mine = value;
        std::uint8_t unclaimed = 0;
        if (e.state.compare_exchange_strong(unclaimed, 1, std::memory_order_relaxed)) {
            e.polygon = pi;
            e.state.store(2, std::memory_order_release);
        }
        return value;
    }

    // Sutherland–Hodgman against depth = near. The crossing point of an edge is computed
    // from its inside end, so two polygons sharing the edge get the same point.
    /// Whether a camera-space point (in front of the near plane) lies beyond the guard band.
    bool beyond(const glm::dvec3& q) const { return std::abs(q.x) > guard_ * q.z || std::abs(q.y) > guard_ * q.z; }

    // Against the guard band's four planes |x| <= guard·z, |y| <= guard·z (in camera space,
    // in front of the near plane): `io` is clipped, `scratch` is spare. Each crossing is
    // computed from the edge's inside end, as at the near plane, and put exactly on the plane.
    void clip_guard(std::vector<CamVertex>& io, std::vector<CamVertex>& scratch) const {
        for (int plane = 0; plane < 4; ++plane) {
            const int axis = plane / 2;
            const double sign = plane % 2 ? -1.0 : 1.0;
            auto inside_by = [&](const CamVertex& v) { return guard_ * v.cam.z - sign * v.cam[axis]; };
            scratch.clear();
            for (std::size_t i = 0; i < io.size(); ++i) {
                const CamVertex& a = io[i];
                const CamVertex& b = io[(i + 1) % io.size()];
                const double fa = inside_by(a), fb = inside_by(b);
                if (fa >= 0) scratch.push_back(a);
                if ((fa >= 0) != (fb >= 0)) {
                    const CamVertex& inside = fa >= 0 ? a : b;
                    const CamVertex& outside = fa >= 0 ? b : a;
                    const double fi = fa >= 0 ? fa : fb, fo = fa >= 0 ? fb : fa;
                    const double t = fi / (fi - fo);
                    CamVertex v{inside.cam + t * (outside.cam - inside.cam), inside.attr + t * (outside.attr - inside.attr)};
                    // Exactly on the plane (t is rounded): the corners of the band are exact,
                    // so a polygon that covers the whole band is clipped to exactly the band.
                    v.cam[axis] = sign * guard_ * v.cam.z;
                    scratch.push_back(v);
                }
            }
            io.swap(scratch);
        }
    }

    void clip_near(const std::vector<CamVertex>& in, std::vector<CamVertex>& out) const {
        out.clear();
        for (std::size_t i = 0; i < in.size(); ++i) {
            const CamVertex& a = in[i];
            const CamVertex& b = in[(i + 1) % in.size()];
            const bool ia = a.cam.z >= near_, ib = b.cam.z >= near_;
            if (ia) out.push_back(a);
            if (ia != ib) {
                const CamVertex& inside = ia ? a : b;
                const CamVertex& outside = ia ? b : a;
                double t = (inside.cam.z - near_) / (inside.cam.z - outside.cam.z);
                CamVertex v{inside.cam + t * (outside.cam - inside.cam), inside.attr + t * (outside.attr - inside.attr)};
                v.cam.z = near_;
                out.push_back(v);
            }
        }
    }

    /// Appends polygon sp's edges to `edges`; returns how many.
    std::uint32_t make_edges(const ScreenPolygon& sp, std::vector<SVtx>& sv, std::vector<Edge>& edges) const {
        sv.clear();
        const Polygon& p = scene_.polygons[sp.polygon];
        if (sp.extra != kNoExtra) {
            const SVtx* first = extra_.data() + sp.extra;
            sv.assign(first, first + sp.extra_count);
        } else {
            const bool gouraud = !opt_.wireframe && opt_.shading == Shading::Gouraud;
            const bool phong = !opt_.wireframe && opt_.shading == Shading::Phong;
            for (std::uint32_t k = 0; k < p.count; ++k) {
                const Projected& q = projected_[scene_.corners[p.first + k]];
                const glm::dvec3 a = gouraud ? glm::dvec3(corner_intensity_[p.first + k])
                                     : phong ? static_cast<double>(sp.facing) * scene_.corner_normal(p, k)
                                             : glm::dvec3(0.0);
                sv.push_back({q.x, q.y, q.iz, a});
            }
        }
        const std::size_t first_edge = edges.size();
        for (std::size_t i = 0; i < sv.size(); ++i) {
            const auto* a = &sv[i];
            const auto* b = &sv[(i + 1) % sv.size()];
            if (a->y == b->y) continue;  // horizontal: crosses no row centre
            if (a->y > b->y) std::swap(a, b);
            // Rows whose centre yc satisfies a.y <= yc < b.y: the top-left fill rule.
            const int r0 = row_of(a->y), r1 = row_of(b->y);
            if (r0 >= r1) continue;
            const double inv = 1.0 / (b->y - a->y);
            edges.push_back({r0, r1, a->y, a->x, (b->x - a->x) * inv, a->iz, (b->iz - a->iz) * inv,
                             glm::vec3(a->a), glm::vec3((b->a - a->a) * inv)});
        }
        return static_cast<std::uint32_t>(edges.size() - first_edge);
    }

    // Each band (kBandRows pixel rows of the window) lists the polygons that reach into
    // it, still in sorted order.
    void bucket(int bands) {
        buckets_.assign(static_cast<std::size_t>(bands), {});
        const int rows = kBandRows * ss_;
        for (std::uint32_t i = 0; i < screen_.size(); ++i) {
            const int last_row = screen_[i].bottom - 1 + (opt_.wireframe ? ss_ : 0);
            if (last_row < sy0_) continue;  // wholly above the window
            const int first = std::max(0, screen_[i].top - sy0_) / rows, last = (last_row - sy0_) / rows;
            for (int b = first; b <= std::min(last, bands - 1); ++b) buckets_[b].push_back(i);
        }
    }

    // Rows and columns are those of the full image's sample grid; the scratch rows hold
    // columns [cbase_, sx1_), the image the window's pixels.
    void scan_band(int band, Scratch& sc, Image& img) const {
        const int row_begin = sy0_ + band * kBandRows * ss_;
        const int row_end = std::min(win_.y1 * ss_, row_begin + kBandRows * ss_);
        // Wireframe compares each sample with the ss rows above: scan those first.
        const int pre = opt_.wireframe ? std::min(ss_, row_begin) : 0;
        const std::size_t cols = static_cast<std::size_t>(sx1_ - cbase_);
        sc.iz.resize(cols);
        sc.id.resize(cols);
        sc.attr.resize(cols);
        sc.sum.assign(static_cast<std::size_t>(win_.width()), glm::vec3(0.0f));
        sc.active.clear();
        sc.edges.clear();
        if (opt_.wireframe) sc.history.assign(ss_, std::vector<std::int32_t>(cols, -1));
        const std::vector<std::uint32_t>& list = buckets_[band];
        std::size_t next = 0;
        for (int row = row_begin - pre; row < row_end; ++row) {
            ++sc.counts.sub_lines;
            // Active polygon list: enter at the top row (its edges are made then), leave
            // after the bottom row.
            while (next < list.size() && screen_[list[next]].top <= row) {
                const std::uint32_t i = list[next++];
                const std::uint32_t first = static_cast<std::uint32_t>(sc.edges.size());
                sc.active.push_back({i, first, make_edges(screen_[i], sc.sv, sc.edges)});
            }
            std::erase_if(sc.active, [&](const Scratch::Active& a) { return screen_[a.polygon].bottom <= row; });
            std::fill(sc.iz.begin(), sc.iz.end(), 0.0);  // 1/depth 0: infinitely far
            std::fill(sc.id.begin(), sc.id.end(), -1);
            for (const Scratch::Active& a : sc.active) fill_spans(screen_[a.polygon], sc.edges.data() + a.first_edge, a.count, row, sc);
            if (opt_.wireframe) {
                if (row >= row_begin) resolve_wireframe(row, sc);
                std::rotate(sc.history.rbegin(), sc.history.rbegin() + 1, sc.history.rend());
                sc.history[0] = sc.id;
            } else {
                resolve(row, sc);
            }
            if ((row + 1) % ss_ == 0 && row >= row_begin) {
                const float norm = 1.0f / static_cast<float>(ss_ * ss_);
                const int y = row / ss_ - win_.y0;
                for (int x = 0; x < win_.width(); ++x) img.at(x, y) = sc.sum[x] * norm;
                std::fill(sc.sum.begin(), sc.sum.end(), glm::vec3(0.0f));
            }
        }
    }

    // The active edges of one polygon on this row, paired left to right into spans
    // (even–odd, so concave polygons and notches are right).
    void fill_spans(const ScreenPolygon& sp, const Edge* edges, std::uint32_t count, int row, Scratch& sc) const {
        const double yc = row + 0.5;
        sc.crossings.clear();
        for (std::uint32_t e = 0; e < count; ++e) {
            const Edge& ed = edges[e];
            if (row < ed.row0 || row >= ed.row1) continue;
            const double t = yc - ed.y0;
            sc.crossings.push_back({ed.x0 + t * ed.dx, ed.iz0 + t * ed.diz, ed.a0 + static_cast<float>(t) * ed.da});
        }
        std::sort(sc.crossings.begin(), sc.crossings.end(), [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
        const bool interpolate = !opt_.wireframe && opt_.shading != Shading::Flat;
        const std::int32_t pid = static_cast<std::int32_t>(sp.polygon);
        for (std::size_t k = 0; k + 1 < sc.crossings.size(); k += 2) {
            const Crossing& l = sc.crossings[k];
            const Crossing& r = sc.crossings[k + 1];
            if (!(r.x > l.x)) continue;
            // Samples whose centre xc satisfies l.x <= xc < r.x.
            const int c0 = static_cast<int>(std::clamp(std::ceil(l.x - 0.5), double(cbase_), double(sx1_)));
            const int c1 = static_cast<int>(std::clamp(std::ceil(r.x - 0.5), double(cbase_), double(sx1_)));
            if (c0 >= c1) continue;
            ++sc.counts.spans;
            const double inv = 1.0 / (r.x - l.x);
            const double diz = (r.iz - l.iz) * inv;
            const glm::vec3 da = (r.a - l.a) * static_cast<float>(inv);
            for (int c = c0; c < c1; ++c) {
                const double t = (c + 0.5) - l.x;
                const double iz = l.iz + t * diz;
                const std::size_t k = static_cast<std::size_t>(c - cbase_);
                const double cur = sc.iz[k];
                const double tol = 1e-9 * cur;  // coplanar within rounding: the lower index wins
                if (iz > cur + tol || (iz >= cur - tol && pid < sc.id[k])) {
                    sc.iz[k] = iz;
                    sc.id[k] = pid;
                    if (interpolate) sc.attr[k] = l.a + static_cast<float>(t) * da;
                }
            }
            sc.counts.samples_tested += static_cast<std::uint64_t>(c1 - c0);
        }
    }

    const ScreenPolygon& by_scene_index(std::int32_t id) const { return screen_[index_of_[id]]; }

    void resolve(int row, Scratch& sc) const {
        const double yc = row + 0.5;
        for (int c = sx0_; c < sx1_; ++c) {
            const std::size_t k = static_cast<std::size_t>(c - cbase_);
            glm::vec3 color = user_.background;
            const std::int32_t id = sc.id[k];
            if (id >= 0) {
                const Polygon& p = scene_.polygons[id];
                switch (opt_.shading) {
                    case Shading::Flat: color = flat_of(id); break;
                    case Shading::Gouraud: color = glm::vec3(sc.attr[k]); break;
                    case Shading::Phong: {
                        // The world point on this sample's ray at the interpolated depth.
                        Ray ray = cam_.ray((c + 0.5) / ss_, yc / ss_);
                        glm::dvec3 pos = ray.origin + ray.direction / sc.iz[k];
                        const glm::dvec3 a(sc.attr[k]);
                        const double len = glm::length(a);
                        glm::dvec3 n = len > 0 ? a / len : p.normal;
                        color = shade_point(pos, n, p.color, sc.counts.shade);
                        ++sc.counts.samples_shaded;
                        break;
                    }
                }
            }
            sc.sum[static_cast<std::size_t>((c - sx0_) / ss_)] += color;
        }
    }

    // A sample is on a visible edge where the visible polygon changes within one pixel's
    // width to its left or above: edges come out about one pixel wide at any --aa.
    void resolve_wireframe(int, Scratch& sc) const {
        for (int c = sx0_ - cbase_; c < sx1_ - cbase_; ++c) {  // scratch columns of the window
            std::int32_t id = sc.id[c], other = id;
            for (int k = 1; k <= ss_ && other == id; ++k) {
                if (c - k >= 0 && sc.id[c - k] != id) other = sc.id[c - k];
                else if (sc.history[k - 1][c] != id) other = sc.history[k - 1][c];
            }
            glm::vec3 color = user_.background;
            if (other != id) color = scene_.polygons[id >= 0 ? id : other].color;
            sc.sum[static_cast<std::size_t>((c + cbase_ - sx0_) / ss_)] += color;
        }
    }

    glm::vec3 flat_of(std::int32_t id) const { return by_scene_index(id).flat; }

    const Scene& scene_;
    const UserSettings& user_;
    Options opt_;
    Camera cam_;
    Lighting lighting_;
    int ss_, w_, h_, sh_;
    PixelWindow win_;
    int sx0_ = 0, sx1_ = 0, sy0_ = 0;  // the window on the sample grid
    int cbase_ = 0;                    // the first sample column scanned
    double near_;
    double guard_;  // the guard band as a slope |x| / z, |y| / z in camera space
    struct VertexShade {
        std::atomic<std::uint8_t> state{0};  // 0 free, 1 being filled, 2 ready
        std::uint32_t polygon = 0;           // the polygon that shaded it (its corner holds the value)
    };
    std::unique_ptr<VertexShade[]> vertex_shade_;  // Gouraud, during preparation
    std::vector<ScreenPolygon> screen_;
    std::vector<Prepared> parts_;          // during preparation, chunk by chunk
    std::vector<SVtx> extra_;              // the outlines of the polygons the near plane clipped
    std::vector<Projected> projected_;     // per scene vertex
    std::vector<glm::vec3> corner_intensity_;  // Gouraud: per scene corner
    std::vector<std::vector<std::uint32_t>> buckets_;
    std::vector<std::uint32_t> index_of_;  // scene polygon -> its entry in screen_
};

}  // namespace

Image render(const Scene& scene, const UserSettings& user, int width, int height, const Options& opt,
             Counts* counts) {
    Renderer r(scene, user, width, height, opt);
    return r.run(counts);
}

void report(const Counts& c, Stats& s) {
    s.set("softgra.polygons.in", c.polygons_in);
    s.set("softgra.polygons.degenerate", c.culled_degenerate);
    s.set("softgra.polygons.behind_eye", c.culled_behind);
    s.set("softgra.polygons.outside_view", c.culled_outside);
    s.set("softgra.polygons.clipped", c.clipped);
    s.set("softgra.polygons.drawn", c.drawn);
    s.set("softgra.sub_lines", c.sub_lines);
    s.set("softgra.spans", c.spans);
    s.set("softgra.samples.depth_tested", c.samples_tested);
    s.set("softgra.samples.shaded", c.samples_shaded);
    s.set_seconds("softgra.time.prepare", c.prepare_seconds);
    s.set_seconds("softgra.time.scan", c.scan_seconds);
    s.set("shade.evaluations", c.shade.evaluations);
    s.set("shade.diffuse_terms", c.shade.diffuse);
    s.set("shade.specular_terms", c.shade.specular);
}

}  // namespace sr::softgra
