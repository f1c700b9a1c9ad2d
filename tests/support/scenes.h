#pragma once
/// Scenes the renderer tests share, built as reference meshes (reference.h) with the views
/// that go with them.
#include <cstdint>
#include <functional>
#include <string>

#include "support/reference.h"

namespace ref {

inline const Color kRed = rgb(255, 0, 0);        ///< pure red
inline const Color kGreen = rgb(0, 255, 0);      ///< pure green
inline const Color kBlue = rgb(0, 0, 255);       ///< pure blue
inline const Color kWhite = rgb(255, 255, 255);  ///< white

/// Ambient 1 and no lights: every sample shows its polygon's colour exactly.
Params unlit(dvec3 eye = {0, 0, 5}, dvec3 look = {0, 0, 0});

/// A cube [-h, h]^3 about `c` made of 6 separately defined squares (no shared vertices),
/// faces outward, one colour per axis.
Mesh cube(dvec3 c, double h, const Color& cx, const Color& cy, const Color& cz);

/// An n×n checkerboard of separately defined squares of side `side` in the plane y = y0,
/// centred on the origin, facing +y.
Mesh checker(int n, double side, double y0, const Color& a, const Color& b);

/// A sphere of radius r about c in `bands` bands of latitude and `slices` of longitude:
/// quads, triangles at the poles, facing outward. Neighbours' corners are the same points,
/// so Mesh::shared_text makes a smooth mesh of it.
Mesh globe(dvec3 c, double r, int bands, int slices, const Color& color);

/// A cube standing on a checkerboard, lit by two lights: the scene most tests reuse.
Mesh cube_on_checker();
/// The view and lights of cube_on_checker().
Params cube_on_checker_view();

/// A grey 6×6 floor in y = 0 and a square of colour `c` over [x0, x1] × [z0, z1] at y = 1.
Mesh floor_and_square(const Color& c, double x0, double z0, double x1, double z1);

/// The text of `define NAME … defend;` for a sheet over a grid of (columns + 1) × (rows + 1)
/// shared vertices, vertex (i, j) at (i step, j step, height(i, j)): each cell of row j a
/// quad (#A0C0E0) where quads(j), else two triangles (#E0A060, #60E0A0).
std::string sheet_definition(const std::string& name, int columns, int rows, double step,
                             const std::function<double(int, int)>& height, const std::function<bool(int)>& quads);

/// The closed cube [-1, 1]^3, one colour per axis, for looking at from inside.
Mesh closed_cube();
/// The eye and one light inside closed_cube(), a wide view of its walls.
Params inside_closed_cube_view();

/// Two overlapping squares in one slanted plane, whose hit distances differ only by rounding.
struct CoplanarPair {
    dvec3 e1, e2;          ///< the plane's axes (its normal is normalize(0.3, 0.4, 0.866))
    Mesh mesh;             ///< red [-1, 0.4]² and green [-0.4, 1]² in plane coordinates
    bool swapped = false;  ///< green is first in the scene
    /// Whether the plane point `p` lies inside the overlap [-0.4, 0.4]².
    bool in_overlap(const dvec3& p) const;
    /// Whether a pixel has the colour of the polygon first in the scene (red has no green,
    /// green no red).
    bool first_wins(const glm::vec3& p) const { return swapped ? p.g > 0 && p.r == 0 : p.r > 0 && p.g == 0; }
};
/// The pair, red first in the scene (or green first, `swapped`).
CoplanarPair coplanar_pair(bool swapped);
/// A view of coplanar_pair() with one light and no highlight.
Params coplanar_pair_view();

/// A small deterministic pseudo-random number in [0, 1).
struct Lcg {
    std::uint64_t state;  ///< the generator's state
    explicit Lcg(std::uint64_t seed) : state(seed) {}
    /// The next number.
    double next() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
    }
};

}  // namespace ref
