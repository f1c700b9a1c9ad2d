#pragma once
/// An independent reference for the renderer tests (softgra, raca, stiff, crop): the camera
/// of docs/user-file.md, the model of docs/illumination.md and a brute-force ray caster,
/// written again in double precision. It shares no code with the renderers: the tests
/// compare the renderers against it, so a bug in the renderers' shared pieces shows up here.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace ref {

using glm::dvec2;
using glm::dvec3;

/// A number as text that parses back to the same double.
inline std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
/// Three numbers as text, each parsing back to the same double.
inline std::string vec(const dvec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

/// A colour given as #RRGGBB, with its 0..1 value (byte / 255, docs/scene-format.md).
struct Color {
    std::string text;  ///< `#RRGGBB`
    dvec3 value;       ///< each byte / 255
};
/// The colour of bytes r, g, b (bytes: `#RRGGBB` always fits).
inline Color rgb(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02X%02X%02X", r, g, b);
    return {buf, dvec3(r, g, b) / 255.0};
}

/// A light of the user file.
struct LightDef {
    dvec3 position;                   ///< where it is
    double intensity = 1.0;           ///< Ip
    Color color = rgb(255, 255, 255);  ///< Lc
};

/// Everything a user file holds, kept here so the reference never reads the parser's output.
struct Params {
    dvec3 eye{0, 0, 5}, look{0, 0, 0}, up{0, 1, 0};  ///< the camera
    double fov = 45;                                  ///< vertical field of view, degrees
    std::vector<LightDef> lights{};                   ///< the lights, in the file's order
    double ambient = 0.1, kd = 0.7, ks = 0.3, gloss = 10, shadow = 0.5;  ///< the model's constants
    Color background = rgb(0, 0, 0);                  ///< what a ray that meets nothing sees

    /// The user file, with every position mapped p -> p·s + t (the scene's `scale s translate t`).
    std::string text(dvec3 t = dvec3(0), double s = 1) const;
    /// The same view and lights with every position mapped p -> p·s + t.
    Params moved(dvec3 t, double s) const;
};

/// The model of docs/illumination.md: I = Ia·C + Σ S_i·Ip_i·Lc_i ⊙ (kd·C·max(0, L·N) + ks·(R·V)^n), clamped per channel.
/// `n` is either side's unit normal; it is turned toward the eye here. `S` (if given) is
/// the shadow factor per light.
dvec3 shade(const Params& s, const dvec3& p, dvec3 n, const dvec3& c, const std::vector<double>& S = {});

/// The camera of docs/user-file.md, written out again.
struct View {
    dvec3 eye, f, r, u;  ///< the eye, and the forward, right and up unit vectors
    int w, h;            ///< the image's size in pixels
    double scale;        ///< pixels per unit at depth 1
    View(const Params& s, int width, int height);
    /// Direction of the ray through image point (x, y) (x from the left edge, y from the top).
    dvec3 dir(double x, double y) const { return f + ((x - 0.5 * w) / scale) * r + ((0.5 * h - y) / scale) * u; }
    /// Image point of a world point in front of the eye.
    dvec2 project(const dvec3& p) const;
    /// Depth of a world point along the viewing direction.
    double depth(const dvec3& p) const;
};

/// A set of polygons, each with its own vertices (no vertex is shared, so every vertex
/// normal is the plane normal), written as an object file.
struct Mesh {
    /// One polygon.
    struct Poly {
        Color color;             ///< its colour
        std::vector<dvec3> pts;  ///< its corners, counter-clockwise seen from its front
        dvec3 normal;            ///< unit, from the counter-clockwise order
    };
    std::vector<Poly> polys;  ///< in scene order

    /// Adds a polygon of colour `c` with corners `pts`.
    Mesh& poly(const Color& c, std::vector<dvec3> pts);
    /// An axis-aligned rectangle in the plane z = z0 from (x0, y0) to (x1, y1), facing +z.
    Mesh& rect_z(const Color& c, double x0, double y0, double x1, double y1, double z0) {
        return poly(c, {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}});
    }
    /// A rectangle in the plane y = y0 from (x0, z0) to (x1, z1), facing +y.
    Mesh& rect_y(const Color& c, double x0, double z0, double x1, double z1, double y0) {
        return poly(c, {{x0, y0, z1}, {x1, y0, z1}, {x1, y0, z0}, {x0, y0, z0}});
    }
    /// Adds the polygons of `o` after these.
    Mesh& append(const Mesh& o) {
        polys.insert(polys.end(), o.polys.begin(), o.polys.end());
        return *this;
    }
    /// The object file: the polygons in one object `base` (in this order: the scene
    /// order), placed by `scene` with `scale s translate t`.
    std::string text(dvec3 t = dvec3(0), double s = 1) const;
    /// The same, but corners at the same point are one vertex (named in the order first
    /// met), shared by the polygons there: they average their normals at it.
    std::string shared_text(dvec3 t = dvec3(0), double s = 1) const;
    /// The mean of polygon i's corners.
    dvec3 mean(std::size_t i) const;
};

/// Even-odd point-in-polygon in the plane that drops the normal's largest axis.
bool inside(const Mesh::Poly& p, const dvec3& q);

/// What a ray met.
struct Hit {
    int poly = -1;       ///< the polygon's index, -1 for none
    double t = 0;        ///< the ray parameter
    dvec3 point{0.0};    ///< where
};

/// The nearest polygon along o + t·d, t > tmin; ties (relative 1e-9) go to the lower index.
Hit trace(const Mesh& m, const dvec3& o, const dvec3& d, double tmin = 0);

/// Whether a polygon other than `skip` crosses the open segment from p to the light.
bool shadowed(const Mesh& m, const dvec3& p, const dvec3& light, int skip);

/// What a ray caster sees at image point (x, y), shading with the plane normal; with
/// `shadows`, each light is scaled by the shadow factor where the point is in its shadow.
/// `key` (if given) receives an identity of the outcome: the polygon and shadow pattern.
dvec3 ray_sample(const Mesh& m, const Params& s, const View& v, double x, double y, bool shadows,
                 long* key = nullptr);

/// Whether the ray-cast outcome (polygon hit, shadow pattern) is the same within `r`
/// pixels of (x, y): pixels where it is not lie on an edge and are left out of exact checks.
bool stable(const Mesh& m, const Params& s, const View& v, double x, double y, bool shadows, double r = 0.05);

}  // namespace ref
