#include "shapes.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace sr::tools {

glm::dvec2 unit_circle(long long k, long long n) {
    // Work in eighths of the turn's fraction t = k/n (numerator m over 8n), and fold t into
    // [0, 1/8] by the circle's reflections, so that points related by a symmetry get exactly
    // related coordinates and quarter turns are exact.
    long long m = 8 * (((k % n) + n) % n);
    double sign_c = 1, sign_s = 1;
    bool swap = false;
    if (m > 4 * n) m = 8 * n - m, sign_s = -1;  // t → 1 − t
    if (m > 2 * n) m = 4 * n - m, sign_c = -1;  // t → 1/2 − t
    if (m > n) m = 2 * n - m, swap = true;      // t → 1/4 − t: cos and sin change places
    const double a = 2 * std::numbers::pi * static_cast<double>(m) / static_cast<double>(8 * n);
    double c = std::cos(a), s = std::sin(a);
    if (m == 0) c = 1, s = 0;
    if (m == n) c = s = std::sqrt(0.5);  // 45°: the diagonal is a symmetry too
    if (swap) std::swap(c, s);
    return {sign_c * c, sign_s * s};
}

Mesh checkerboard(int nx, int nz, double size, const std::string& color1, const std::string& color2) {
    Mesh m;
    const std::uint32_t c1 = m.add_color(color1), c2 = m.add_color(color2);
    // Coordinates (2i − NX)·size/2 are symmetric about 0 and exact for small integers.
    auto coord = [size](int i, int n) { return static_cast<double>(2 * static_cast<long long>(i) - n) * size / 2; };
    for (int i = 0; i <= nx; ++i)
        for (int k = 0; k <= nz; ++k) {
            // Built by appending: GCC 12 warns (-Wrestrict, falsely) on "V" + std::string.
            std::string name(1, 'V');
            name.append(std::to_string(i)).append(1, '_').append(std::to_string(k));
            m.add_vertex(std::move(name), {coord(i, nx), 0.0, coord(k, nz)});
        }
    auto at = [nz](int i, int k) { return static_cast<std::uint32_t>(i * (nz + 1) + k); };
    for (int i = 0; i < nx; ++i)
        for (int k = 0; k < nz; ++k)
            // (x0,z0) → (x0,z1) → (x1,z1) → (x1,z0) is counter-clockwise seen from +y.
            m.faces.push_back({(i + k) % 2 == 0 ? c1 : c2, {at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k)}});
    return m;
}

Mesh revolve(const std::vector<ProfilePoint>& input, const RevolveOptions& o) {
    // Repeated consecutive points would give zero-area polygons: keep one of each run.
    std::vector<ProfilePoint> pts;
    for (const ProfilePoint& p : input)
        if (pts.empty() || !(p == pts.back())) pts.push_back(p);
    if (o.loop)
        while (pts.size() > 1 && pts.back() == pts.front()) pts.pop_back();

    Mesh m;
    const std::uint32_t color = m.add_color(o.color);
    const int n = o.segments;
    // first[j]: index of vertex (j, 0); a point on the axis has the one vertex first[j].
    std::vector<std::uint32_t> first(pts.size());
    for (std::size_t j = 0; j < pts.size(); ++j) {
        const std::string base = std::string(1, 'V').append(std::to_string(j));
        if (pts[j].r == 0) {
            first[j] = m.add_vertex(base, {0.0, pts[j].y, 0.0});
            continue;
        }
        for (int i = 0; i < n; ++i) {
            // rotate y by 360·i/N turns (r, y, 0) into (r cos, y, −r sin) (the sense docs/scene-format.md gives).
            const glm::dvec2 cs = unit_circle(i, n);
            const std::uint32_t v =
                m.add_vertex(base + "_" + std::to_string(i), {pts[j].r * cs.x, pts[j].y, -pts[j].r * cs.y});
            if (i == 0) first[j] = v;
        }
    }
    auto vertex = [&](std::size_t j, int i) { return pts[j].r == 0 ? first[j] : first[j] + static_cast<std::uint32_t>(i % n); };

    const std::size_t segments = o.loop ? (pts.size() > 2 ? pts.size() : 0) : (pts.empty() ? 0 : pts.size() - 1);
    for (std::size_t s = 0; s < segments; ++s) {
        const std::size_t a = s, b = (s + 1) % pts.size();
        if (pts[a].r == 0 && pts[b].r == 0) continue;  // along the axis: sweeps no area
        for (int i = 0; i < n; ++i) {
            Mesh::Face f{color, {}};
            f.vertices.push_back(vertex(a, i));
            if (pts[a].r != 0) f.vertices.push_back(vertex(a, i + 1));
            f.vertices.push_back(vertex(b, i + 1));
            if (pts[b].r != 0) f.vertices.push_back(vertex(b, i));
            m.faces.push_back(std::move(f));
        }
    }
    if (o.caps && !o.loop && !pts.empty()) {
        // Facing the way the triangle fan to an axis point at the same height would face.
        if (pts.front().r != 0) {
            Mesh::Face f{color, {}};
            for (int i = n - 1; i >= 0; --i) f.vertices.push_back(vertex(0, i));
            m.faces.push_back(std::move(f));
        }
        if (pts.size() > 1 && pts.back().r != 0) {
            Mesh::Face f{color, {}};
            for (int i = 0; i < n; ++i) f.vertices.push_back(vertex(pts.size() - 1, i));
            m.faces.push_back(std::move(f));
        }
    }
    return m;
}

Mesh donut(double ring, double tube, int nu, int nv, const std::string& color) {
    // The tube's circle, counter-clockwise in the (r, y) half plane: its outside is on the right.
    std::vector<ProfilePoint> profile;
    for (int v = 0; v < nv; ++v) {
        const glm::dvec2 cs = unit_circle(v, nv);
        profile.push_back({ring + tube * cs.x, tube * cs.y});
    }
    return revolve(profile, {nu, true, false, color});
}

Mesh cylinder(double radius, double height, int n, bool open, const std::string& color) {
    return revolve({{radius, 0.0}, {radius, height}}, {n, false, !open, color});
}

Mesh sphere(double radius, int nlat, int nlon, const std::string& color) {
    // A half circle from the south pole up to the north pole, at polar steps of 180/NLAT degrees.
    std::vector<ProfilePoint> profile;
    for (int j = 0; j <= nlat; ++j) {
        const glm::dvec2 cs = unit_circle(j, 2LL * nlat);
        profile.push_back({radius * cs.y, -radius * cs.x});
    }
    return revolve(profile, {nlon, false, false, color});
}

}  // namespace sr::tools
