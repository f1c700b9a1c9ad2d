#pragma once
/// Every tolerance the renderers use, and the predicates built on them, in one place; each
/// is relative (to a size, a depth, a magnitude) so that a scene scaled or moved far from
/// the origin renders the same. docs/numerics.md gives the reasoning and the tests.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace sr::numerics {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

/// Two depths (or ray parameters) within this relative distance are a tie, resolved by the
/// lower polygon index in both renderers: coplanar polygons, whose depths differ only by
/// rounding, always show the same one.
constexpr double kTie = 1e-9;
/// Whether `a` is nearer than `b` by more than a tie.
inline bool nearer(double a, double b) { return a < b - kTie * b; }
/// Whether `a` and `b` tie (neither is nearer by more than kTie of `b`).
inline bool ties(double a, double b) { return a >= b - kTie * b && a <= b + kTie * b; }

/// softgra's near plane, as a fraction of the scene's extent seen from the eye: clips only
/// what is practically at the eye.
constexpr double kNearPlane = 1e-7;
/// softgra's guard band: polygons reaching further than this many samples from the image
/// centre are clipped there, so that every screen coordinate and its single-precision
/// attributes stay far inside float range (only a tiny fov or a vertex at the eye gets there).
constexpr double kGuardBandSamples = 281474976710656.0;  // 2^48

/// A light within this many ulps of the point's and light's magnitudes (over their
/// distance) of the shaded plane counts as in the plane: no diffuse, no specular.
constexpr double kLightInPlaneUlps = 64;

/// raca's shadow rays start off the surface by this fraction of the scene's size ...
constexpr double kShadowOffsetScene = 1e-9;
/// ... plus this many ulps of the point's largest coordinate (above the rounding of a hit
/// point computed as eye + t·dir).
constexpr double kShadowOffsetUlps = 1024;
/// A shadow segment stops this fraction short of the light: a light lying on a surface is
/// not shadowed by that surface.
constexpr double kShadowSegmentEnd = 1e-9;

/// raca's convexity tests: a vertex this fraction of the scene's radius in front of a
/// plane still counts as behind it (the rounding of a plane through distant corners).
constexpr double kConvexTolerance = 1e-9;

/// A polygon whose Newell vector is no longer than this times its perimeter² has zero area.
constexpr double kZeroArea = 1e-12;
/// Bounding-sphere radii are rounded up by this fraction, so no corner falls outside.
constexpr double kSphereMargin = 1e-12;
/// A vertex normal whose sum of unit plane normals is shorter than this is zero (they cancel).
constexpr double kVertexNormalCancel = 1e-9;
/// An `up` within this sine of the viewing direction is parallel to it.
constexpr double kUpParallel = 1e-9;

/// A positive length below any the renderers meet: added to radii so that the sphere of a
/// single point still encloses it, and the near plane's floor.
constexpr double kTinyLength = 1e-300;
/// polygon_shape measures a polygon whose extent is above kRescaleAbove or below
/// kRescaleBelow on its points scaled by a power of two: its perimeter² and area stay finite
/// and normal.
constexpr double kRescaleAbove = 1e60;
constexpr double kRescaleBelow = 1e-60;
/// Smooth normals: a point within this fraction of a polygon's size of a corner is at the
/// corner, and one whose angle to an edge has a sine below it is on the edge.
constexpr double kAtCorner = 1e-12;
/// A ray–box test widens the far slab bound by this many ulps, so that rounding never culls
/// a hit on a box's face.
constexpr double kBoxUlps = 4;
/// raca's placed copies: the object-space ray and the placed corners are off by at most
/// this many ulps of the magnitudes involved (a 4-term product loses 4), which pads the
/// object-space boxes.
constexpr double kInstanceUlps = 8;
/// A placed copy's linear part, scaled to unit size, with a determinant below this is
/// singular (a zero scale): it is tested without its hierarchy.
constexpr double kSingularDeterminant = 1e-200;

/// lint's default thresholds (docs/lint.md): a corner farther from the Newell plane than
/// kLintPlanarity × the polygon's size; a sliver's area / longest edge² below kLintSliver;
/// a corner turning the wrong way by a sine above kLintReflex; a T-junction's vertex within
/// kLintOnEdge × the edge's length; the vertex grid's cell no smaller than kLintGridFloor ×
/// the object's extent.
constexpr double kLintPlanarity = 1e-6;
constexpr double kLintSliver = 1e-3;
constexpr double kLintReflex = 1e-9;
constexpr double kLintOnEdge = 1e-6;
constexpr double kLintGridFloor = 1e-9;

/// The largest magnitude of a world coordinate (scene, eye, lights): the renderers square
/// distances, and three squares of differences of such coordinates stay finite.
constexpr double kMaxCoordinate = 1e150;

/// The largest magnitude of `v`'s components.
inline double max_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

/// Whether every component of `p` is finite and within kMaxCoordinate.
inline bool within_coordinate_range(const glm::dvec3& p) {
    return std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate && std::abs(p.z) <= kMaxCoordinate;
}

/// `v`'s length, without overflow or underflow for any finite components (scaled by its
/// largest component first).
inline double safe_length(const glm::dvec3& v) {
    const double m = max_abs(v);
    return m > 0 && std::isfinite(m) ? m * glm::length(v / m) : m;
}

/// `v` made unit, for any finite components not all zero: v / |v| where |v| cannot
/// overflow or underflow, else scaled by its largest component first (so neither 1e300 nor
/// 1e-300 components go wrong); zero for a zero vector.
inline glm::dvec3 safe_normalize(const glm::dvec3& v) {
    const double m = max_abs(v);
    if (!(m > 0) || !std::isfinite(m)) return glm::dvec3(0.0);
    if (m > 1e-150 && m < 1e150) return v / glm::length(v);
    const glm::dvec3 s = v / m;
    return s / glm::length(s);
}

}  // namespace sr::numerics
