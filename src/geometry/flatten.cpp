#include "sr/geometry/flatten.h"

#include <algorithm>
#include <limits>
#include <optional>

#include <glm/geometric.hpp>

#include "sr/geometry/polygon_shape.h"
#include "sr/util/numerics.h"

namespace sr {

namespace {

/// Makes the world-space copy of each placement, depth first, as the paper's flattening
/// does: vertices and polygons in placement order; nodes numbered with each node's children
/// in consecutive slots, given out when the node is placed.
class Flattener {
public:
    Flattener(const PlacedScene& placed, Scene& scene, const Crease& crease)
        : in_(placed), s_(scene), crease_(crease), around_(crease.none() ? 0 : placed.objects().size()) {}

    // Places placement `pi` into node slot `node`.
    void place(std::uint32_t pi, std::uint32_t node) {
        const Placement& pl = in_.placements()[pi];
        const StoredObject& o = in_.objects()[pl.object];
        const std::uint32_t base = static_cast<std::uint32_t>(s_.positions.size());
        for (const glm::dvec3& p : o.positions) s_.positions.push_back(place_point(pl.matrix, p));
        s_.normals.resize(s_.positions.size(), glm::dvec3(0.0));

        Node& n = s_.nodes[node];
        n.object = pl.object;
        n.first_polygon = static_cast<std::uint32_t>(s_.polygons.size());
        n.polygon_count = o.polygon_count();
        for (std::uint32_t k = 0; k < o.polygon_count(); ++k) add_polygon(o, k, base, pl.mirrored, node);
        if (!crease_.none()) add_corner_normals(pl, n.first_polygon);

        // Children get contiguous node slots before any of them is filled.
        std::vector<std::uint32_t> children;
        for (std::uint32_t c = pi + 1; c < pl.end; c = in_.placements()[c].end) children.push_back(c);
        const std::uint32_t first_child = static_cast<std::uint32_t>(s_.nodes.size());
        s_.nodes[node].first_child = first_child;
        s_.nodes[node].child_count = static_cast<std::uint32_t>(children.size());
        s_.nodes.resize(s_.nodes.size() + children.size());
        for (std::size_t i = 0; i < children.size(); ++i) place(children[i], first_child + static_cast<std::uint32_t>(i));

        // Vertex normals of this copy: normalized sums of adjacent unit plane normals.
        for (std::uint32_t v = base; v < base + o.positions.size(); ++v) s_.normals[v] = unit_normal(s_.normals[v]);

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
    void add_polygon(const StoredObject& o, std::uint32_t k, std::uint32_t base, bool mirrored, std::uint32_t node) {
        Polygon p;
        p.first = static_cast<std::uint32_t>(s_.corners.size());
        p.count = o.starts[k + 1] - o.starts[k];
        p.node = node;
        p.color = o.colors[k];
        // A reflection turns counter-clockwise into clockwise: reverse to keep the front outward.
        for (std::uint32_t i = 0; i < p.count; ++i)
            s_.corners.push_back(base + o.corners[mirrored ? o.starts[k + 1] - 1 - i : o.starts[k] + i]);
        pts_.clear();
        for (std::uint32_t i = 0; i < p.count; ++i) pts_.push_back(s_.positions[s_.corners[p.first + i]]);
        const PolygonShape shape = polygon_shape(pts_.data(), pts_.size());
        p.normal = shape.normal;
        p.offset = shape.offset;
        p.sphere = shape.sphere;
        p.bent = bent_of(o)[k];
        if (p.degenerate()) {
            ++s_.degenerate_polygons;
        } else {
            for (std::uint32_t i = 0; i < p.count; ++i) s_.normals[s_.corners[p.first + i]] += p.normal;
        }
        s_.polygons.push_back(p);
    }

    /// Which polygons of `o` are bent (polygon_shape.h), decided on its own corners when it
    /// is first placed.
    const std::vector<std::uint8_t>& bent_of(const StoredObject& o) {
        const std::size_t at = static_cast<std::size_t>(&o - in_.objects().data());
        std::vector<std::uint8_t>& b = bent_[at];
        if (b.size() == o.polygon_count()) return b;
        b.resize(o.polygon_count());
        for (std::uint32_t k = 0; k < o.polygon_count(); ++k) b[k] = bent(o, k);
        return b;
    }

    /// With a crease: the normal at each corner of the copy whose first polygon is `first`.
    void add_corner_normals(const Placement& pl, std::uint32_t first) {
        const StoredObject& o = in_.objects()[pl.object];
        if (!around_[pl.object]) around_[pl.object].emplace(o);
        const VertexPolygons& vp = *around_[pl.object];
        auto normal_of = [&](std::uint32_t q) { return s_.polygons[first + q].normal; };
        for (std::uint32_t k = 0; k < o.polygon_count(); ++k) {
            const Polygon& p = s_.polygons[first + k];
            for (std::uint32_t i = 0; i < p.count; ++i) {
                const std::uint32_t v = o.corners[pl.mirrored ? o.starts[k + 1] - 1 - i : o.starts[k] + i];
                s_.corner_normals.push_back(
                    p.degenerate() ? glm::dvec3(0.0)
                                   : corner_normal(vp.at(v), vp.count(v), k, p.normal, crease_, normal_of));
            }
        }
    }

    const PlacedScene& in_;
    Scene& s_;
    const Crease crease_;
    std::vector<std::optional<VertexPolygons>> around_;  ///< per object, made when first placed (with a crease)
    std::vector<std::vector<std::uint8_t>> bent_ = std::vector<std::vector<std::uint8_t>>(in_.objects().size());
    std::vector<glm::dvec3> pts_;
    std::vector<Sphere> scratch_;
};

}  // namespace

Scene flatten(const PlacedScene& placed, const Crease& crease) {
    const std::uint64_t verts = placed.placed_vertices();
    std::uint64_t corners = 0;
    for (const Placement& p : placed.placements()) corners += placed.objects()[p.object].corners.size();
    const std::uint64_t copies = placed.placements().size();
    const std::uint64_t index_limit = std::numeric_limits<std::uint32_t>::max();
    const std::string object = "object '" + placed.root_name() + "'";
    if (corners > index_limit || verts > index_limit || copies >= index_limit)
        throw InputError(placed.root_loc(), object + " is too large to flatten (more than 2^32 vertices or corners)");
    // The polygon limit alone does not bound vertices that no polygon uses, nor copies of
    // empty objects: refuse a scene whose arrays would not fit before allocating them.
    // (Each count is below 2^32 here, so the sum cannot overflow.)
    const std::uint64_t bytes = verts * 2 * sizeof(glm::dvec3) + corners * sizeof(std::uint32_t) +
                                placed.placed_polygons() * sizeof(Polygon) + copies * sizeof(Node) +
                                (crease.none() ? 0 : corners * sizeof(glm::dvec3));
    const std::uint64_t budget = placed.memory_allowed();
    if (bytes > budget)
        throw InputError(placed.root_loc(), object + " would take " + std::to_string(bytes >> 20) +
                                                " MiB after flattening (" + std::to_string(verts) + " vertices, " +
                                                std::to_string(copies) + " copies), more than the " +
                                                std::to_string(budget >> 20) + " MiB allowed");
    Scene s;
    s.positions.reserve(verts);
    s.normals.reserve(verts);
    s.corners.reserve(corners);
    if (!crease.none()) s.corner_normals.reserve(corners);
    s.polygons.reserve(placed.placed_polygons());
    s.nodes.reserve(copies);
    s.nodes.resize(1);
    Flattener f(placed, s, crease);
    f.place(0, 0);
    return s;
}

Scene flatten(const ObjectLibrary& lib, const Crease& crease) {
    // The placement walk checks the limits and every copy's coordinates, as for the renderers.
    return flatten(PlacedScene(lib, PlacedScene::PolygonLimit::Placed), crease);
}

}  // namespace sr
