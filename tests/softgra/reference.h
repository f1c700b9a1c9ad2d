#pragma once
/// An independent reference for the renderer tests (softgra, raca, stiff): the camera of
/// docs/user-file.md, the model of docs/illumination.md and a brute-force ray caster, written again in
/// double precision. It shares no code with the renderers: the tests compare the
/// renderers against it, so a bug in the renderers' shared pieces shows up here.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "sr/app/image_file.h"

namespace ref {

using glm::dvec2;
using glm::dvec3;

/// A number as text that parses back to the same double.
inline std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
inline std::string vec(const dvec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

/// A colour given as #RRGGBB, with its 0..1 value (byte / 255, docs/scene-format.md).
struct Color {
    std::string text;
    dvec3 value;
};
inline Color rgb(int r, int g, int b) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02X%02X%02X", r, g, b);
    return {buf, dvec3(r, g, b) / 255.0};
}

struct LightDef {
    dvec3 position;
    double intensity = 1.0;
    Color color = rgb(255, 255, 255);
};

/// Everything a user file holds, kept here so the reference never reads the parser's output.
struct Params {
    dvec3 eye{0, 0, 5}, look{0, 0, 0}, up{0, 1, 0};
    double fov = 45;
    std::vector<LightDef> lights;
    double ambient = 0.1, kd = 0.7, ks = 0.3, gloss = 10, shadow = 0.5;
    Color background = rgb(0, 0, 0);

    /// The user file, with every position mapped p -> p·s + t (the scene's `scale s translate t`).
    std::string text(dvec3 t = dvec3(0), double s = 1) const {
        std::string out = "eye " + vec(eye * s + t) + "\nlook " + vec(look * s + t) + "\nup " + vec(up) +
                          "\nfov " + num(fov) + "\n";
        for (const LightDef& l : lights)
            out += "light " + vec(l.position * s + t) + " " + num(l.intensity) + " " + l.color.text + "\n";
        out += "ambient " + num(ambient) + "\nkd " + num(kd) + "\nks " + num(ks) + "\ngloss " + num(gloss) +
               "\nshadow " + num(shadow) + "\nbackground " + background.text + "\n";
        return out;
    }
    /// The same view and lights with every position mapped p -> p·s + t.
    Params moved(dvec3 t, double s) const {
        Params o = *this;
        o.eye = eye * s + t;
        o.look = look * s + t;
        for (LightDef& l : o.lights) l.position = l.position * s + t;
        return o;
    }
};

/// The model of docs/illumination.md: I = Ia·C + Σ S_i·Ip_i·Lc_i ⊙ (kd·C·max(0, L·N) + ks·(R·V)^n), clamped per channel.
/// `n` is either side's unit normal; it is turned toward the eye here. `S` (if given) is
/// the shadow factor per light.
inline dvec3 shade(const Params& s, const dvec3& p, dvec3 n, const dvec3& c, const std::vector<double>& S = {}) {
    const dvec3 v = glm::normalize(s.eye - p);
    if (glm::dot(n, v) < 0) n = -n;
    dvec3 out = s.ambient * c;
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const LightDef& light = s.lights[i];
        const dvec3 to = light.position - p;
        if (glm::length(to) == 0) continue;
        const dvec3 l = glm::normalize(to);
        const double ln = glm::dot(l, n);
        if (ln <= 0) continue;
        const dvec3 r = 2.0 * ln * n - l;
        const double rv = glm::dot(r, v);
        const double spec = rv > 0 ? s.ks * std::pow(std::min(rv, 1.0), s.gloss) : 0.0;
        const double si = S.empty() ? 1.0 : S[i];
        out += si * light.intensity * light.color.value * (s.kd * c * ln + dvec3(spec));
    }
    return glm::clamp(out, 0.0, 1.0);
}

/// The camera of docs/user-file.md, written out again.
struct View {
    dvec3 eye, f, r, u;
    int w, h;
    double scale;  ///< pixels per unit at depth 1
    View(const Params& s, int width, int height) : eye(s.eye), w(width), h(height) {
        f = glm::normalize(s.look - s.eye);
        r = glm::normalize(glm::cross(f, s.up));
        u = glm::cross(r, f);
        scale = 0.5 * h / std::tan(s.fov * M_PI / 360.0);
    }
    /// Direction of the ray through image point (x, y) (x from the left edge, y from the top).
    dvec3 dir(double x, double y) const { return f + ((x - 0.5 * w) / scale) * r + ((0.5 * h - y) / scale) * u; }
    /// Image point of a world point in front of the eye.
    dvec2 project(const dvec3& p) const {
        const dvec3 d = p - eye;
        const double z = glm::dot(d, f);
        return {0.5 * w + glm::dot(d, r) * scale / z, 0.5 * h - glm::dot(d, u) * scale / z};
    }
    /// Depth of a world point along the viewing direction.
    double depth(const dvec3& p) const { return glm::dot(p - eye, f); }
};

/// A set of polygons, each with its own vertices (no vertex is shared, so every vertex
/// normal is the plane normal), written as an object file.
struct Mesh {
    struct Poly {
        Color color;
        std::vector<dvec3> pts;
        dvec3 normal;  ///< unit, from the counter-clockwise order
    };
    std::vector<Poly> polys;

    Mesh& poly(const Color& c, std::vector<dvec3> pts) {
        dvec3 n(0.0), m(0.0);
        for (const dvec3& p : pts) m += p;
        m /= static_cast<double>(pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i) n += glm::cross(pts[i] - m, pts[(i + 1) % pts.size()] - m);
        polys.push_back({c, std::move(pts), glm::length(n) > 0 ? glm::normalize(n) : dvec3(0.0)});
        return *this;
    }
    /// An axis-aligned rectangle in the plane z = z0 from (x0, y0) to (x1, y1), facing +z.
    Mesh& rect_z(const Color& c, double x0, double y0, double x1, double y1, double z0) {
        return poly(c, {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}});
    }
    /// A rectangle in the plane y = y0 from (x0, z0) to (x1, z1), facing +y.
    Mesh& rect_y(const Color& c, double x0, double z0, double x1, double z1, double y0) {
        return poly(c, {{x0, y0, z1}, {x1, y0, z1}, {x1, y0, z0}, {x0, y0, z0}});
    }
    Mesh& append(const Mesh& o) {
        polys.insert(polys.end(), o.polys.begin(), o.polys.end());
        return *this;
    }
    /// The object file: the polygons in one object `base` (in this order: the scene
    /// order), placed by `scene` with `scale s translate t`.
    std::string text(dvec3 t = dvec3(0), double s = 1) const {
        std::string out = "define base\n";
        int v = 0;
        for (const Poly& p : polys) {
            std::string refs;
            for (const dvec3& q : p.pts) {
                ++v;
                out += "  V" + std::to_string(v) + " " + vec(q) + ";\n";
                refs += " V" + std::to_string(v);
            }
            out += "  P " + p.color.text + refs + ";\n";
        }
        out += "defend;\ndefine scene\n  call base scale " + num(s) + " translate " + vec(t) + ";\ndefend;\n";
        return out;
    }
    dvec3 mean(std::size_t i) const {
        dvec3 m(0.0);
        for (const dvec3& q : polys[i].pts) m += q;
        return m / static_cast<double>(polys[i].pts.size());
    }
};

/// Even-odd point-in-polygon in the plane that drops the normal's largest axis.
inline bool inside(const Mesh::Poly& p, const dvec3& q) {
    const dvec3 a = glm::abs(p.normal);
    const int drop = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    const int i = drop == 0 ? 1 : 0, j = drop == 2 ? 1 : 2;
    bool in = false;
    for (std::size_t k = 0, m = p.pts.size() - 1; k < p.pts.size(); m = k++) {
        const dvec3 &A = p.pts[k], &B = p.pts[m];
        if ((A[j] > q[j]) != (B[j] > q[j]) && q[i] < (B[i] - A[i]) * (q[j] - A[j]) / (B[j] - A[j]) + A[i]) in = !in;
    }
    return in;
}

struct Hit {
    int poly = -1;
    double t = 0;
    dvec3 point{0.0};
};

/// The nearest polygon along o + t·d, t > tmin; ties (relative 1e-9) go to the lower index.
inline Hit trace(const Mesh& m, const dvec3& o, const dvec3& d, double tmin = 0) {
    Hit best;
    for (std::size_t i = 0; i < m.polys.size(); ++i) {
        const Mesh::Poly& p = m.polys[i];
        const double denom = glm::dot(p.normal, d);
        if (denom == 0 || p.normal == dvec3(0.0)) continue;
        const double t = glm::dot(p.normal, p.pts[0] - o) / denom;
        if (!(t > tmin)) continue;
        const dvec3 q = o + t * d;
        if (!inside(p, q)) continue;
        if (best.poly < 0 || t < best.t * (1 - 1e-9)) best = {static_cast<int>(i), t, q};
    }
    return best;
}

/// Whether a polygon other than `skip` crosses the open segment from p to the light.
inline bool shadowed(const Mesh& m, const dvec3& p, const dvec3& light, int skip) {
    const dvec3 d = light - p;
    for (std::size_t i = 0; i < m.polys.size(); ++i) {
        if (static_cast<int>(i) == skip) continue;
        const Mesh::Poly& pp = m.polys[i];
        const double denom = glm::dot(pp.normal, d);
        if (denom == 0) continue;
        const double t = glm::dot(pp.normal, pp.pts[0] - p) / denom;
        if (t > 1e-9 && t < 1 - 1e-9 && inside(pp, p + t * d)) return true;
    }
    return false;
}

/// What a ray caster sees at image point (x, y), shading with the plane normal; with
/// `shadows`, each light is scaled by the shadow factor where the point is in its shadow.
/// `key` (if given) receives an identity of the outcome: the polygon and shadow pattern.
inline dvec3 ray_sample(const Mesh& m, const Params& s, const View& v, double x, double y, bool shadows,
                        long* key = nullptr) {
    const Hit h = trace(m, s.eye, v.dir(x, y));
    if (h.poly < 0) {
        if (key) *key = -1;
        return s.background.value;
    }
    const Mesh::Poly& p = m.polys[h.poly];
    std::vector<double> S(s.lights.size(), 1.0);
    long k = h.poly;
    if (shadows) {
        dvec3 n = glm::dot(p.normal, s.eye - h.point) < 0 ? -p.normal : p.normal;
        for (std::size_t i = 0; i < s.lights.size(); ++i) {
            const bool lit_side = glm::dot(s.lights[i].position - h.point, n) > 0;
            if (lit_side && shadowed(m, h.point, s.lights[i].position, h.poly)) {
                S[i] = s.shadow;
                k += (1L << (i + 20));
            }
        }
    }
    if (key) *key = k;
    return shade(s, h.point, p.normal, p.color.value, S);
}

/// Whether the ray-cast outcome (polygon hit, shadow pattern) is the same within `r`
/// pixels of (x, y): pixels where it is not lie on an edge and are left out of exact checks.
inline bool stable(const Mesh& m, const Params& s, const View& v, double x, double y, bool shadows, double r = 0.05) {
    long k0, k;
    ray_sample(m, s, v, x, y, shadows, &k0);
    const double off[8][2] = {{r, 0}, {-r, 0}, {0, r}, {0, -r}, {r, r}, {-r, -r}, {r, -r}, {-r, r}};
    for (const auto& o : off) {
        ray_sample(m, s, v, x + o[0], y + o[1], shadows, &k);
        if (k != k0) return false;
    }
    return true;
}

inline dvec3 px(const sr::Image& img, int x, int y) { return dvec3(img.at(x, y)); }

inline double max_channel_diff(const dvec3& a, const dvec3& b) {
    const dvec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

/// The number of pixels with a NaN or infinite channel, or one outside [0, 1].
inline int bad_pixels(const sr::Image& img) {
    int bad = 0;
    for (const glm::vec3& p : img.pixels)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(p[c]) || p[c] < 0 || p[c] > 1) {
                ++bad;
                break;
            }
    return bad;
}

/// Largest per-channel difference of two images of the same size.
inline double image_diff(const sr::Image& a, const sr::Image& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) d = std::max(d, max_channel_diff(a.pixels[i], b.pixels[i]));
    return d;
}

inline bool identical(const sr::Image& a, const sr::Image& b) {
    return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

/// Writes `img` as PNG into $SR_TEST_DUMP (when set), for looking at what a test renders.
inline void dump(const std::string& name, const sr::Image& img) {
    const char* dir = std::getenv("SR_TEST_DUMP");
    if (dir && *dir) sr::write_image(std::string(dir) + "/" + name + ".png", img, sr::WriteOptions{});
}

}  // namespace ref
