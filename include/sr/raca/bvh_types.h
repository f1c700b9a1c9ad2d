#pragma once
/// The data of raca's bounding-volume hierarchy: its two kinds of node and the ray as the
/// box tests see it. bvh.h builds and walks it.
#include <cstdint>

#include <glm/vec3.hpp>

#include "sr/util/big_array.h"

namespace sr::raca {

/// Four children's boxes in doubles, one lane each: for scenes whose coordinates single
/// precision cannot hold (see WideNode).
struct alignas(32) BvhNode {
    double lo[3][4], hi[3][4];  ///< child k's box along axis a: [lo[a][k], hi[a][k]]; unused: [+inf, -inf]
    std::uint32_t first[4];     ///< child k: an inner node's index, or a leaf's first index in Bvh::order
    std::uint16_t count[4];     ///< child k: a leaf's item count; 0 for an inner node
    std::uint32_t children;     ///< lanes in use, 1 to 4 (fewer than 2 only at a root)
};

/// Eight children's boxes in floats, rounded outward from the exact boxes (so they still
/// enclose them), tested at once in one AVX2 register: half the bytes per child of a
/// BvhNode and twice the children per load.
struct alignas(32) WideNode {
    float lo[3][8], hi[3][8];  ///< child k's box along axis a; unused: [+inf, -inf]
    std::uint32_t first[8];    ///< as in BvhNode
    std::uint16_t count[8];
    std::uint32_t children;  ///< lanes in use, 1 to 8
};

/// Which nodes build_bvh makes: floats where the scene's coordinates allow (Auto), or
/// either kind forced (the tests).
enum class BvhBoxes { Auto, Double, Float };

/// How a walk names the items of a leaf (Bvh::lookup): by their numbers, or (numbers null:
/// a hierarchy whose order was taken) by their places in leaf order, whose owner's records,
/// `stride` bytes each from `records`, a walk asks for as it enters the leaf.
struct ItemLookup {
    const std::uint32_t* numbers = nullptr;
    const char* records = nullptr;
    std::uint32_t stride = 0;
};

/// Its arrays are BigArrays: at a million items they are tens of MiB, touched once. Exactly
/// one of `nodes` and `wide` is filled (none: empty).
struct Bvh {
    BigArray<BvhNode> nodes;        ///< nodes[0] is the root, when the boxes are doubles
    BigArray<WideNode> wide;        ///< wide[0] is the root, when they are floats
    BigArray<std::uint32_t> order;  ///< the items' numbers in leaf order (empty once taken: take_order)
    glm::dvec3 lo{0.0}, hi{0.0};    ///< the box of every item (when not empty)
    double bound = 0;               ///< the largest |coordinate| of lo and hi
    bool empty() const { return nodes.empty() && wide.empty(); }
    /// Hands the item numbers over, in leaf order, to an owner that keeps what it tests of
    /// its items in that order, one record of `stride` bytes an item from `records`: the
    /// walks then visit each item by its place in leaf order. The records stay the owner's
    /// (a copy of this hierarchy points at the same ones).
    BigArray<std::uint32_t> take_order(const void* records, std::uint32_t stride) {
        BigArray<std::uint32_t> taken;
        taken.swap(order);
        taken_ = {nullptr, static_cast<const char*>(records), stride};
        return taken;
    }
    /// What the walks name a leaf's items by.
    ItemLookup lookup() const { return order.empty() ? taken_ : ItemLookup{order.data()}; }

private:
    ItemLookup taken_;  ///< the records of the owner that took the order
};

/// A ray as the box tests see it: its origin, the inverses of its direction's components
/// (zero where a component is zero: that slab is tested by position), and which of them
/// are negative (the ray then enters a slab through its high face).
struct SlabRay {
    glm::dvec3 origin, inv;
    bool flat[3], negative[3];
    SlabRay(const glm::dvec3& o, const glm::dvec3& d) : origin(o) {
        for (int a = 0; a < 3; ++a) {
            flat[a] = d[a] == 0;
            negative[a] = d[a] < 0;
            inv[a] = flat[a] ? 0.0 : 1.0 / d[a];
        }
    }
};

}  // namespace sr::raca
