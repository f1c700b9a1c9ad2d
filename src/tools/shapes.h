#pragma once
/// The generators' geometry (docs/tools.md): a checkerboard, and surfaces of revolution about
/// the y axis, from which the donut, cylinder, sphere and lathe objects are all made.
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "mesh_writer.h"

namespace sr::tools {

/// cos and sin of the angle 2π·k/n, exact (0, ±1) at multiples of a quarter turn.
glm::dvec2 unit_circle(long long k, long long n);

/// NX × NZ squares of side `size` in the plane y = 0, centred on the origin, facing +y;
/// (NX+1)(NZ+1) shared vertices `Vi_k`. Square (i, k) — i along x, k along z, (0, 0) at the
/// smallest x and z — has colour `color1` where i + k is even, else `color2`.
Mesh checkerboard(int nx, int nz, double size, const std::string& color1, const std::string& color2);

/// A point of a profile: radius r ≥ 0 from the y axis, height y.
struct ProfilePoint {
    double r = 0, y = 0;
    bool operator==(const ProfilePoint&) const = default;
};

struct RevolveOptions {
    int segments = 24;          ///< N ≥ 3 steps of 360/N degrees about y
    bool loop = false;          ///< the last profile point joins the first (a closed ring, e.g. a torus)
    bool caps = false;          ///< close an end that is off the axis with one N-gon (not with loop)
    std::string color = "white";
};

/// The surface swept by the profile's segments turning about the y axis. Profile point j at
/// step i is vertex `Vj_i` at rotate-y(360·i/N) of (r, y, 0); a point on the axis is the single
/// vertex `Vj`. Segment j → j+1 gives N quads `Vj_i Vj_i+1 Vj+1_i+1 Vj+1_i`, triangles where one
/// end is on the axis, nothing where both are (or the two points are equal). Polygons face to
/// the right of the walking direction in the (r, y) half plane drawn with r to the right and
/// y up: a solid's profile listed counter-clockwise (bottom to top on its outer wall) faces out.
/// Caps: as if the profile began and ended on the axis at its first and last heights.
Mesh revolve(const std::vector<ProfilePoint>& profile, const RevolveOptions& options);

/// Torus about y: ring radius R, tube radius r < R; NU steps about y, NV about the tube.
Mesh donut(double ring, double tube, int nu, int nv, const std::string& color);
/// Cylinder of radius r about y from y = 0 to h, N sides, two N-gon caps unless `open`.
Mesh cylinder(double radius, double height, int n, bool open, const std::string& color);
/// Sphere of radius r about the origin: NLAT bands from pole to pole (triangles next to the
/// poles, quads between), NLON steps about y.
Mesh sphere(double radius, int nlat, int nlon, const std::string& color);

}  // namespace sr::tools
