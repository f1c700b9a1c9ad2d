#include "sr/raca/bvh.h"

#include <algorithm>
#include <limits>

#include "bvh_build.h"
#include "sr/raca/bvh_box_double.h"
#include "sr/util/parallel.h"

namespace sr::raca {

Lanes4 native_lanes() {
    static const Lanes4 lanes = __builtin_cpu_supports("avx2") ? Lanes4::Avx2 : Lanes4::Sse2;
    return lanes;
}

namespace bvh_detail {

bool float_boxes_fit(const glm::dvec3& lo, const glm::dvec3& hi) {
    const double norm = std::max(numerics::max_abs(lo), numerics::max_abs(hi));  // as Bvh::bound
    const glm::dvec3 e = hi - lo;
    const double extent = std::max({e.x, e.y, e.z});
    return norm <= 0x1p100 && extent >= 0x1p-100 && extent >= norm * 0x1p-12;
}

void walk_doubles(const Bvh& bvh, const SlabRay& r, const double& tmax, double pad, std::uint64_t& boxes,
                  VisitRef visit, Lanes4 lanes) {
    const ItemLookup items = bvh.lookup();
    constexpr WalkOrder kNearest = WalkOrder::NearestFirst;
    if (!bvh.wide.empty()) walk_sse2<kNearest>(bvh.wide.data(), items, WideDoubleBoxes{r, pad}, tmax, boxes, visit);
    else if (lanes == Lanes4::Avx2) walk_avx2<kNearest>(bvh.nodes.data(), items, DoubleBoxes{r, pad}, tmax, boxes, visit);
    else walk_sse2<kNearest>(bvh.nodes.data(), items, DoubleBoxes{r, pad}, tmax, boxes, visit);
}

}  // namespace bvh_detail

Bvh build_bvh(BigArray<BvhItem> items, int threads, BvhBoxes boxes, std::uint32_t leaf_items) {
    BvhItems in;
    if (items.empty()) return {};
    // The items' exact bounds decide the kind of node. Where float boxes fit the scene,
    // each item's box is rounded outward to floats first.
    constexpr std::size_t kChunk = kBuildChunk;
    bvh_detail::ChunkBoxes part((items.size() + kChunk - 1) / kChunk);
    parallel_chunks(items.size(), kChunk, threads, [&](std::size_t b, std::size_t e, int c, int) {
        glm::dvec3 lo = items[b].lo, hi = items[b].hi;
        for (std::size_t i = b + 1; i < e; ++i) {
            lo = glm::min(lo, items[i].lo);
            hi = glm::max(hi, items[i].hi);
        }
        part[c] = {lo, hi};
    });
    bvh_detail::union_of(part, in.lo, in.hi);
    if (boxes != BvhBoxes::Double && bvh_detail::float_boxes_fit(in.lo, in.hi)) {
        in.floats.resize(items.size());
        parallel_chunks(items.size(), kChunk, threads, [&](std::size_t b, std::size_t e, int, int) {
            for (std::size_t i = b; i < e; ++i)
                in.floats[i] = bvh_detail::FloatItem(items[i].lo, items[i].hi, static_cast<std::uint32_t>(items[i].index));
        });
        BigArray<BvhItem>().swap(items);  // freed before the build: the peak is lower
    } else {
        in.exact = std::move(items);
    }
    return build_bvh(std::move(in), threads, boxes, leaf_items);
}

Bvh build_bvh(BvhItems items, int threads, BvhBoxes boxes, std::uint32_t leaf_items) {
    Bvh out;
    if (items.size() == 0) return out;
    out.order.resize(items.size());  // each written once the build has placed its item
    leaf_items = std::clamp(leaf_items, 1u, 8u);
    // Float items where float boxes fit (they are made only then); exact ones for the
    // double nodes, or for float nodes forced on a scene they do not fit. Either way the
    // float nodes get the same values (rounding is monotonic; a zero's sign may differ).
    const bool floats = boxes == BvhBoxes::Float || (boxes == BvhBoxes::Auto && bvh_detail::float_boxes_fit(items.lo, items.hi));
    auto build = [&](auto& nodes) {
        if (!items.floats.empty()) bvh_detail::build_nodes(items.floats, out.order, leaf_items, threads, nodes);
        else bvh_detail::build_nodes(items.exact, out.order, leaf_items, threads, nodes);
    };
    if (floats) build(out.wide);
    else build(out.nodes);
    out.lo = items.lo;  // exact, whichever records the build took
    out.hi = items.hi;
    out.bound = std::max(numerics::max_abs(out.lo), numerics::max_abs(out.hi));
    return out;
}

}  // namespace sr::raca
