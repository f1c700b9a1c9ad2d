#pragma once
/// raca's hierarchy build (bvh_build.cpp): the binned surface-area heuristic splits the
/// items' ranges in two, and each node of four or eight children takes its range's two
/// halves and splits the largest inner one among them again until it holds its width, as
/// collapsing the binary tree would, without that tree ever being stored.
#include <cstdint>

#include "sr/raca/bvh.h"
#include "sr/util/big_array.h"

namespace sr::raca::bvh_detail {

/// Builds the nodes over `items` (exact boxes, or floats rounded outward) on `threads` into
/// `out` (the same nodes, in the same places, at any thread count), nodes[0] the root,
/// leaves of at most `leaf_items` (1 to 8), reordering the items; `order` (of their count)
/// gets their numbers in leaf order. `items` is freed before the nodes are laid out.
/// Item: BvhItem or FloatItem; Node: BvhNode or WideNode.
template <class Item, class Node>
void build_nodes(BigArray<Item>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items, int threads,
                 BigArray<Node>& out);

}  // namespace sr::raca::bvh_detail
