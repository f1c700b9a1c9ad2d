#include "sr/geometry/flatten.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "sr/util/memory.h"
#include "sr/util/numerics.h"

namespace sr {

glm::dvec3 newell_normal(const glm::dvec3* p, std::size_t n) {
    glm::dvec3 mean(0.0);
    for (std::size_t i = 0; i < n; ++i) mean += p[i];
    mean /= static_cast<double>(n);
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < n; ++i) sum += glm::cross(p[i] - mean, p[(i + 1) % n] - mean);
    return sum;
}

Sphere enclose(const Sphere* s, std::size_t n) {
    if (n == 0) return {};
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::size_t i = 0; i < n; ++i) {
        lo = glm::min(lo, s[i].center - s[i].radius);
        hi = glm::max(hi, s[i].center + s[i].radius);
    }
    Sphere out{(lo + hi) * 0.5, 0.0};
    for (std::size_t i = 0; i < n; ++i)
        out.radius = std::max(out.radius, glm::length(s[i].center - out.center) + s[i].radius);
    // Round the radius up so that rounding in the distance never leaves a point outside.
    out.radius = out.radius * (1.0 + 1e-12) + 1e-300;
    return out;
}

namespace {

class Flattener {
public:
    Flattener(const ObjectLibrary& lib, Scene& scene) : lib_(lib), s_(scene) {}

    // Places definition `def` with matrix `m` into node slot `node`; `call` is the statement
    // that placed it (null for the root).
    void place(std::uint32_t def, const glm::dmat4& m, std::uint32_t node, const Definition::Call* call) {
        const Definition& d = lib_.definitions()[def];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(m[c][r]))
                    throw InputError(call->loc, "placed here, '" + d.name + "' is transformed beyond what a double "
                                                "holds (the transforms of the calls that lead here multiply up)");
        const glm::dmat3 linear(m);
        const bool mirrored = glm::determinant(linear) < 0;
        const std::uint32_t base = static_cast<std::uint32_t>(s_.positions.size());
        for (std::size_t i = 0; i < d.positions.size(); ++i) {
            const glm::dvec3 p(m * glm::dvec4(d.positions[i], 1.0));
            // The renderers square distances: a coordinate beyond kMaxCoordinate (or one that
            // overflowed to infinity) is refused where it arises, not drawn wrong.
            if (!numerics::within_coordinate_range(p)) {
                char at[80];
                double worst = 0;  // the largest magnitude, or NaN if one is
                for (int k = 0; k < 3; ++k) worst = std::isnan(p[k]) || std::isnan(worst) ? NAN : std::max(worst, std::abs(p[k]));
                std::snprintf(at, sizeof at, "%g, beyond the %g", worst, numerics::kMaxCoordinate);
                throw InputError(call ? call->loc : d.loc, (call ? "placed here, vertex '" : "vertex '") +
                                                               d.vertex_names[i] + "' of '" + d.name +
                                                               "' has a coordinate of " + at + " the renderers compute with");
            }
            s_.positions.push_back(p);
        }
        s_.normals.resize(s_.positions.size(), glm::dvec3(0.0));

        Node& n = s_.nodes[node];
        n.object = def;
        n.first_polygon = static_cast<std::uint32_t>(s_.polygons.size());
        n.polygon_count = static_cast<std::uint32_t>(d.polygons.size());
        for (const Definition::Polygon& dp : d.polygons) add_polygon(dp, base, mirrored, node);

        // Children get contiguous node slots before any of them is filled.
        std::uint32_t first_child = static_cast<std::uint32_t>(s_.nodes.size());
        s_.nodes[node].first_child = first_child;
        s_.nodes[node].child_count = static_cast<std::uint32_t>(d.calls.size());
        s_.nodes.resize(s_.nodes.size() + d.calls.size());
        for (std::size_t i = 0; i < d.calls.size(); ++i)
            place(d.calls[i].object, m * d.calls[i].matrix, first_child + static_cast<std::uint32_t>(i), &d.calls[i]);

        // Vertex normals of this copy: normalized sums of adjacent unit plane normals.
        for (std::uint32_t v = base; v < base + d.positions.size(); ++v) {
            double len = glm::length(s_.normals[v]);
            s_.normals[v] = len > numerics::kVertexNormalCancel ? s_.normals[v] / len : glm::dvec3(0.0);
        }

        // The node's sphere encloses its polygons' spheres and its children's.
        Node& nn = s_.nodes[node];
        scratch_.clear();
        for (std::uint32_t i = 0; i < nn.polygon_count; ++i) {
            const Polygon& p = s_.polygons[nn.first_polygon + i];
            if (p.count > 0) scratch_.push_back(p.sphere);
        }
        for (std::uint32_t i = 0; i < nn.child_count; ++i) {
            const Node& c = s_.nodes[nn.first_child + i];
            if (c.sphere.radius > 0 || c.polygon_count > 0) scratch_.push_back(c.sphere);
        }
        nn.sphere = enclose(scratch_.data(), scratch_.size());
    }

private:
    void add_polygon(const Definition::Polygon& dp, std::uint32_t base, bool mirrored, std::uint32_t node) {
        Polygon p;
        p.first = static_cast<std::uint32_t>(s_.corners.size());
        p.count = static_cast<std::uint32_t>(dp.vertices.size());
        p.node = node;
        p.color = dp.color;
        // A reflection turns counter-clockwise into clockwise: reverse to keep the front outward.
        if (mirrored)
            for (auto it = dp.vertices.rbegin(); it != dp.vertices.rend(); ++it) s_.corners.push_back(base + *it);
        else
            for (std::uint32_t v : dp.vertices) s_.corners.push_back(base + v);

        pts_.clear();
        for (std::uint32_t i = 0; i < p.count; ++i) pts_.push_back(s_.positions[s_.corners[p.first + i]]);
        // Area and perimeter are measured on the points scaled by a power of two (exact)
        // where the polygon's extent is so large or small that its square or fourth power
        // would overflow or underflow: the zero-area rule is the same at every scale.
        int exponent = 0;
        if (p.count > 0) {
            double extent = 0;
            for (const glm::dvec3& q : pts_) extent = std::max(extent, numerics::max_abs(q - pts_[0]));
            if (extent > 1e60 || (extent > 0 && extent < 1e-60)) {
                exponent = std::ilogb(extent);
                for (glm::dvec3& q : pts_) q = glm::dvec3(std::ldexp(q.x, -exponent), std::ldexp(q.y, -exponent),
                                                          std::ldexp(q.z, -exponent));
            }
        }
        glm::dvec3 mean(0.0);
        for (const glm::dvec3& q : pts_) mean += q;
        if (p.count > 0) mean /= static_cast<double>(p.count);
        double perimeter = 0, radius = 0;
        for (std::uint32_t i = 0; i < p.count; ++i) {
            perimeter += glm::length(pts_[(i + 1) % p.count] - pts_[i]);
            radius = std::max(radius, glm::length(pts_[i] - mean));
        }
        if (exponent != 0) {
            mean = glm::dvec3(std::ldexp(mean.x, exponent), std::ldexp(mean.y, exponent), std::ldexp(mean.z, exponent));
            radius = std::ldexp(radius, exponent);
        }
        p.sphere = {mean, radius * (1.0 + numerics::kSphereMargin) + 1e-300};
        if (p.count >= 3) {
            glm::dvec3 n = newell_normal(pts_.data(), pts_.size());
            double len = glm::length(n);
            // Zero area, relative to the polygon's own size: draws nothing (docs/scene-format.md).
            if (len > numerics::kZeroArea * perimeter * perimeter) {
                p.normal = n / len;
                p.offset = glm::dot(p.normal, mean);
            }
        }
        if (p.degenerate()) {
            ++s_.degenerate_polygons;
        } else {
            for (std::uint32_t i = 0; i < p.count; ++i) s_.normals[s_.corners[p.first + i]] += p.normal;
        }
        s_.polygons.push_back(p);
    }

    const ObjectLibrary& lib_;
    Scene& s_;
    std::vector<glm::dvec3> pts_;
    std::vector<Sphere> scratch_;
};

std::uint64_t total_vertices(const ObjectLibrary& lib, std::uint32_t def, std::vector<std::uint64_t>& memo) {
    if (memo[def] != std::numeric_limits<std::uint64_t>::max()) return memo[def];
    const Definition& d = lib.definitions()[def];
    std::uint64_t n = d.positions.size();
    for (const auto& c : d.calls) {
        std::uint64_t k = total_vertices(lib, c.object, memo);
        n = n > std::numeric_limits<std::uint64_t>::max() - k ? std::numeric_limits<std::uint64_t>::max() - 1 : n + k;
    }
    return memo[def] = n;
}

}  // namespace

Scene flatten(const ObjectLibrary& lib) {
    const std::uint32_t root = lib.root();
    const Definition& d = lib.definitions()[root];
    const std::uint64_t limit = lib.limits().max_polygons;
    if (d.total_polygons > limit)
        throw InputError(d.loc, "object '" + d.name + "' has " +
                                    (d.total_polygons == std::numeric_limits<std::uint64_t>::max()
                                         ? std::string("more than 2^64")
                                         : std::to_string(d.total_polygons)) +
                                    " polygons after flattening, more than the limit " + std::to_string(limit) +
                                    " (--max-polygons)");
    std::vector<std::uint64_t> memo(lib.definitions().size(), std::numeric_limits<std::uint64_t>::max());
    const std::uint64_t verts = total_vertices(lib, root, memo);
    const std::uint64_t index_limit = std::numeric_limits<std::uint32_t>::max();
    if (d.total_corners > index_limit || verts > index_limit || d.total_nodes >= index_limit)
        throw InputError(d.loc, "object '" + d.name + "' is too large to flatten (more than 2^32 vertices or corners)");
    if (d.total_polygons == 0)
        throw InputError(d.loc, "object '" + d.name + "' has no polygons: nothing to render");
    // The polygon limit alone does not bound vertices that no polygon uses, nor copies of
    // empty objects: refuse a scene whose arrays would not fit before allocating them.
    // (Each count is below 2^32 here, so the sum cannot overflow.)
    const std::uint64_t bytes = verts * 2 * sizeof(glm::dvec3) + d.total_corners * sizeof(std::uint32_t) +
                                d.total_polygons * sizeof(Polygon) + (d.total_nodes + 1) * sizeof(Node);
    const std::uint64_t budget = lib.limits().max_bytes ? lib.limits().max_bytes : physical_memory() / 2;
    if (bytes > budget)
        throw InputError(d.loc, "object '" + d.name + "' would take " + std::to_string(bytes >> 20) +
                                    " MiB after flattening (" + std::to_string(verts) + " vertices, " +
                                    std::to_string(d.total_nodes + 1) + " copies), more than the " +
                                    std::to_string(budget >> 20) + " MiB allowed");

    Scene s;
    s.positions.reserve(verts);
    s.normals.reserve(verts);
    s.corners.reserve(d.total_corners);
    s.polygons.reserve(d.total_polygons);
    s.nodes.reserve(d.total_nodes + 1);
    s.nodes.resize(1);
    Flattener f(lib, s);
    f.place(root, glm::dmat4(1.0), 0, nullptr);
    return s;
}

}  // namespace sr
