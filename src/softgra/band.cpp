// softgra's band kernel: the sample rows of one band, each from the paper's active polygon
// list and the active edges of those polygons, the nearest polygon kept along each span
// (a one-row depth buffer), three sample rows summed into a pixel row.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "frame.h"
#include "sr/util/numerics.h"

namespace sr::softgra {

namespace {

/// What the kernel is compiled for: the shading mode, or the wireframe.
enum class Mode { Flat, Gouraud, Phong, Wire };

template <Mode M>
constexpr bool kInterpolates = M == Mode::Gouraud || M == Mode::Phong;

/// Appends polygon `sp`'s edges to `sc.edges`; returns how many. Perspective-correct
/// interpolation (P) steps attribute × 1/depth, which is linear on the screen, and divides
/// by the 1/depth of each sample (fill_spans).
template <Mode M, bool P>
std::uint32_t make_edges(const Frame& f, const ScreenPolygon& sp, BandScratch& sc) {
    std::vector<SVtx>& sv = sc.sv;
    sv.clear();
    if (sp.extra != kNone) {
        const SVtx* first = f.extra.data() + sp.extra;
        sv.assign(first, first + sp.extra_count);
    } else {
        const Placement& pl = f.scene.placements()[sp.placement];
        const StoredObject& o = f.scene.objects()[pl.object];
        const std::uint32_t s0 = o.starts[sp.local], n = o.starts[sp.local + 1] - s0;
        const std::uint64_t base = f.vertex_base[sp.placement];
        for (std::uint32_t k = 0; k < n; ++k) {
            // A reflection turns counter-clockwise into clockwise: the corners in reverse.
            const std::uint64_t v = base + o.corners[pl.mirrored ? s0 + n - 1 - k : s0 + k];
            const Projected& q = f.projected[v];
            glm::dvec3 a(0.0);
            if constexpr (M == Mode::Gouraud)
                a = glm::dvec3(sp.corner_base != kNone ? f.corner_values[sp.corner_base + k] : f.vertex_value[v]);
            else if constexpr (M == Mode::Phong)
                a = f.corner_normal(sp, k);
            sv.push_back({q.x, q.y, q.iz, a});
        }
    }
    if constexpr (P)
        for (SVtx& v : sv) v.a *= v.iz;
    const Grid& g = f.grid;
    const std::size_t first_edge = sc.edges.size();
    for (std::size_t i = 0; i < sv.size(); ++i) {
        const SVtx* a = &sv[i];
        const SVtx* b = &sv[i + 1 == sv.size() ? 0 : i + 1];
        if (a->y == b->y) continue;  // horizontal: crosses no row centre
        if (a->y > b->y) std::swap(a, b);
        // Rows whose centre yc satisfies a.y <= yc < b.y: the top-left fill rule.
        const int r0 = g.row_of(a->y), r1 = g.row_of(b->y);
        if (r0 >= r1) continue;
        const double inv = 1.0 / (b->y - a->y);
        Edge e{r0, r1, a->y, a->x, (b->x - a->x) * inv, a->iz, (b->iz - a->iz) * inv, glm::vec3(0.0f), glm::vec3(0.0f)};
        if constexpr (kInterpolates<M>) {
            e.a0 = glm::vec3(a->a);
            e.da = glm::vec3((b->a - a->a) * inv);
        }
        sc.edges.push_back(e);
    }
    return static_cast<std::uint32_t>(sc.edges.size() - first_edge);
}

/// The active edges of one polygon on this row, paired left to right into spans
/// (even–odd, so concave polygons and notches are right), each span's samples depth-tested.
template <Mode M, bool P>
void fill_spans(const Frame& f, std::uint32_t si, const Edge* edges, std::uint32_t count, int row, BandScratch& sc) {
    const Grid& g = f.grid;
    const double yc = row + 0.5;
    sc.crossings.clear();
    for (std::uint32_t e = 0; e < count; ++e) {
        const Edge& ed = edges[e];
        if (row < ed.row0 || row >= ed.row1) continue;
        const double t = yc - ed.y0;
        Crossing c{ed.x0 + t * ed.dx, ed.iz0 + t * ed.diz, glm::vec3(0.0f)};
        if constexpr (kInterpolates<M>) c.a = ed.a0 + static_cast<float>(t) * ed.da;
        sc.crossings.push_back(c);
    }
    // Most rows cross a polygon twice.
    if (sc.crossings.size() == 2) {
        if (sc.crossings[1].x < sc.crossings[0].x) std::swap(sc.crossings[0], sc.crossings[1]);
    } else {
        std::sort(sc.crossings.begin(), sc.crossings.end(), [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
    }
    const ScreenPolygon& self = f.screen[si];
    const std::int32_t pid = static_cast<std::int32_t>(si);
    for (std::size_t k = 0; k + 1 < sc.crossings.size(); k += 2) {
        const Crossing& l = sc.crossings[k];
        const Crossing& r = sc.crossings[k + 1];
        if (!(r.x > l.x)) continue;
        // Samples whose centre xc satisfies l.x <= xc < r.x.
        const int c0 = static_cast<int>(std::clamp(std::ceil(l.x - 0.5), double(g.cbase), double(g.sx1)));
        const int c1 = static_cast<int>(std::clamp(std::ceil(r.x - 0.5), double(g.cbase), double(g.sx1)));
        if (c0 >= c1) continue;
        ++sc.counts.work[Count::Spans];
        const double inv = 1.0 / (r.x - l.x);
        const double diz = (r.iz - l.iz) * inv;
        [[maybe_unused]] const glm::vec3 da = (r.a - l.a) * static_cast<float>(inv);
        for (int c = c0; c < c1; ++c) {
            const double t = (c + 0.5) - l.x;
            const double iz = l.iz + t * diz;
            const std::size_t k2 = static_cast<std::size_t>(c - g.cbase);
            const double cur = sc.iz[k2];
            // 1/z larger is nearer; coplanar within rounding: the earlier polygon wins.
            const double tol = numerics::kTie * cur;
            if (iz > cur + tol || (iz >= cur - tol && sc.id[k2] >= 0 && before(self, f.screen[sc.id[k2]]))) {
                sc.iz[k2] = iz;
                sc.id[k2] = pid;
                if constexpr (P) sc.attr[k2] = (l.a + static_cast<float>(t) * da) * static_cast<float>(1.0 / iz);
                else if constexpr (kInterpolates<M>) sc.attr[k2] = l.a + static_cast<float>(t) * da;
            }
        }
        sc.counts.work[Count::SamplesTested] += static_cast<std::uint64_t>(c1 - c0);
    }
}

/// One sample row's colours added to the pixel row's sums.
template <Mode M>
void resolve(const Frame& f, int row, BandScratch& sc) {
    const Grid& g = f.grid;
    const double yc = row + 0.5;
    for (int c = g.sx0; c < g.sx1; ++c) {
        const std::size_t k = static_cast<std::size_t>(c - g.cbase);
        glm::vec3 color = f.user.background;
        const std::int32_t id = sc.id[k];
        if (id >= 0) {
            const ScreenPolygon& sp = f.screen[id];
            if constexpr (M == Mode::Flat) {
                color = sp.flat;
            } else if constexpr (M == Mode::Gouraud) {
                color = sc.attr[k];
            } else {
                // The world point on this sample's ray at the interpolated depth.
                Ray ray = f.cam.ray((c + 0.5) / g.ss, yc / g.ss);
                glm::dvec3 pos = ray.origin + ray.direction / sc.iz[k];
                const glm::dvec3 a(sc.attr[k]);
                const double len = glm::length(a);
                glm::dvec3 n = len > 0 ? a / len : f.plane(sp).normal;
                color = f.shade_point(pos, n, sp.flat, sc.counts.shade);
                ++sc.counts.work[Count::SamplesShaded];
            }
        }
        sc.sum[static_cast<std::size_t>((c - g.sx0) / g.ss)] += color;
    }
}

// A sample is on a visible edge where the visible polygon changes within one pixel's
// width to its left or above: edges come out about one pixel wide at any --aa. The rows
// above are a ring: row r's ids at (r mod ss).
void resolve_wireframe(const Frame& f, int row, BandScratch& sc) {
    const Grid& g = f.grid;
    const std::size_t cols = static_cast<std::size_t>(g.sx1 - g.cbase);
    auto above = [&](int k, int c) { return sc.history[static_cast<std::size_t>((row - k + g.ss) % g.ss) * cols + c]; };
    for (int c = g.sx0 - g.cbase; c < g.sx1 - g.cbase; ++c) {  // scratch columns of the window
        std::int32_t id = sc.id[c], other = id;
        for (int k = 1; k <= g.ss && other == id; ++k) {
            if (c - k >= 0 && sc.id[c - k] != id) other = sc.id[c - k];
            else if (above(k, c) != id) other = above(k, c);
        }
        glm::vec3 color = f.user.background;
        if (other != id) color = f.screen[id >= 0 ? id : other].flat;
        sc.sum[static_cast<std::size_t>((c + g.cbase - g.sx0) / g.ss)] += color;
    }
}

// Rows and columns are those of the full image's sample grid; the scratch rows hold
// columns [cbase, sx1), the image the window's pixels.
template <Mode M, bool P = false>
void scan(const Frame& f, int band, BandScratch& sc, Image& img) {
    const Grid& g = f.grid;
    const int row_begin = g.sy0 + band * kBandRows * g.ss;
    const int row_end = std::min(g.win.y1 * g.ss, row_begin + kBandRows * g.ss);
    // Wireframe compares each sample with the ss rows above: scan those first.
    const int pre = M == Mode::Wire ? std::min(g.ss, row_begin) : 0;
    const std::size_t cols = static_cast<std::size_t>(g.sx1 - g.cbase);
    sc.iz.resize(cols);
    sc.id.resize(cols);
    if constexpr (kInterpolates<M>) sc.attr.resize(cols);
    sc.sum.assign(static_cast<std::size_t>(g.win.width()), glm::vec3(0.0f));
    sc.active.clear();
    sc.edges.clear();
    if constexpr (M == Mode::Wire) sc.history.assign(static_cast<std::size_t>(g.ss) * cols, -1);
    const std::uint32_t* list = f.band_items.data() + f.band_start[band];
    const std::size_t size = f.band_start[band + 1] - f.band_start[band];
    std::size_t next = 0;
    for (int row = row_begin - pre; row < row_end; ++row) {
        ++sc.counts.work[Count::SubLines];
        // Active polygon list: enter at the top row (its edges are made then), leave
        // after the bottom row.
        while (next < size && f.screen[list[next]].top <= row) {
            const std::uint32_t i = list[next++];
            const std::uint32_t first = static_cast<std::uint32_t>(sc.edges.size());
            sc.active.push_back({i, first, make_edges<M, P>(f, f.screen[i], sc), f.screen[i].bottom});
        }
        std::fill(sc.iz.begin(), sc.iz.end(), 0.0);  // 1/depth 0: infinitely far
        std::fill(sc.id.begin(), sc.id.end(), -1);
        // Each active polygon's spans; those whose last row is past leave, in one pass
        // that keeps the list's order.
        std::size_t kept = 0;
        for (std::size_t a = 0; a < sc.active.size(); ++a) {
            const BandScratch::Active act = sc.active[a];
            if (act.bottom <= row) continue;
            fill_spans<M, P>(f, act.polygon, sc.edges.data() + act.first_edge, act.count, row, sc);
            sc.active[kept++] = act;
        }
        sc.active.resize(kept);
        if constexpr (M == Mode::Wire) {
            if (row >= row_begin) resolve_wireframe(f, row, sc);
            std::copy(sc.id.begin(), sc.id.end(), sc.history.begin() + static_cast<std::ptrdiff_t>((row % g.ss) * cols));
        } else {
            resolve<M>(f, row, sc);
        }
        if ((row + 1) % g.ss == 0 && row >= row_begin) {
            const float norm = 1.0f / static_cast<float>(g.ss * g.ss);
            const int y = row / g.ss - g.win.y0;
            for (int x = 0; x < g.win.width(); ++x) img.at(x, y) = sc.sum[x] * norm;
            std::fill(sc.sum.begin(), sc.sum.end(), glm::vec3(0.0f));
        }
    }
}

}  // namespace

void scan_band(const Frame& f, int band, BandScratch& sc, Image& img) {
    if (f.opt.wireframe) return scan<Mode::Wire>(f, band, sc, img);
    const bool perspective = f.opt.interpolation == Interpolation::Perspective;
    switch (f.opt.shading) {
        case Shading::Flat: return scan<Mode::Flat>(f, band, sc, img);
        case Shading::Gouraud:
            return perspective ? scan<Mode::Gouraud, true>(f, band, sc, img) : scan<Mode::Gouraud>(f, band, sc, img);
        case Shading::Phong:
            return perspective ? scan<Mode::Phong, true>(f, band, sc, img) : scan<Mode::Phong>(f, band, sc, img);
    }
}

}  // namespace sr::softgra
