#include "sr/geometry/placed_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "sr/geometry/corner_buffer.h"
#include "sr/geometry/polygon_shape.h"
#include "sr/util/memory.h"
#include "sr/util/numerics.h"

namespace sr {

Box place_box(const glm::dmat4& m, const Box& b) {
    Box out{glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(-std::numeric_limits<double>::max())};
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 c(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z);
        const glm::dvec3 p = place_point(m, c);
        out.lo = glm::min(out.lo, p);
        out.hi = glm::max(out.hi, p);
    }
    return out;
}

bool bent(const StoredObject& o, std::uint32_t k) {
    const std::uint32_t first = o.starts[k], n = o.starts[k + 1] - first;
    if (n <= 3) return false;  // a triangle never is
    CornerBuffer buf;
    glm::dvec3* pts = buf.reserve(n);
    for (std::uint32_t c = 0; c < n; ++c) pts[c] = o.positions[o.corners[first + c]];
    return bent(pts, n);
}

Box box_of(std::span<const glm::dvec3> points) {
    Box b{glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(-std::numeric_limits<double>::max())};
    for (const glm::dvec3& p : points) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    return b;
}

namespace {

std::string count_text(std::uint64_t n) {
    return n == std::numeric_limits<std::uint64_t>::max() ? std::string("more than 2^64") : std::to_string(n);
}

/// The compact form of a definition, its arrays taken from it; its box spans every vertex
/// (used or not, as the coordinate check covers them all).
StoredObject store(Definition& d) {
    StoredObject o;
    o.positions = std::move(d.positions);
    o.corners = std::move(d.corners);
    o.starts = std::move(d.starts);
    o.colors = std::move(d.colors);
    o.box = box_of(o.positions);
    return o;
}

/// Refuses a placement whose matrix overflowed or that takes a vertex beyond the range the
/// renderers compute with: checked on the placed box, and where that is out of range, on
/// the vertices themselves (the box of a rotated object reaches further than they do).
void check_placement(const Definition::Call* call, const Definition& d, const StoredObject& o, const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                throw InputError(call->loc, "placed here, '" + d.name + "' is transformed beyond what a double "
                                            "holds (the transforms of the calls that lead here multiply up)");
    if (o.positions.empty()) return;
    const Box b = place_box(m, o.box);
    if (numerics::within_coordinate_range(b.lo) && numerics::within_coordinate_range(b.hi)) return;
    for (std::size_t i = 0; i < o.positions.size(); ++i) {
        const glm::dvec3 p = place_point(m, o.positions[i]);
        if (numerics::within_coordinate_range(p)) continue;
        double worst = 0;  // the largest magnitude, or NaN if one is
        for (int k = 0; k < 3; ++k) worst = std::isnan(p[k]) || std::isnan(worst) ? NAN : std::max(worst, std::abs(p[k]));
        char at[80];
        std::snprintf(at, sizeof at, "%g, beyond the %g", worst, numerics::kMaxCoordinate);
        // Unplaced (the rendered object itself), at the vertex where it is written.
        const FileLoc own = i == d.far_vertex ? FileLoc{d.loc.file, d.far_vertex_pos.line, d.far_vertex_pos.column} : d.loc;
        throw InputError(call ? call->loc : own, (call ? "placed here, vertex '" : "vertex '") + d.vertex_name(static_cast<std::uint32_t>(i)) +
                                                       "' of '" + d.name + "' has a coordinate of " + at +
                                                       " the renderers compute with");
    }
}

}  // namespace

PlacedScene::PlacedScene(ObjectLibrary&& lib, PolygonLimit limit) {
    const std::uint32_t root = lib.root();
    const Limits limits = lib.limits();
    std::vector<Definition> defs = std::move(lib).take_definitions();
    const Definition& d = defs[root];
    // The objects the root reaches, and what they hold.
    std::vector<bool> reached(defs.size(), false);
    std::vector<std::uint32_t> todo{root};
    reached[root] = true;
    std::uint64_t stored_vertices = 0, stored_corners = 0;
    while (!todo.empty()) {
        const Definition& o = defs[todo.back()];
        todo.pop_back();
        stored_polygons_ += o.polygon_count();
        stored_vertices += o.positions.size();
        stored_corners += o.corners.size();
        for (const Definition::Call& c : o.calls)
            if (!reached[c.object]) {
                reached[c.object] = true;
                todo.push_back(c.object);
            }
    }
    const std::uint64_t counted = limit == PolygonLimit::Placed ? d.total_polygons : stored_polygons_;
    if (counted > limits.max_polygons)
        throw InputError(d.loc, "object '" + d.name + "' has " + count_text(counted) +
                                    (limit == PolygonLimit::Placed ? " polygons after flattening"
                                                                   : " polygons in the objects it places") +
                                    ", more than the limit " + std::to_string(limits.max_polygons) + " (--max-polygons)");
    if (d.total_polygons > limits.max_placed)  // in either mode: the copies made or kept as matrices
        throw InputError(d.loc, "object '" + d.name + "' places " + count_text(d.total_polygons) +
                                    " polygons, more than the limit " + std::to_string(limits.max_placed) +
                                    " (--max-placed)");
    if (d.total_polygons == 0) throw InputError(d.loc, "object '" + d.name + "' has no polygons: nothing to render");
    const std::uint64_t copies = d.total_nodes == std::numeric_limits<std::uint64_t>::max() ? d.total_nodes
                                                                                          : d.total_nodes + 1;
    if (copies >= std::numeric_limits<std::uint32_t>::max())
        throw InputError(d.loc, "object '" + d.name + "' is too large to place (" + count_text(copies) +
                                    " copies, more than 2^32)");
    // The copies' matrices and what is stored must fit (empty copies count too).
    const std::uint64_t bytes = copies * sizeof(Placement) + stored_vertices * sizeof(glm::dvec3) +
                                stored_corners * sizeof(std::uint32_t) + stored_polygons_ * 16;
    budget_ = limits.max_bytes ? limits.max_bytes : memory_budget() / 2;
    if (bytes > budget_)
        throw InputError(d.loc, "object '" + d.name + "' would take " + std::to_string(bytes >> 20) + " MiB placed (" +
                                    std::to_string(stored_vertices) + " vertices stored, " + std::to_string(copies) +
                                    " copies), more than the " + std::to_string(budget_ >> 20) + " MiB allowed");
    root_name_ = d.name;
    root_loc_ = d.loc;
    objects_.resize(defs.size());
    for (std::size_t i = 0; i < defs.size(); ++i)
        if (reached[i]) objects_[i] = store(defs[i]);

    // Depth first, as flatten places them: a copy, then each of its calls in order.
    placements_.reserve(static_cast<std::size_t>(copies));
    struct Frame {
        std::uint32_t placement, next_call;
    };
    std::vector<Frame> stack;
    auto add = [&](std::uint32_t object, const glm::dmat4& m, std::uint32_t parent, const Definition::Call* call) {
        check_placement(call, defs[object], objects_[object], m);
        Placement p;
        p.matrix = m;
        p.object = object;
        p.parent = parent;
        p.first_polygon = placed_polygons_;
        p.mirrored = glm::determinant(glm::dmat3(m)) < 0;
        placed_polygons_ += objects_[object].polygon_count();
        placed_vertices_ += objects_[object].positions.size();
        const std::uint32_t index = static_cast<std::uint32_t>(placements_.size());
        placements_.push_back(p);
        stack.push_back({index, 0});
    };
    add(root, glm::dmat4(1.0), 0, nullptr);
    while (!stack.empty()) {
        Frame& f = stack.back();
        const Definition& here = defs[placements_[f.placement].object];
        if (f.next_call < here.calls.size()) {
            const Definition::Call& c = here.calls[f.next_call++];
            const std::uint32_t parent = f.placement;
            add(c.object, placements_[parent].matrix * c.matrix, parent, &c);
        } else {
            placements_[f.placement].end = static_cast<std::uint32_t>(placements_.size());
            stack.pop_back();
        }
    }
}

Box PlacedScene::world_box(std::size_t i) const {
    const Placement& p = placements_[i];
    return place_box(p.matrix, objects_[p.object].box);
}

void PlacedScene::place_vertices(std::size_t i, BigArray<glm::dvec3>& out) const {
    const Placement& p = placements_[i];
    const StoredObject& o = objects_[p.object];
    out.resize(o.positions.size());
    for (std::size_t v = 0; v < o.positions.size(); ++v) out[v] = place_point(p.matrix, o.positions[v]);
}

Box PlacedScene::bounds() const {
    Box b = box_of({});
    for (const Placement& p : placements_)
        for (const glm::dvec3& v : objects_[p.object].positions) {
            const glm::dvec3 w = place_point(p.matrix, v);
            b.lo = glm::min(b.lo, w);
            b.hi = glm::max(b.hi, w);
        }
    return b;
}

Box PlacedScene::enclosing_box(std::uint64_t exact_up_to) const {
    if (placed_vertices_ <= exact_up_to) return bounds();
    Box b = box_of({});
    for (std::size_t k = 0; k < placements_.size(); ++k) {
        if (objects_[placements_[k].object].positions.empty()) continue;
        const Box w = world_box(k);
        b.lo = glm::min(b.lo, w.lo);
        b.hi = glm::max(b.hi, w.hi);
    }
    return b;
}

std::uint32_t PlacedScene::placement_of(std::uint64_t polygon) const {
    // The last placement whose first polygon is at or before `polygon` and that has polygons.
    auto it = std::upper_bound(placements_.begin(), placements_.end(), polygon,
                               [](std::uint64_t v, const Placement& p) { return v < p.first_polygon; });
    std::uint32_t i = static_cast<std::uint32_t>(it - placements_.begin()) - 1;
    while (objects_[placements_[i].object].polygon_count() == 0) --i;
    return i;
}

}  // namespace sr
