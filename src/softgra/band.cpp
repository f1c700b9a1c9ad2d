// softgra's band kernel: the sample rows of one band, each from the paper's active polygon
// list and the active edges of those polygons, the nearest polygon kept along each span
// (a one-row depth buffer), three sample rows summed into a pixel row.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "edges.h"
#include "frame.h"
#include "sr/util/numerics.h"

namespace sr::softgra {

namespace {

/// Where a row crosses an edge.
template <Mode M>
Crossing cross(const Edge& ed, double yc) {
    const double t = yc - ed.y0;
    Crossing c{ed.x0 + t * ed.dx, ed.iz0 + t * ed.diz, glm::vec3(0.0f)};
    if constexpr (kInterpolates<M>) c.a = ed.a0 + static_cast<float>(t) * ed.da;
    return c;
}

/// The samples of polygon `si` between crossings l and r of one row depth-tested into the
/// row. Perspective-correct interpolation (P) divides by the 1/depth of each sample. The
/// crossings come by value: the row's stores cannot alias them, so they stay in registers.
/// Inlined: most spans are a few samples, for which the call cost about as much.
template <Mode M, bool P>
[[gnu::always_inline]] inline void fill_span(const Frame& f, std::uint32_t si, const Crossing l, const Crossing r,
                                             BandScratch& sc) {
    if (!(r.x > l.x)) return;
    const Grid& g = f.grid;
    // Samples whose centre xc satisfies l.x <= xc < r.x.
    const int c0 = ceil_within(l.x - 0.5, g.cbase, g.sx1), c1 = ceil_within(r.x - 0.5, g.cbase, g.sx1);
    if (c0 >= c1) return;
    ++sc.counts.work[Count::Spans];
    const std::int32_t pid = static_cast<std::int32_t>(si);
    const double inv = 1.0 / (r.x - l.x);
    const double diz = (r.iz - l.iz) * inv;
    [[maybe_unused]] const glm::vec3 da = (r.a - l.a) * static_cast<float>(inv);
    const std::size_t k0 = static_cast<std::size_t>(c0 - g.cbase);
    double* const depth = sc.iz.data() + k0;
    std::int32_t* const id = sc.id.data() + k0;
    [[maybe_unused]] glm::vec3* attr = nullptr;  // kept only where interpolated
    if constexpr (kInterpolates<M>) attr = sc.attr.data() + k0;
    double xc = c0 + 0.5;  // exact: stepping by 1 gives each (c + 0.5)
    for (int k = 0; k < c1 - c0; ++k, xc += 1.0) {
        const double t = xc - l.x;
        const double iz = l.iz + t * diz;
        const double cur = depth[k];
        // 1/z larger is nearer; coplanar within rounding: the earlier polygon in the scene
        // wins, the one of lower index in Frame::screen.
        const double tol = numerics::kTie * cur;
        if (iz > cur + tol || (iz >= cur - tol && id[k] > pid)) {
            depth[k] = iz;
            id[k] = pid;
            if constexpr (P) attr[k] = (l.a + static_cast<float>(t) * da) * static_cast<float>(1.0 / iz);
            else if constexpr (kInterpolates<M>) attr[k] = l.a + static_cast<float>(t) * da;
        }
    }
    sc.counts.work[Count::SamplesTested] += static_cast<std::uint64_t>(c1 - c0);
}

/// A polygon that is not two chains: the edges crossing this row, paired left to right
/// into spans (even–odd, so concave polygons and notches are right).
template <Mode M, bool P>
void fill_even_odd(const Frame& f, std::uint32_t si, const Edge* edges, std::uint32_t count, int row, BandScratch& sc) {
    const double yc = row + 0.5;
    sc.crossings.clear();
    for (std::uint32_t e = 0; e < count; ++e)
        if (row >= edges[e].row0 && row < edges[e].row1) sc.crossings.push_back(cross<M>(edges[e], yc));
    if (sc.crossings.size() == 2) {
        if (sc.crossings[1].x < sc.crossings[0].x) std::swap(sc.crossings[0], sc.crossings[1]);
    } else {
        std::sort(sc.crossings.begin(), sc.crossings.end(), [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
    }
    for (std::size_t k = 0; k + 1 < sc.crossings.size(); k += 2)
        fill_span<M, P>(f, si, sc.crossings[k], sc.crossings[k + 1], sc);
}

/// A polygon of two chains: one crossing on each, found by moving each chain's cursor down
/// to this row (the down chain's forward, the up chain's back, through the outline's
/// order). Ordered by x, as the even–odd pairing orders two crossings, so the same span
/// comes out (none where they meet).
template <Mode M, bool P>
void fill_chains(const Frame& f, BandScratch::Active& act, int row, BandScratch& sc) {
    const Edge* e = sc.edges.data() + act.first_edge;
    while (row >= e[act.left].row1) act.left = act.left + 1 == act.count ? 0 : act.left + 1;
    while (row >= e[act.right].row1) act.right = act.right == 0 ? act.count - 1 : act.right - 1;
    const double yc = row + 0.5;
    Crossing l = cross<M>(e[act.left], yc), r = cross<M>(e[act.right], yc);
    if (r.x < l.x) std::swap(l, r);
    fill_span<M, P>(f, act.polygon, l, r, sc);
}

/// One sample row's colours added to the pixel row's sums, each pixel's samples in turn;
/// the row is left cleared for the next (1/depth 0: infinitely far; no polygon).
template <Mode M>
void resolve(const Frame& f, int row, BandScratch& sc) {
    const Grid& g = f.grid;
    const double yc = row + 0.5;
    const std::size_t k0 = static_cast<std::size_t>(g.sx0 - g.cbase);
    double* const depth = sc.iz.data() + k0;
    std::int32_t* const ids = sc.id.data() + k0;
    [[maybe_unused]] const glm::vec3* attr = nullptr;  // kept only where interpolated
    if constexpr (kInterpolates<M>) attr = sc.attr.data() + k0;
    const glm::vec3 background = f.user.background;
    const int ss = g.ss;
    int k = 0;
    for (glm::vec3& pixel : sc.sum) {
        glm::vec3 sum = pixel;
        for (int j = 0; j < ss; ++j, ++k) {
            glm::vec3 color = background;
            const std::int32_t id = ids[k];
            if (id >= 0) {
                if constexpr (M == Mode::Flat) {
                    color = f.flat[static_cast<std::size_t>(id)];
                } else if constexpr (M == Mode::Gouraud) {
                    color = attr[k];
                } else {
                    // The world point on this sample's ray at the interpolated depth.
                    const ScreenPolygon& sp = f.screen[id];
                    Ray ray = f.cam.ray((g.sx0 + k + 0.5) / g.ss, yc / g.ss);
                    glm::dvec3 pos = ray.origin + ray.direction / depth[k];
                    const glm::dvec3 a(attr[k]);
                    const double len = glm::length(a);
                    glm::dvec3 n = len > 0 ? a / len : f.plane(sp).normal;
                    color = f.shade_point(pos, n, f.color(sp), sc.counts.shade);
                    ++sc.counts.work[Count::SamplesShaded];
                }
            }
            sum += color;
            depth[k] = 0.0;
            ids[k] = -1;
        }
        pixel = sum;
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
        if (other != id) color = f.color(f.screen[id >= 0 ? id : other]);
        sc.sum[static_cast<std::size_t>((c + g.cbase - g.sx0) / g.ss)] += color;
    }
}

constexpr std::size_t kFetchPolygon = 16, kFetchCorners = 8;  // entries ahead (measured)

/// The edges of the polygons that have left the active list are dropped once they
/// outnumber the live ones and this many (72 KB): a band's edges then stay within a few
/// times its active polygons' (a cache's worth) instead of growing through every polygon
/// of the band — at 1M polygons megabytes of fresh pages per worker, each a fault.
constexpr std::size_t kKeepEdges = 1024;

/// Moves the active polygons' edges to the front of the band's edges, in the list's order
/// (which is theirs: edges are appended as polygons enter), and drops the rest.
void drop_dead_edges(BandScratch& sc) {
    std::uint32_t to = 0;
    for (BandScratch::Active& act : sc.active) {
        std::copy_n(sc.edges.begin() + act.first_edge, act.count, sc.edges.begin() + to);
        act.first_edge = to;
        to += act.count;
    }
    sc.edges.resize(to);
}

// The band's polygons in the order they enter its active list, into sc.order: by top row,
// ties in scene order (the paper's sorted polygon list). The band's list is in scene order,
// which is the order of their indices in `screen`: a stable counting sort over the rows
// from the highest top down to the band's end, or, where those rows far outnumber the
// polygons (a tall one from far above), a sort of the keys (top row, index).
void order_band(const Frame& f, int band, BandScratch& sc) {
    const std::uint32_t* list = f.band_items.data() + f.band_start[band];
    const std::size_t size = f.band_start[band + 1] - f.band_start[band];
    // Every top row in the list is above the band's end (band_span).
    const std::uint32_t end = static_cast<std::uint32_t>(f.grid.sy0 + (band + 1) * kBandRows * f.grid.ss);
    std::uint32_t lo = end;
    sc.keys.resize(size);
    for (std::size_t k = 0; k < size; ++k) {
        const std::uint32_t top = static_cast<std::uint32_t>(f.screen[list[k]].top);
        lo = std::min(lo, top);
        sc.keys[k] = std::uint64_t(top) << 32 | list[k];
    }
    sc.order.resize(size);
    const std::size_t rows = end - lo;
    if (rows > 4 * size + 1024) {
        std::sort(sc.keys.begin(), sc.keys.end());
        for (std::size_t k = 0; k < size; ++k) sc.order[k] = static_cast<std::uint32_t>(sc.keys[k]);
        return;
    }
    sc.rows.assign(rows + 1, 0);
    for (const std::uint64_t key : sc.keys) ++sc.rows[(key >> 32) - lo + 1];
    for (std::size_t r = 1; r <= rows; ++r) sc.rows[r] += sc.rows[r - 1];
    for (const std::uint64_t key : sc.keys) sc.order[sc.rows[(key >> 32) - lo]++] = static_cast<std::uint32_t>(key);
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
    // The rows start cleared; resolving a row clears it (and the wireframe's code here).
    sc.iz.assign(cols, 0.0);
    sc.id.assign(cols, -1);
    if constexpr (kInterpolates<M>) sc.attr.resize(cols);
    sc.sum.assign(static_cast<std::size_t>(g.win.width()), glm::vec3(0.0f));
    sc.active.clear();
    sc.edges.clear();
    if constexpr (M == Mode::Wire) sc.history.assign(static_cast<std::size_t>(g.ss) * cols, -1);
    order_band(f, band, sc);
    const std::uint32_t* list = sc.order.data();
    const std::size_t size = sc.order.size();
    std::size_t next = 0;
    for (int row = row_begin - pre; row < row_end; ++row) {
        ++sc.counts.work[Count::SubLines];
        // Active polygon list: enter at the top row (its edges are made then), leave
        // after the bottom row.
        while (next < size && f.screen[list[next]].top <= row) {
            // Entering touches memory all over the frame: the polygons some entries on are
            // asked for ahead, their corners' data nearer.
            if (next + kFetchPolygon < size) __builtin_prefetch(&f.screen[list[next + kFetchPolygon]]);
            if (next + kFetchCorners < size) Outline<M, P>(f, f.screen[list[next + kFetchCorners]]).prefetch();
            const std::uint32_t i = list[next++];
            const ScreenPolygon& sp = f.screen[i];
            const std::uint32_t first = static_cast<std::uint32_t>(sc.edges.size());
            const MadeEdges made = make_edges<M, P>(f, sp, sc.edges);
            const Chains chains = find_chains(sc.edges.data() + first, made, sp.top, sp.bottom);
            sc.active.push_back({i, first, made.count, chains.left, chains.right, sp.bottom});
        }
        // Each active polygon's spans; those whose last row is past leave, in one pass
        // that keeps the list's order.
        std::size_t kept = 0, live = 0;
        for (std::size_t a = 0; a < sc.active.size(); ++a) {
            BandScratch::Active act = sc.active[a];
            if (act.bottom <= row) continue;
            if (act.left != kNone) fill_chains<M, P>(f, act, row, sc);
            else fill_even_odd<M, P>(f, act.polygon, sc.edges.data() + act.first_edge, act.count, row, sc);
            sc.active[kept++] = act;
            live += act.count;
        }
        sc.active.resize(kept);
        if (sc.edges.size() > 2 * live + kKeepEdges) drop_dead_edges(sc);
        if constexpr (M == Mode::Wire) {
            if (row >= row_begin) resolve_wireframe(f, row, sc);
            std::copy(sc.id.begin(), sc.id.end(), sc.history.begin() + static_cast<std::ptrdiff_t>((row % g.ss) * cols));
            std::fill(sc.iz.begin(), sc.iz.end(), 0.0);
            std::fill(sc.id.begin(), sc.id.end(), -1);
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
