#pragma once
/// raca's hierarchy, first step (bvh_binary.cpp): the binary tree the binned surface-area
/// heuristic builds, before bvh.cpp collapses it into nodes of four or eight children.
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/raca/bvh.h"
#include "sr/util/big_array.h"

namespace sr::raca::bvh_detail {

/// A node of the binary tree the build makes first: its left child follows it.
struct BinaryNode {
    glm::dvec3 lo, hi;
    std::uint32_t first;  ///< leaf: first index in Bvh::order; inner: right child
    std::uint16_t count;  ///< leaf: item count; inner: 0
};
/// The binary tree as built: the top few levels, split first on one thread (piece 0), and
/// below them the subtrees each built into a piece of its own, at once (pieces 1...). A
/// node is named by its piece and index; a subtree's children are found as one builder
/// lays them out, the top's in `top_children`.
struct Forest {
    using Ref = std::uint64_t;  ///< piece << 32 | index
    std::vector<BigArray<BinaryNode>> pieces;
    std::vector<std::pair<Ref, Ref>> top_children;  ///< per node of piece 0 (inner ones)

    static Ref ref(std::uint64_t piece, std::uint32_t index) { return piece << 32 | index; }
    const BinaryNode& at(Ref r) const { return pieces[r >> 32][static_cast<std::uint32_t>(r)]; }
    Ref left(Ref r) const { return r >> 32 == 0 ? top_children[static_cast<std::uint32_t>(r)].first : r + 1; }
    Ref right(Ref r) const {
        return r >> 32 == 0 ? top_children[static_cast<std::uint32_t>(r)].second : ref(r >> 32, at(r).first);
    }
};

/// Builds the binary tree over `items` (exact boxes, or floats rounded outward) on `threads`
/// into `f` (the same tree, node for node, at any thread count), leaves of at most
/// `leaf_items` (1 to 8), reordering the items; `order` (of their count) gets their numbers
/// in leaf order. Returns the root.
Forest::Ref build_forest(BigArray<BvhItem>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items,
                         int threads, Forest& f);
Forest::Ref build_forest(BigArray<FloatItem>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items,
                         int threads, Forest& f);

}  // namespace sr::raca::bvh_detail
