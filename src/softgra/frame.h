#pragma once
/// softgra's frame: what the set-up (setup.cpp) makes once and the band kernel (band.cpp)
/// reads — the polygons on the sample grid, in scene order, with the shared projections
/// and attributes of their corners, and each band's list of the polygons reaching into it
/// (which the band sorts by top row as its scan starts).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/geometry/camera.h"
#include "sr/geometry/placed_scene.h"
#include "sr/geometry/shading.h"
#include "sr/geometry/vertex_normals.h"
#include "sr/softgra/scanline.h"
#include "sr/util/big_array.h"

namespace sr::softgra {

/// A corner on the sample grid: position, 1/depth, attribute.
struct SVtx {
    double x, y, iz;
    glm::dvec3 a;
};

/// The projection of a placed vertex onto the sample grid, shared by its polygons.
struct Projected {
    double x, y, iz;
};

/// A polygon's plane (Gouraud and Phong need every copy's planes before any is drawn).
struct Plane {
    glm::dvec3 normal;  ///< zero for a zero-area polygon
    double offset;
};

constexpr std::uint32_t kNone = ~0u;

/// A polygon ready for scanning. Its edges are made when it enters a band's active list,
/// from its vertices' shared projections — or, if it was clipped, from the outline kept
/// for it (Frame::extra) — so no edge list of the whole scene is kept.
struct ScreenPolygon {
    int top, bottom;             ///< sample rows [top, bottom)
    std::uint32_t placement;     ///< its copy
    std::uint32_t local;         ///< its index in that copy's object
    std::uint32_t corner_base;   ///< Gouraud: its first value in Frame::corner_values, or kNone: its vertices' own
    std::uint32_t extra;         ///< a clipped outline's first corner in Frame::extra, or kNone
    std::uint32_t extra_count;   ///< and its corner count
    float facing;                ///< +1 if the eye sees the front, -1 the back
};
// 32 bytes: at 1M polygons the scan's and the sort's reads, and the set-up's fresh pages,
// are 32 MB of these. Flat's intensity is kept apart (Frame::flat), a colour in the object.
static_assert(sizeof(ScreenPolygon) == 32);

/// ceil(v) clamped to [lo, hi] (0 <= lo <= hi), as clamping after std::ceil gives it —
/// clamped first, so that an integer conversion rounds (SSE2 has no rounding instruction).
inline int ceil_within(double v, int lo, int hi) {
    const double c = std::clamp(v, static_cast<double>(lo), static_cast<double>(hi));
    const int i = static_cast<int>(c);  // c >= 0: truncation is floor
    return i + (i < c ? 1 : 0);
}

/// The sample grid of the image (or of its --crop window).
struct Grid {
    int ss = 1;        ///< samples per pixel along each axis
    int w = 0, h = 0;  ///< the full image, in pixels
    int sh = 0;        ///< its height in sample rows
    PixelWindow win;   ///< the pixels rendered
    int sx0 = 0, sx1 = 0, sy0 = 0;  ///< the window on the sample grid
    int cbase = 0;                  ///< the first sample column scanned (wireframe scans a margin)
    Grid(int width, int height, const Options& opt);
    /// The first sample row whose centre is at or below y (the top-left fill rule), in [0, sh].
    int row_of(double y) const { return ceil_within(y - 0.5, 0, sh); }
};

struct Frame {
    const PlacedScene& scene;
    const UserSettings& user;
    const Options& opt;
    Grid grid;
    Camera cam;
    Lighting lighting;
    Crease crease;                           ///< the rule of the vertex normals (user.crease)
    std::vector<std::uint64_t> vertex_base;  ///< per placement: its first vertex in the arrays below
    std::vector<std::uint64_t> plane_base;   ///< per placement: its first polygon in `planes`
    BigArray<Projected> projected;           ///< per vertex of a copy in view (those behind the near plane unread)
    BigArray<glm::dvec3> normals;            ///< Gouraud, Phong: unit vertex normals (zero where they cancel)
    /// With a crease, Gouraud and Phong: the unit normal at each corner of a copy in view, in
    /// its object's corner order, from corner_base[placement] on (`normals` then holds, for
    /// Gouraud, the normal at the corner of each vertex's first polygon).
    BigArray<glm::dvec3> corner_normals;
    std::vector<std::uint64_t> corner_base;
    BigArray<Plane> planes;                  ///< Gouraud, Phong: per polygon of a copy in view
    /// Gouraud: the intensity at each vertex, shaded for the colour and side of the first
    /// polygon around it (`vertex_polygon`, its index in the copy's object, kNone where no
    /// value is kept) seen from side `vertex_facing`.
    BigArray<glm::vec3> vertex_value;
    BigArray<std::uint32_t> vertex_polygon;
    BigArray<std::int8_t> vertex_facing;
    BigArray<glm::vec3> corner_values;       ///< Gouraud: the corners of polygons whose vertices' values do not serve
    /// The drawn polygons, in scene order (with the unused slots of those culled between:
    /// each range of the set-up writes its own). Scene order is flatten's: copies in order,
    /// each copy's polygons its object's, in order; of two polygons the one of lower index
    /// here comes first, and wins a depth tie.
    BigArray<ScreenPolygon> screen;
    BigArray<glm::vec3> flat;                ///< Flat: per screen polygon, its intensity (else empty)
    BigArray<SVtx> extra;                    ///< the outlines of clipped polygons
    /// Per band b: the polygons reaching into it, in scene order (its scan orders them by
    /// top row): band_items[band_start[b] .. band_start[b + 1]) are indices in `screen`.
    std::vector<std::size_t> band_start;
    BigArray<std::uint32_t> band_items;

    Frame(const PlacedScene& s, const UserSettings& u, int width, int height, const Options& o);

    /// The corner `k` (in drawing order) of screen polygon `sp`: its index in its object's
    /// corners. A reflection turns counter-clockwise into clockwise: the corners are taken in
    /// reverse.
    std::uint32_t corner_index(const ScreenPolygon& sp, std::uint32_t k) const {
        const Placement& pl = scene.placements()[sp.placement];
        const StoredObject& o = scene.objects()[pl.object];
        return pl.mirrored ? o.starts[sp.local + 1] - 1 - k : o.starts[sp.local] + k;
    }
    /// The same corner's vertex in its object.
    std::uint32_t corner_vertex(const ScreenPolygon& sp, std::uint32_t k) const {
        return scene.objects()[scene.placements()[sp.placement].object].corners[corner_index(sp, k)];
    }
    /// Gouraud, Phong: the unit normal at corner `c` (in its object's corners) of copy
    /// `placement`: its vertex's, or with a crease its own; zero where the normals cancel.
    const glm::dvec3& smooth_normal(std::uint32_t placement, std::uint32_t c) const {
        if (!crease.none()) return corner_normals[corner_base[placement] + c];
        return normals[vertex_base[placement] + scene.objects()[scene.placements()[placement].object].corners[c]];
    }
    /// Its polygon's colour (the object's).
    const glm::vec3& color(const ScreenPolygon& sp) const {
        return scene.objects()[scene.placements()[sp.placement].object].colors[sp.local];
    }
    std::uint32_t corner_count(const ScreenPolygon& sp) const {
        const StoredObject& o = scene.objects()[scene.placements()[sp.placement].object];
        return o.starts[sp.local + 1] - o.starts[sp.local];
    }
    /// Phong: the unit normal at corner `k`, turned toward the eye: smooth_normal, or the
    /// polygon's where that is zero.
    glm::dvec3 corner_normal(const ScreenPolygon& sp, std::uint32_t k) const;
    const Plane& plane(const ScreenPolygon& sp) const { return planes[plane_base[sp.placement] + sp.local]; }
    /// Gouraud: the intensity at corner `k`.
    glm::vec3 corner_value(const ScreenPolygon& sp, std::uint32_t k) const {
        return sp.corner_base != kNone ? corner_values[sp.corner_base + k]
                                       : vertex_value[vertex_base[sp.placement] + corner_vertex(sp, k)];
    }
    /// Intensity at world point `p`, normal `n` (turned toward the eye), colour `c`.
    glm::vec3 shade_point(const glm::dvec3& p, const glm::dvec3& n, const glm::vec3& c, ShadeCounts& counts) const;
};

constexpr int kBandRows = 8;  // pixel rows per band: the unit of parallel work of the scan

inline int band_count(const Grid& g) { return (g.win.height() + kBandRows - 1) / kBandRows; }

/// The bands screen polygon sp reaches into, [first, last] (none where last < first): those
/// holding the rows its edges cross, and for the wireframe the ss rows below its last, whose
/// samples compare with those above. Rows above the window count as the first band's.
struct BandSpan {
    int first, last;
};
inline BandSpan band_span(const Grid& g, const ScreenPolygon& sp, bool wireframe, int bands) {
    const int band_rows = kBandRows * g.ss;
    const int last_row = sp.bottom - 1 + (wireframe ? g.ss : 0);
    if (last_row < g.sy0) return {0, -1};  // wholly above the window
    return {std::max(0, sp.top - g.sy0) / band_rows, std::min((last_row - g.sy0) / band_rows, bands - 1)};
}

/// The set-up's join and the band lists' pass run on the calling thread below this many
/// items (2^18): a few milliseconds, less than a wait for a worker that has lost its core.
constexpr std::uint64_t kAloneBelow = std::uint64_t{1} << 18;

/// Makes the frame's screen polygons, their attributes and the bands' lists (setup.cpp).
void set_up(Frame& f, Counts& counts);

/// Where one range of the set-up wrote its drawn polygons: screen[begin .. begin + count).
struct Slots {
    std::uint32_t begin, count;
};

/// How many of one range's drawn polygons reach into each band, counted as the set-up
/// makes them: count[b - first] for the bands from `first` on that any of them reaches.
struct BandReach {
    int first = 0;
    std::vector<std::uint32_t> count;
    void add(BandSpan s) {
        if (s.last < s.first) return;
        if (count.empty()) first = s.first;
        if (s.first < first) {
            count.insert(count.begin(), static_cast<std::size_t>(first - s.first), 0);
            first = s.first;
        }
        const std::size_t end = static_cast<std::size_t>(s.last - first) + 1;
        if (count.size() < end) count.resize(end, 0);
        for (int b = s.first; b <= s.last; ++b) ++count[static_cast<std::size_t>(b - first)];
    }
};

/// Makes each band's list of the drawn polygons reaching into it, in scene order: range k
/// wrote drawn[k] and reaches the bands reach[k] counts (order.cpp).
void make_band_lists(Frame& f, const std::vector<Slots>& drawn, std::vector<BandReach> reach);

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

struct Crossing {
    double x, iz;
    glm::vec3 a;
};

/// One worker's scratch for the bands it scans: a sample row of depth, polygon and
/// attribute, the wireframe's last rows, a pixel row's sum, the active lists.
struct BandScratch {
    std::vector<double> iz;
    std::vector<std::int32_t> id;  ///< the screen polygon seen, -1 for none
    std::vector<glm::vec3> attr;
    std::vector<std::int32_t> history;  ///< wireframe: the ids of the last ss rows, a ring of rows
    std::vector<glm::vec3> sum;
    struct Active {
        std::uint32_t polygon;            ///< in Frame::screen
        std::uint32_t first_edge, count;  ///< in `edges`
        /// Two chains (edges.h): each one's edge at the row, from first_edge; kNone: the
        /// even–odd pairing.
        std::uint32_t left, right;
        int bottom;                       ///< the polygon's last row + 1
    };
    std::vector<std::uint32_t> order;  ///< the band's polygons by top row, ties in scene order
    std::vector<std::uint64_t> keys;   ///< order_band's: top row << 32 | index in `screen`
    std::vector<std::uint32_t> rows;   ///< order_band's counts per top row
    std::vector<Active> active;        ///< the active polygon list
    std::vector<Edge> edges;           ///< the active polygons' edges (this band's)
    std::vector<Crossing> crossings;   ///< the active edges of one polygon on this row
    Counts counts;
};

/// Scans band `band` into `img` (band.cpp).
void scan_band(const Frame& f, int band, BandScratch& scratch, Image& img);

}  // namespace sr::softgra
