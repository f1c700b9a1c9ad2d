// softgra's set-up (setup.h), the polygons: each one culled (degenerate, behind the near
// plane, outside the view), clipped where it crosses the near plane or the guard band, given
// its corner values, and put on the sample grid as a ScreenPolygon with its rows.
#include <algorithm>

#include <glm/geometric.hpp>

#include "clip.h"
#include "setup.h"
#include "sr/geometry/polygon_shape.h"

namespace sr::softgra {

// Culling, near clipping, vertex shading and the rows of one range of polygons.
void SetUp::prepare(const Range& r, const CopyArrays& a, Part& out) {
    const Placement& pl = s_.placements()[r.placement];
    const StoredObject& o = s_.objects()[pl.object];
    const std::uint64_t vb = f_.vertex_base[r.placement];
    Counts& c = out.counts;
    std::vector<CamVertex> in, clipped;
    std::vector<glm::dvec3> pts;
    for (std::uint32_t k = r.begin; k < r.end; ++k) {
        const std::uint32_t n = o.starts[k + 1] - o.starts[k];
        auto corner = [&](std::uint32_t i) { return pl.mirrored ? o.starts[k + 1] - 1 - i : o.starts[k] + i; };
        auto local = [&](std::uint32_t i) { return o.corners[corner(i)]; };
        auto vertex = [&](std::uint32_t i) { return vb + local(i); };
        Plane plane;
        glm::dvec3 centre(0.0);
        if (shading_ == Mode::Gouraud || shading_ == Mode::Phong) {
            plane = a.planes[k];
        } else {
            corners_of(pl, o, k, a.world, pts);
            const PolygonShape shape = polygon_shape(pts.data(), pts.size(), false);
            plane = {shape.normal, shape.offset};
            centre = shape.sphere.center;
        }
        if (plane.normal == glm::dvec3(0.0) || n < 3) {
            ++c.work[Count::CulledDegenerate];
            continue;
        }
        // The corners' view codes: culled if none is in front, or all lie beyond one side.
        std::uint8_t all = 0xff, any = 0;
        for (std::uint32_t i = 0; i < n; ++i) {
            const std::uint8_t code = a.codes[local(i)];
            all &= code;
            any |= code;
        }
        if (!(any & kInFront)) {
            ++c.work[Count::CulledBehind];
            continue;
        }
        if (all & kOutside) {
            ++c.work[Count::CulledOutside];
            continue;
        }
        // Two-sided lighting: the side the eye sees decides which way normals turn.
        const double facing = facing_of(plane);
        const glm::vec3& color = o.colors[k];
        ScreenPolygon sp{0, 0, r.placement, k, kNone, kNone, 0, static_cast<float>(facing)};
        // Clipped where a corner is behind the near plane or beyond the guard band: its
        // outline is made from the corners in camera space.
        const bool clip = !(all & kInFront) || (any & kBeyond);
        if (clip) {
            in.clear();
            for (std::uint32_t i = 0; i < n; ++i) in.push_back({f_.cam.to_camera(a.world[local(i)]), glm::dvec3(0.0)});
        }
        glm::vec3 flat(0.0f);
        if (shading_ == Mode::Flat) {
            flat = f_.shade_point(centre, facing * plane.normal, color, c.shade);
        } else if (shading_ == Mode::Gouraud) {
            // Values of its own only where a vertex's does not serve (and not for a
            // clipped polygon: its outline carries them).
            auto normal = [&](std::uint32_t i) -> const glm::dvec3& {
                return f_.crease.none() ? a.normals[local(i)] : f_.smooth_normal(r.placement, corner(i));
            };
            auto kept = [&](std::uint32_t i) {
                const std::uint32_t v = local(i);
                const glm::dvec3& vn = normal(i);
                return vn != glm::dvec3(0.0) && vn == a.normals[v] && keeps_value(a, v, color, facing, o);
            };
            auto value = [&](std::uint32_t i) {
                const std::uint32_t v = local(i);
                return kept(i) ? f_.vertex_value[vb + v] : corner_value(a, v, vb, normal(i), color, facing, plane, o, c.shade);
            };
            bool own = false;
            for (std::uint32_t i = 0; i < n && !own; ++i) own = !kept(i);
            if (clip) {
                for (std::uint32_t i = 0; i < n; ++i) in[i].attr = glm::dvec3(value(i));
            } else if (own) {
                sp.corner_base = static_cast<std::uint32_t>(out.corner_values.size());
                for (std::uint32_t i = 0; i < n; ++i) out.corner_values.push_back(value(i));
            }
        } else if (shading_ == Mode::Phong && clip) {  // the normals are read at the scan, but for clipping
            for (std::uint32_t i = 0; i < n; ++i) in[i].attr = f_.corner_normal(sp, i);
        }
        double y_lo, y_hi;
        std::size_t extra_size = out.extra.size();
        if (clip) {
            if (!(all & kInFront)) clip_near(in, near_, clipped);
            else clipped = in;
            if (std::any_of(clipped.begin(), clipped.end(), [&](const CamVertex& v) { return beyond_guard(v.cam, guard_); }))
                clip_guard(clipped, guard_, in);
            if (clipped.size() < 3) {  // nothing of it within the guard band
                ++c.work[Count::CulledOutside];
                continue;
            }
            ++c.work[Count::Clipped];
            sp.extra = static_cast<std::uint32_t>(out.extra.size());
            sp.extra_count = static_cast<std::uint32_t>(clipped.size());
            for (const CamVertex& v : clipped) {
                const glm::dvec2 sxy = f_.cam.to_image(v.cam) * static_cast<double>(g_.ss);
                out.extra.push_back({sxy.x, sxy.y, 1.0 / v.cam.z, v.attr});
            }
            y_lo = y_hi = out.extra[sp.extra].y;
            for (std::uint32_t i = 1; i < sp.extra_count; ++i) {
                y_lo = std::min(y_lo, out.extra[sp.extra + i].y);
                y_hi = std::max(y_hi, out.extra[sp.extra + i].y);
            }
        } else {
            y_lo = y_hi = f_.projected[vertex(0)].y;
            for (std::uint32_t i = 1; i < n; ++i) {
                y_lo = std::min(y_lo, f_.projected[vertex(i)].y);
                y_hi = std::max(y_hi, f_.projected[vertex(i)].y);
            }
        }
        // Sample rows whose centre lies in [y_lo, y_hi): the rows its edges will cross.
        sp.top = g_.row_of(y_lo);
        sp.bottom = g_.row_of(y_hi);
        if (sp.top < sp.bottom) {
            const std::uint32_t slot = out.drawn.begin + out.drawn.count++;
            if (sp.extra != kNone || sp.corner_base != kNone) out.indexing.push_back(slot);
            f_.screen[slot] = sp;
            out.reach.add(band_span(g_, sp, f_.opt.wireframe, band_count(g_)));
            if (shading_ == Mode::Flat) f_.flat[slot] = flat;
            ++c.work[Count::Drawn];
        } else {
            out.extra.resize(extra_size);
            if (sp.corner_base != kNone) out.corner_values.resize(sp.corner_base);
        }
    }
}

}  // namespace sr::softgra
