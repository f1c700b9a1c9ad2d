#include "support/reference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace ref {

std::string Params::text(dvec3 t, double s) const {
    std::string out = "eye " + vec(eye * s + t) + "\nlook " + vec(look * s + t) + "\nup " + vec(up) +
                      "\nfov " + num(fov) + "\n";
    for (const LightDef& l : lights)
        out += "light " + vec(l.position * s + t) + " " + num(l.intensity) + " " + l.color.text + "\n";
    out += "ambient " + num(ambient) + "\nkd " + num(kd) + "\nks " + num(ks) + "\ngloss " + num(gloss) +
           "\nshadow " + num(shadow) + "\nbackground " + background.text + "\n";
    return out;
}

Params Params::moved(dvec3 t, double s) const {
    Params o = *this;
    o.eye = eye * s + t;
    o.look = look * s + t;
    for (LightDef& l : o.lights) l.position = l.position * s + t;
    return o;
}

dvec3 shade(const Params& s, const dvec3& p, dvec3 n, const dvec3& c, const std::vector<double>& S) {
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

View::View(const Params& s, int width, int height) : eye(s.eye), w(width), h(height) {
    f = glm::normalize(s.look - s.eye);
    r = glm::normalize(glm::cross(f, s.up));
    u = glm::cross(r, f);
    scale = 0.5 * h / std::tan(s.fov * M_PI / 360.0);
}

dvec2 View::project(const dvec3& p) const {
    const dvec3 d = p - eye;
    const double z = glm::dot(d, f);
    return {0.5 * w + glm::dot(d, r) * scale / z, 0.5 * h - glm::dot(d, u) * scale / z};
}

double View::depth(const dvec3& p) const { return glm::dot(p - eye, f); }

Mesh& Mesh::poly(const Color& c, std::vector<dvec3> pts) {
    dvec3 n(0.0), m(0.0);
    for (const dvec3& p : pts) m += p;
    m /= static_cast<double>(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) n += glm::cross(pts[i] - m, pts[(i + 1) % pts.size()] - m);
    polys.push_back({c, std::move(pts), glm::length(n) > 0 ? glm::normalize(n) : dvec3(0.0)});
    return *this;
}

std::string Mesh::text(dvec3 t, double s) const {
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

std::string Mesh::shared_text(dvec3 t, double s) const {
    std::string out = "define base\n";
    std::map<std::array<double, 3>, int> names;
    for (const Poly& p : polys) {
        std::string refs;
        for (const dvec3& q : p.pts) {
            const auto [at, fresh] = names.emplace(std::array<double, 3>{q.x, q.y, q.z}, static_cast<int>(names.size()) + 1);
            if (fresh) out += "  V" + std::to_string(at->second) + " " + vec(q) + ";\n";
            refs += " V" + std::to_string(at->second);
        }
        out += "  P " + p.color.text + refs + ";\n";
    }
    out += "defend;\ndefine scene\n  call base scale " + num(s) + " translate " + vec(t) + ";\ndefend;\n";
    return out;
}

dvec3 Mesh::mean(std::size_t i) const {
    dvec3 m(0.0);
    for (const dvec3& q : polys[i].pts) m += q;
    return m / static_cast<double>(polys[i].pts.size());
}

bool inside(const Mesh::Poly& p, const dvec3& q) {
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

Hit trace(const Mesh& m, const dvec3& o, const dvec3& d, double tmin) {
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

bool shadowed(const Mesh& m, const dvec3& p, const dvec3& light, int skip) {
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

dvec3 ray_sample(const Mesh& m, const Params& s, const View& v, double x, double y, bool shadows, long* key) {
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

bool stable(const Mesh& m, const Params& s, const View& v, double x, double y, bool shadows, double r) {
    long k0, k;
    ray_sample(m, s, v, x, y, shadows, &k0);
    const double off[8][2] = {{r, 0}, {-r, 0}, {0, r}, {0, -r}, {r, r}, {-r, -r}, {r, -r}, {-r, r}};
    for (const auto& o : off) {
        ray_sample(m, s, v, x + o[0], y + o[1], shadows, &k);
        if (k != k0) return false;
    }
    return true;
}

}  // namespace ref
