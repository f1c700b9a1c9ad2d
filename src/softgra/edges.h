#pragma once
/// The band kernel's edges (band.cpp): a polygon's edges, made as it enters a band's active
/// list straight from its corners' projections (or its clipped outline), and the two
/// chains of a y-monotone outline, which give each row its two crossings without testing
/// every edge.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "frame.h"

namespace sr::softgra {

/// What the band kernel is compiled for: the shading mode, or the wireframe.
enum class Mode { Flat, Gouraud, Phong, Wire };

template <Mode M>
constexpr bool kInterpolates = M == Mode::Gouraud || M == Mode::Phong;

/// A screen polygon's corners on the sample grid, in drawing order, read where they are
/// kept: no copy of the outline is made. Perspective-correct interpolation (P) steps
/// attribute × 1/depth, which is linear on the screen.
template <Mode M, bool P>
class Outline {
public:
    Outline(const Frame& f, const ScreenPolygon& sp) : f_(f), sp_(sp) {
        if (sp.extra != kNone) {
            n_ = sp.extra_count;
            return;
        }
        pl_ = &f.scene.placements()[sp.placement];
        o_ = &f.scene.objects()[pl_->object];
        s0_ = o_->starts[sp.local];
        n_ = o_->starts[sp.local + 1] - s0_;
        base_ = f.vertex_base[sp.placement];
    }
    std::uint32_t size() const { return n_; }
    SVtx operator[](std::uint32_t k) const {
        SVtx v;
        if (sp_.extra != kNone) {
            v = f_.extra[sp_.extra + k];
        } else {
            // A reflection turns counter-clockwise into clockwise: the corners in reverse.
            const std::uint64_t i = base_ + o_->corners[pl_->mirrored ? s0_ + n_ - 1 - k : s0_ + k];
            const Projected& q = f_.projected[i];
            v = {q.x, q.y, q.iz, glm::dvec3(0.0)};
            if constexpr (M == Mode::Gouraud)
                v.a = glm::dvec3(sp_.corner_base != kNone ? f_.corner_values[sp_.corner_base + k] : f_.vertex_value[i]);
            else if constexpr (M == Mode::Phong)
                v.a = f_.corner_normal(sp_, k);
        }
        if constexpr (P) v.a *= v.iz;
        return v;
    }

    /// Asks for the corners' data ahead of operator[] (a hint: nothing is read but the
    /// corners' vertex indices).
    void prefetch() const {
        if (sp_.extra != kNone) {
            __builtin_prefetch(&f_.extra[sp_.extra]);
            return;
        }
        if constexpr (M == Mode::Gouraud)
            if (sp_.corner_base != kNone) __builtin_prefetch(&f_.corner_values[sp_.corner_base]);
        for (std::uint32_t k = 0; k < n_; ++k) {
            const std::uint64_t i = base_ + o_->corners[s0_ + k];
            __builtin_prefetch(&f_.projected[i]);
            if constexpr (M == Mode::Gouraud) __builtin_prefetch(&f_.vertex_value[i]);
            else if constexpr (M == Mode::Phong) __builtin_prefetch(&f_.normals[i]);
        }
    }

private:
    const Frame& f_;
    const ScreenPolygon& sp_;
    const Placement* pl_ = nullptr;
    const StoredObject* o_ = nullptr;
    std::uint32_t s0_ = 0, n_ = 0;
    std::uint64_t base_ = 0;
};

/// The edges made of one outline: how many, and which of them run up the screen in the
/// outline's order (bit i for edge i; `upward_known` false past 64 edges).
struct MadeEdges {
    std::uint32_t count = 0;
    std::uint64_t upward = 0;
    bool upward_known = true;
};

/// Appends polygon `sp`'s edges to `edges`, in outline order; horizontal ones, and those
/// that cross no row centre, are left out.
template <Mode M, bool P>
MadeEdges make_edges(const Frame& f, const ScreenPolygon& sp, std::vector<Edge>& edges) {
    const Outline<M, P> outline(f, sp);
    const Grid& g = f.grid;
    MadeEdges made;
    const std::uint32_t n = outline.size();
    if (n == 0) return made;
    // Each corner read, and its row found, once: the corners of edge k - 1 → k.
    const SVtx first = outline[0];
    const int first_row = g.row_of(first.y);
    SVtx from = first;
    int from_row = first_row;
    for (std::uint32_t k = 1; k <= n; ++k) {
        const SVtx to = k < n ? outline[k] : first;
        const int to_row = k < n ? g.row_of(to.y) : first_row;
        const SVtx* a = &from;
        const SVtx* b = &to;
        if (a->y != b->y) {  // a horizontal edge crosses no row centre
            const bool up = a->y > b->y;
            if (up) std::swap(a, b);
            // Rows whose centre yc satisfies a.y <= yc < b.y: the top-left fill rule.
            const int r0 = up ? to_row : from_row, r1 = up ? from_row : to_row;
            if (r0 < r1) {
                const double inv = 1.0 / (b->y - a->y);
                Edge e{r0, r1, a->y, a->x, (b->x - a->x) * inv, a->iz, (b->iz - a->iz) * inv, glm::vec3(0.0f),
                       glm::vec3(0.0f)};
                if constexpr (kInterpolates<M>) {
                    e.a0 = glm::vec3(a->a);
                    e.da = glm::vec3((b->a - a->a) * inv);
                }
                if (made.count >= 64) made.upward_known = false;
                else if (up) made.upward |= std::uint64_t{1} << made.count;
                edges.push_back(e);
                ++made.count;
            }
        }
        from = to;
        from_row = to_row;
    }
    return made;
}

/// A polygon's two chains: the edge of each at its top row. kNone: not two chains.
struct Chains {
    std::uint32_t left = kNone, right = kNone;
};

/// Whether the edges `e[0 .. made.count)` of a polygon on rows [top, bottom) make two
/// chains: in the outline's order, one run of edges down the screen and one up, each
/// crossing every row once, without gap or overlap — as a y-monotone outline's do (all
/// convex ones). Walking toward the bottom, the down chain's edges then come in the
/// outline's order and the up chain's in reverse, so no edge needs moving.
inline Chains find_chains(const Edge* e, const MadeEdges& made, int top, int bottom) {
    const std::uint32_t n = made.count;
    if (!made.upward_known || n < 2) return {};
    auto up = [&](std::uint32_t i) { return (made.upward >> i & 1) != 0; };
    auto next = [&](std::uint32_t i) { return i + 1 == n ? 0 : i + 1; };
    // The down run starts where an edge up is followed by one down.
    std::uint32_t start = kNone, turns = 0;
    for (std::uint32_t i = 0, prev = n - 1; i < n; prev = i++)
        if (up(prev) != up(i)) {
            ++turns;
            if (!up(i)) start = i;
        }
    if (turns != 2) return {};
    std::uint32_t i = start;
    int row = top;
    for (; !up(i); i = next(i)) {
        if (e[i].row0 != row) return {};
        row = e[i].row1;
    }
    if (row != bottom) return {};
    for (; up(i); i = next(i)) {
        if (e[i].row1 != row) return {};
        row = e[i].row0;
    }
    if (row != top) return {};
    return {start, start == 0 ? n - 1 : start - 1};
}

}  // namespace sr::softgra
