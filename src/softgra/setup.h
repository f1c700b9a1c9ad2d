#pragma once
// softgra's set-up, one class in three files by concept: setup.cpp (the copies in view,
// their vertices placed and projected, the ranges' results joined, then the bands' lists),
// vertex_shading.cpp (planes, vertex normals with or without a crease, Gouraud's vertex
// intensities) and prepare.cpp (each polygon culled, clipped and put on the sample grid).
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "clip.h"
#include "frame.h"
#include "sr/geometry/vertex_normals.h"
#include "sr/util/big_array.h"

namespace sr::softgra {

/// A piece of work: a range of one copy's vertices or polygons.
struct Range {
    std::uint32_t placement, begin, end;
};

/// What preparing one range of polygons produced besides its screen polygons (written to
/// its own slots of Frame::screen): the few outlines and corner values they need.
struct Part {
    Slots drawn{0, 0};
    std::vector<SVtx> extra;
    std::vector<glm::vec3> corner_values;
    std::vector<std::uint32_t> indexing;  ///< its drawn polygons with an outline or values in the two above
    BandReach reach;                      ///< the bands its drawn polygons reach into
    Counts counts;
};

/// One copy's set-up arrays, indexed by the copy's own vertex and polygon numbers: the
/// frame's (from the copy's first vertex and polygon), or a worker's scratch for those the
/// scan does not read, where one task sets the copy up whole (they then stay in cache, and
/// no page of the frame's is touched for them).
struct CopyArrays {
    glm::dvec3* world = nullptr;              ///< the placed vertices
    Plane* planes = nullptr;                  ///< Gouraud, Phong
    glm::dvec3* normals = nullptr;            ///< Gouraud, Phong: unit vertex normals (zero where they cancel)
    std::uint32_t* vertex_polygon = nullptr;  ///< Gouraud: Frame::vertex_polygon
    std::int8_t* vertex_facing = nullptr;     ///< Gouraud: Frame::vertex_facing
    std::uint8_t* codes = nullptr;            ///< where each placed vertex lies against the view (ViewCode bits)
};

/// Where a placed vertex lies against the view, as place() finds it in camera space: each
/// polygon's culling and clipping then combine its corners' bits instead of placing them
/// again.
enum ViewCode : std::uint8_t {
    kInFront = 1,   ///< at or beyond the near plane
    kBeyond = 2,    ///< in front and beyond the guard band
    kRightOf = 4,   ///< right of the view (x > right·z), and so on
    kLeftOf = 8,
    kAbove = 16,
    kBelow = 32,
    kOutside = kRightOf | kLeftOf | kAbove | kBelow,  ///< all corners beyond one of these: out of view
};

/// A worker's room for the CopyArrays of the copies it sets up, reused copy after copy.
struct CopyScratch {
    std::vector<glm::dvec3> world, normals;
    std::vector<Plane> planes;
    std::vector<std::uint32_t> vertex_polygon;
    std::vector<std::int8_t> vertex_facing;
    std::vector<std::uint8_t> codes;
};

class SetUp {
public:
    SetUp(Frame& f);

    void run(Counts& c);

private:
    enum class Mode { Flat, Gouraud, Phong, Wire };

    /// Which copies can show anything: the box of a copy wholly behind the near plane, or
    /// wholly beyond one side of the view, culls all its polygons at once.
    void visible_copies(Counts& c);

    /// Copy `pi`'s arrays in the frame's.
    CopyArrays frame_arrays(std::uint32_t pi);

    /// Copy `pi`'s arrays in `s` where the scan does not read them, else in the frame's.
    CopyArrays scratch_arrays(std::uint32_t pi, CopyScratch& s);

    /// The vertices of range `r` placed in the world, projected onto the sample grid and
    /// given their view codes.
    void place(const Range& r, const CopyArrays& a);

    /// The corners of polygon `k` of a copy placed at `world`, in drawing order.
    void corners_of(const Placement& pl, const StoredObject& o, std::uint32_t k, const glm::dvec3* world,
                    std::vector<glm::dvec3>& out) const;

    /// Gouraud and Phong: the frame's room for the planes, normals and (Gouraud) intensities
    /// of the copies in view; with a crease, the polygons at each vertex of every object in
    /// view (`around_`) and the room for the normals of the corners in view.
    void attributes_set_up();

    /// Gouraud and Phong: the planes of range `r` of a copy's polygons.
    void planes_of(const Range& r, const CopyArrays& a);

    /// Gouraud and Phong, once copy `pi`'s planes are made: each vertex's normal — the
    /// normalized sum of the unit normals of its copy's polygons around it, summed in polygon
    /// order as the paper's flattening sums them (vertex_normals.h), or with a crease each
    /// corner's — and for Gouraud each vertex's first polygon.
    void normals_of(std::uint32_t pi, const CopyArrays& a);

    /// Gouraud, once the normals are made: the intensity at each vertex of range `r`, for
    /// the colour, side and normal of the first polygon around it (other polygons shade it
    /// themselves where theirs differ).
    void values_of(const Range& r, const CopyArrays& a, ShadeCounts& c);

    /// With a crease: the normal at each corner of copy `pi` from its planes; for Gouraud,
    /// each vertex's normal becomes the one at its first polygon's corner.
    void crease_normals(std::uint32_t pi, const VertexPolygons& around, const CopyArrays& a);

    /// The view code of camera-space point `q`.
    std::uint8_t view_code(const glm::dvec3& q) const {
        const bool front = q.z >= near_;
        return static_cast<std::uint8_t>((front ? kInFront : 0) | (front && beyond_guard(q, guard_) ? kBeyond : 0) |
                                         (q.x > right_ * q.z ? kRightOf : 0) | (q.x < left_ * q.z ? kLeftOf : 0) |
                                         (q.y > top_ * q.z ? kAbove : 0) | (q.y < bottom_ * q.z ? kBelow : 0));
    }

    /// Which side of a polygon the eye sees: +1 the front, -1 the back.
    double facing_of(const Plane& p) const { return glm::dot(p.normal, f_.user.eye) - p.offset >= 0 ? 1.0 : -1.0; }

    /// Gouraud: whether vertex `v` of a copy keeps the intensity of a polygon of `color`
    /// seen from side `facing` (its value was shaded for that colour and side: the same bits).
    bool keeps_value(const CopyArrays& a, std::uint32_t v, const glm::vec3& color, double facing,
                     const StoredObject& o) const {
        return a.vertex_facing[v] == static_cast<std::int8_t>(facing) && o.colors[a.vertex_polygon[v]] == color;
    }

    /// Gouraud: the intensity at vertex `v` of a copy whose first vertex is `vb`, normal `n`
    /// (Frame::smooth_normal), for a polygon of `color`, plane `p`, seen from side `facing`
    /// (shaded here where the vertex keeps no value for it).
    glm::vec3 corner_value(const CopyArrays& a, std::uint32_t v, std::uint64_t vb, const glm::dvec3& n,
                           const glm::vec3& color, double facing, const Plane& p, const StoredObject& o,
                           ShadeCounts& c) const;

    // Culling, near clipping, vertex shading and the rows of one range of polygons.
    void prepare(const Range& r, const CopyArrays& a, Part& out);

    /// The ranges' counts summed, and their outlines and corner values gathered into the
    /// frame's arrays (the screen polygons' indices moved with them).
    void join(std::vector<Part>& parts, Counts& c);

    Frame& f_;
    const Grid& g_;
    const PlacedScene& s_;
    Mode shading_;
    double near_, guard_, left_, right_, top_, bottom_;
    std::vector<std::uint32_t> visible_;  // the copies in view, in scene order
    std::vector<VertexPolygons> around_;  // with a crease: per object in view, the polygons at each vertex
    std::uint64_t vertex_count_ = 0, plane_count_ = 0;
    BigArray<glm::dvec3> world_;          // per vertex of a copy in view (the frame's arrays: only large copies touch it)
    BigArray<std::uint8_t> codes_;        // likewise
};

}  // namespace sr::softgra
