#pragma once
/// A bounding-volume hierarchy over boxes, for raca's tracers: built by the binned surface-
/// area heuristic, splitting in two, into nodes of up to eight children (the tree that
/// collapsing the binary one would give, src/raca/bvh_build.h) whose float boxes a ray
/// tests at once — in one AVX2 register where the processor has AVX2, else in SSE2 halves
/// (the same arithmetic, the same results). The float boxes are rounded outward from the
/// exact corners and the test allows for its own rounding, so it never culls what the
/// exact polygon test would hit (bvh_box_float.h). A scene that floats
/// cannot hold gets four-wide double nodes instead (bvh_box_double.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "sr/raca/bvh_box_float.h"
#include "sr/raca/bvh_types.h"
#include "sr/raca/bvh_walk.h"
#include "sr/util/big_array.h"
#include "sr/util/numerics.h"
#include "sr/util/parallel.h"

namespace sr::raca {

/// An item of a hierarchy as the build takes it and moves it: its box and its number, a
/// cache line (the build partitions these records themselves, so each of its passes reads
/// memory in order).
struct alignas(64) BvhItem {
    glm::dvec3 lo;
    double index = 0;  ///< the item's number (what its leaf holds), exact in a double
    glm::dvec3 hi;
    double unused = 0;
    BvhItem() = default;
    BvhItem(const glm::dvec3& l, const glm::dvec3& h, std::uint32_t i) : lo(l), index(i), hi(h) {}
};

namespace bvh_detail {

/// An item as the build in single precision takes it: its box rounded outward to floats
/// (float_down, float_up), half a BvhItem's bytes. Rounding is monotonic, so the box of any
/// set of these is the float rounding of their exact box: the nodes' float boxes come out
/// the same values either way, a zero's sign aside (the tree itself may differ where the
/// heuristic's costs do).
struct alignas(32) FloatItem {
    float lo[3];
    std::uint32_t index;
    float hi[3];
    float unused = 0;
    FloatItem() = default;
    FloatItem(const glm::dvec3& l, const glm::dvec3& h, std::uint32_t i)
        : lo{float_down(l.x), float_down(l.y), float_down(l.z)}, index(i), hi{float_up(h.x), float_up(h.y), float_up(h.z)} {}
};

/// Chunks' boxes, as the passes over items make them, and their union.
using ChunkBoxes = std::vector<std::pair<glm::dvec3, glm::dvec3>>;
inline void union_of(const ChunkBoxes& part, glm::dvec3& lo, glm::dvec3& hi) {
    lo = glm::dvec3(HUGE_VAL);
    hi = glm::dvec3(-HUGE_VAL);
    for (const auto& [l, h] : part) {
        lo = glm::min(lo, l);
        hi = glm::max(hi, h);
    }
}

}  // namespace bvh_detail

/// The items of a build as bvh_items makes them: each box rounded outward to floats where
/// float boxes fit them all and the build may take them (half the bytes to make, keep and
/// move), else exact; with their exact bounds.
struct BvhItems {
    BigArray<bvh_detail::FloatItem> floats;
    BigArray<BvhItem> exact;
    glm::dvec3 lo{0.0}, hi{0.0};
    std::size_t size() const { return floats.size() + exact.size(); }
};

/// The hierarchy over `items` (their numbers then in Bvh::order, in leaf order, until an
/// owner takes them: Bvh::take_order), built on
/// `threads` (the same hierarchy at any count), its nodes of the kind `boxes` asks for, its
/// leaves of at most `leaf_items` (1 to 8: 1 where an item costs far more than a box test,
/// as a placed copy does). Exact items are rounded to floats first where float boxes fit.
Bvh build_bvh(BvhItems items, int threads = 1, BvhBoxes boxes = BvhBoxes::Auto, std::uint32_t leaf_items = 8);
Bvh build_bvh(BigArray<BvhItem> items, int threads = 1, BvhBoxes boxes = BvhBoxes::Auto,
              std::uint32_t leaf_items = 8);

/// From this many items a hierarchy's nodes (some 35 MB and more), and its items' data,
/// far outgrow the caches: a node or a vertex visited is mostly a miss. The build then
/// makes bigger leaves (fewer nodes), and InstanceTracer's walks ask for a leaf's
/// triangles' vertices as they enter it (AsksAhead, bvh_walk.h).
constexpr std::size_t kOutOfCacheItems = std::size_t(1) << 20;

/// The build's unit of parallel work over items: passes over them go in chunks of this many
/// (the same chunks at any thread count, merged in chunk order).
constexpr std::size_t kBuildChunk = std::size_t(1) << 14;

/// The items of a hierarchy over `count` candidates, made on `threads`: candidate i where
/// keep(i), numbered i, its box from box_of(i, lo, hi); in candidate order at any thread
/// count (counted per chunk first, then each chunk's items written where they belong).
/// Rounded to floats as they are made, unless `boxes` asks for double nodes or their
/// bounds turn out too wide for floats (then made again, exact: rare). Both functions are
/// called from several threads, more than once a candidate: they must only read.
template <class Keep, class BoxOf>
BvhItems bvh_items(std::uint32_t count, int threads, Keep&& keep, BoxOf&& box_of, BvhBoxes boxes = BvhBoxes::Auto) {
    constexpr std::size_t kChunk = kBuildChunk;
    const std::size_t chunks = (count + kChunk - 1) / kChunk;
    std::vector<std::size_t> start(chunks + 1, 0);
    parallel_chunks(count, kChunk, threads, [&](std::size_t b, std::size_t e, int c, int) {
        std::size_t n = 0;
        for (std::size_t i = b; i < e; ++i) n += keep(static_cast<std::uint32_t>(i)) ? 1 : 0;
        start[static_cast<std::size_t>(c) + 1] = n;
    });
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    BvhItems out;
    if (start.back() == 0) return out;
    // Writes each chunk's items as Item, and its exact bounds.
    bvh_detail::ChunkBoxes part(chunks, {glm::dvec3(HUGE_VAL), glm::dvec3(-HUGE_VAL)});
    auto make = [&](auto& items) {
        items.resize(start.back());
        parallel_chunks(count, kChunk, threads, [&](std::size_t b, std::size_t e, int c, int) {
            std::size_t at = start[static_cast<std::size_t>(c)];
            glm::dvec3 clo(HUGE_VAL), chi(-HUGE_VAL);
            for (std::size_t i = b; i < e; ++i) {
                const std::uint32_t k = static_cast<std::uint32_t>(i);
                if (!keep(k)) continue;
                glm::dvec3 lo, hi;
                box_of(k, lo, hi);
                clo = glm::min(clo, lo);
                chi = glm::max(chi, hi);
                items[at++] = typename std::remove_reference_t<decltype(items)>::value_type(lo, hi, k);
            }
            part[static_cast<std::size_t>(c)] = {clo, chi};
        });
    };
    if (boxes == BvhBoxes::Double) make(out.exact);
    else make(out.floats);
    bvh_detail::union_of(part, out.lo, out.hi);
    if (!out.floats.empty() && !bvh_detail::float_boxes_fit(out.lo, out.hi)) {
        BigArray<bvh_detail::FloatItem>().swap(out.floats);
        make(out.exact);
    }
    return out;
}

/// The box tests' instruction sets: AVX2 where the processor has it (decided once).
enum class Lanes4 { Sse2, Avx2 };
Lanes4 native_lanes();

namespace bvh_detail {

/// A visit passed by pointer: the walks in doubles, which few scenes and rays take, are
/// compiled once (bvh.cpp) rather than once per visit, and a visit's body inlines only
/// into the walks that matter.
struct VisitRef {
    void* visit;
    bool (*call)(void*, std::uint32_t);
    bool operator()(std::uint32_t i) const { return call(visit, i); }
};

/// walk_bvh in doubles (nearest first whatever the order asked: the same items): on the
/// BvhNodes, or on the WideNodes for a ray floats cannot hold.
void walk_doubles(const Bvh& bvh, const SlabRay& r, const double& tmax, double pad, std::uint64_t& boxes,
                  VisitRef visit, Lanes4 lanes);

/// walk_bvh on the float nodes, for a ray `fr` holds: the test without per-axis checks
/// where no axis is flat; `generic` takes the one with them whatever the ray (the tests).
template <WalkOrder kOrder, class Visit>
void walk_floats(const Bvh& bvh, const FloatRay& fr, const double& tmax, std::uint64_t& boxes, Visit& visit,
                 Lanes4 lanes, bool generic = false) {
    const WideNode* nodes = bvh.wide.data();
    const ItemLookup items = bvh.lookup();
    if (fr.any_flat || generic) {
        if (lanes == Lanes4::Avx2) walk_avx2<kOrder>(nodes, items, FloatBoxes<Avx2>{fr}, tmax, boxes, visit);
        else walk_sse2<kOrder>(nodes, items, FloatBoxes<Sse2>{fr}, tmax, boxes, visit);
    } else if (lanes == Lanes4::Avx2) {
        walk_avx2<kOrder>(nodes, items, FloatBoxes<Avx2, false>{fr}, tmax, boxes, visit);
    } else {
        walk_sse2<kOrder>(nodes, items, FloatBoxes<Sse2, false>{fr}, tmax, boxes, visit);
    }
}

}  // namespace bvh_detail

/// Visits the items of every leaf whose box the ray enters before `tmax` (read again at each
/// step: a visit may lower it), nearer boxes first (kOrder NearestFirst) or in any order;
/// stops when `visit(item)` returns false (`item`: its number, or its place in leaf order
/// where the order was taken). Every box is widened by `pad`. Counts the box tests into
/// `boxes`.
template <WalkOrder kOrder = WalkOrder::NearestFirst, class Visit>
void walk_bvh(const Bvh& bvh, const SlabRay& r, const double& tmax, double pad, std::uint64_t& boxes, Visit&& visit,
              Lanes4 lanes = native_lanes()) {
    using namespace bvh_detail;
    FloatRay fr;
    if (!bvh.wide.empty() && fr.set(r, pad, bvh.bound)) {
        walk_floats<kOrder>(bvh, fr, tmax, boxes, visit, lanes);
    } else if (!bvh.empty()) {
        using V = std::remove_reference_t<Visit>;
        auto call = [](void* v, std::uint32_t i) -> bool { return (*static_cast<V*>(v))(i); };
        walk_doubles(bvh, r, tmax, pad, boxes, VisitRef{&visit, call}, lanes);
    }
}

}  // namespace sr::raca
