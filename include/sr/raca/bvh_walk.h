#pragma once
/// The traversal of raca's hierarchy, one body for every node kind and box test (see
/// bvh_box_double.h and bvh_box_float.h), compiled into one entry point per instruction set.
#include <cstddef>
#include <cstdint>

#include "sr/raca/bvh_types.h"

namespace sr::raca::bvh_detail {

/// The binary tree the nodes come from is at most 80 deep (bvh.cpp), and each node on the
/// way down pushes at most its children but one.
constexpr int kMaxBinaryDepth = 80;

/// Asks for the lines of the first and the last byte of [at, at + bytes): every line of a
/// span of at most two (a vertex's coordinates), the ends of a longer one.
[[gnu::always_inline]] inline void prefetch_ends(const void* at, std::size_t bytes) {
    __builtin_prefetch(at);
    __builtin_prefetch(static_cast<const char*>(at) + bytes - 1);
}

/// Asks for a child a walk has entered before it gets there: an inner node's lines, or a
/// leaf's first item numbers or records. On a hierarchy far larger than the caches a node
/// is mostly a miss; asked for together, the children's misses overlap instead of coming
/// one by one.
template <class Node>
[[gnu::always_inline]] inline void prefetch_child(const Node* nodes, const ItemLookup& items, std::uint32_t first,
                                                  std::uint32_t count) {
    if (count == 0) {
        const char* n = reinterpret_cast<const char*>(nodes + first);
        for (std::size_t line = 0; line < sizeof(Node); line += 64) __builtin_prefetch(n + line);
    } else if (items.numbers != nullptr) {
        __builtin_prefetch(items.numbers + first);
    } else {  // the first and the last record's lines (a leaf's are at most 8 of them)
        prefetch_ends(items.records + static_cast<std::size_t>(first) * items.stride,
                      static_cast<std::size_t>(count) * items.stride);
    }
}

/// A visit that also asks, as a walk enters a leaf, for what its items' tests will read:
/// visit.ahead(first, count) with the leaf's places in leaf order, [first, first + count),
/// before the walk visits their items (the places themselves where the hierarchy's order
/// was taken, Bvh::take_order; else order[place]). A leaf's items then wait on their data
/// together rather than one after another. The packet walk also tells it of the leaf that
/// waits next on its stack, which it may visit later or never. The float walks ask it; the
/// walk in doubles (VisitRef) does not.
template <class Visit>
concept AsksAhead = requires(Visit& v, std::uint32_t i) { v.ahead(i, i); };

template <class Visit>
[[gnu::always_inline]] inline void enter_leaf(Visit& visit, std::uint32_t first, std::uint32_t count) {
    if constexpr (AsksAhead<Visit>) visit.ahead(first, count);
}

/// The item at place i of the leaf order: its number, or (a hierarchy whose order was
/// taken, Bvh::take_order) the place itself.
[[gnu::always_inline]] inline std::uint32_t leaf_item(const ItemLookup& items, std::uint32_t i) {
    return items.numbers != nullptr ? items.numbers[i] : i;
}

}  // namespace sr::raca::bvh_detail

namespace sr::raca {

/// The order in which a walk takes the children a ray enters: nearest first (for the nearest
/// hit: a near hit lowers the bound early), or as they come (for any hit: a shadow ray).
enum class WalkOrder { NearestFirst, Any };

}  // namespace sr::raca

namespace sr::raca::bvh_detail {

/// walk_bvh's body (see there): `nodes` are the hierarchy's, `test` the box test on them.
template <WalkOrder kOrder, class Test, class Visit>
[[gnu::always_inline]] inline void walk(const typename Test::Node* nodes, ItemLookup items,
                                        const Test& test, const double& tmax, std::uint64_t& boxes, Visit& visit) {
    using Dist = typename Test::Dist;
    constexpr unsigned kWidth = Test::kWidth;
    // A child the ray enters waits on the stack with its entry t (the nearest is taken at
    // once), dropped if a hit has come nearer since.
    struct Pending {
        std::uint32_t first, count;  ///< count 0: inner node `first`; else a leaf's items
        Dist t;
    } stack[(kWidth - 1) * kMaxBinaryDepth + 1];
    int top = 0;
    std::uint32_t first = 0, count = 0;
    // Counted in a register and added once: `boxes` in memory would cost a store per node.
    std::uint64_t tested = 0;
    for (;;) {
        if (count > 0) {
            enter_leaf(visit, first, count);
            for (std::uint32_t i = first; i < first + count; ++i)
                if (!visit(leaf_item(items, i))) {
                    boxes += tested;
                    return;
                }
        } else {
            const typename Test::Node& n = nodes[first];
            tested += n.children;
            Dist t[kWidth];
            unsigned hits = test.enter(n, tmax, t);
            if (hits != 0) {
                unsigned k = static_cast<unsigned>(__builtin_ctz(hits));
                hits &= hits - 1;
                if (hits == 0) {  // one child entered: straight on
                    first = n.first[k];
                    count = n.count[k];
                    continue;
                }
                if constexpr (kOrder == WalkOrder::Any) {  // on into the first, the others wait
                    const unsigned go = k;
                    do {
                        k = static_cast<unsigned>(__builtin_ctz(hits));
                        hits &= hits - 1;
                        prefetch_child(nodes, items, n.first[k], n.count[k]);
                        stack[top++] = {n.first[k], n.count[k], t[k]};
                    } while (hits != 0);
                    first = n.first[go];
                    count = n.count[go];
                    continue;
                }
                // Several: pushed in order of entry, nearest on top (ties: the lower lane
                // nearer), then the nearest taken.
                const int base = top;
                for (;;) {
                    prefetch_child(nodes, items, n.first[k], n.count[k]);
                    int j = top++;
                    while (j > base && stack[j - 1].t < t[k]) {
                        stack[j] = stack[j - 1];
                        --j;
                    }
                    stack[j] = {n.first[k], n.count[k], t[k]};
                    if (hits == 0) break;
                    k = static_cast<unsigned>(__builtin_ctz(hits));
                    hits &= hits - 1;
                }
                --top;
                first = stack[top].first;
                count = stack[top].count;
                continue;
            }
        }
        do {  // the next waiting child still in front of the nearest hit
            if (top == 0) {
                boxes += tested;
                return;
            }
            --top;
        } while (Test::beyond(stack[top].t, tmax));
        first = stack[top].first;
        count = stack[top].count;
    }
}

template <WalkOrder kOrder, class Test, class Visit>
[[gnu::target("avx2")]] void walk_avx2(const typename Test::Node* nodes, ItemLookup items,
                                       const Test& test, const double& tmax, std::uint64_t& boxes, Visit& visit) {
    walk<kOrder>(nodes, items, test, tmax, boxes, visit);
}

template <WalkOrder kOrder, class Test, class Visit>
void walk_sse2(const typename Test::Node* nodes, ItemLookup items, const Test& test, const double& tmax,
               std::uint64_t& boxes, Visit& visit) {
    walk<kOrder>(nodes, items, test, tmax, boxes, visit);
}

}  // namespace sr::raca::bvh_detail
