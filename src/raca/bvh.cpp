#include "sr/raca/bvh.h"

#include <algorithm>
#include <limits>

#include "bvh_binary.h"
#include "sr/raca/bvh_box_double.h"
#include "sr/util/parallel.h"

namespace sr::raca {

namespace {

using bvh_detail::BinaryNode;
using bvh_detail::FloatItem;
using bvh_detail::Forest;

/// Collapses the binary tree into nodes of up to kWidth children: a node takes its binary
/// node's two children and opens the largest inner one among them until it holds kWidth.
/// `Node` is BvhNode (double boxes, copied) or WideNode (float boxes, rounded outward).
template <class Node>
class Collapser {
public:
    using Ref = Forest::Ref;
    static constexpr std::uint32_t kWidth = sizeof(Node::first) / sizeof(Node::first[0]);
    Collapser(const Forest& forest, BigArray<Node>& out) : f_(forest), out_(out) {}

    std::uint32_t node(Ref b) {
        Ref kids[kWidth];
        std::uint32_t n = 0;
        if (f_.at(b).count > 0) {
            kids[n++] = b;  // a root that is a leaf
        } else {
            kids[n++] = f_.left(b);
            kids[n++] = f_.right(b);
            while (n < kWidth) {
                int open = -1;
                double widest = -1;
                for (std::uint32_t k = 0; k < n; ++k)
                    if (f_.at(kids[k]).count == 0 && area(kids[k]) > widest) {
                        widest = area(kids[k]);
                        open = static_cast<int>(k);
                    }
                if (open < 0) break;
                const Ref c = kids[open];
                for (std::uint32_t k = n; k > static_cast<std::uint32_t>(open) + 1; --k) kids[k] = kids[k - 1];
                kids[open] = f_.left(c);
                kids[open + 1] = f_.right(c);
                ++n;
            }
        }
        const std::uint32_t index = static_cast<std::uint32_t>(out_.size());
        out_.emplace_back();
        Node filled{};
        filled.children = n;
        for (std::uint32_t k = 0; k < kWidth; ++k)
            for (int a = 0; a < 3; ++a) {
                constexpr double inf = std::numeric_limits<double>::infinity();
                set_box(filled, a, k, k < n ? f_.at(kids[k]).lo[a] : inf, k < n ? f_.at(kids[k]).hi[a] : -inf);
            }
        for (std::uint32_t k = 0; k < n; ++k) {
            const BinaryNode& c = f_.at(kids[k]);
            filled.count[k] = c.count;
            filled.first[k] = c.count > 0 ? c.first : node(kids[k]);
        }
        out_[index] = filled;
        return index;
    }

private:
    static void set_box(BvhNode& n, int a, std::uint32_t k, double lo, double hi) {
        n.lo[a][k] = lo;
        n.hi[a][k] = hi;
    }
    static void set_box(WideNode& n, int a, std::uint32_t k, double lo, double hi) {
        n.lo[a][k] = bvh_detail::float_down(lo);
        n.hi[a][k] = bvh_detail::float_up(hi);
    }

    double area(Ref b) const {
        const glm::dvec3 e = f_.at(b).hi - f_.at(b).lo;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }

    const Forest& f_;
    BigArray<Node>& out_;
};

}  // namespace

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
    const std::uint32_t* order = bvh.order.data();
    constexpr WalkOrder kNearest = WalkOrder::NearestFirst;
    if (!bvh.wide.empty()) walk_sse2<kNearest>(bvh.wide.data(), order, WideDoubleBoxes{r, pad}, tmax, boxes, visit);
    else if (lanes == Lanes4::Avx2) walk_avx2<kNearest>(bvh.nodes.data(), order, DoubleBoxes{r, pad}, tmax, boxes, visit);
    else walk_sse2<kNearest>(bvh.nodes.data(), order, DoubleBoxes{r, pad}, tmax, boxes, visit);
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
                in.floats[i] = FloatItem(items[i].lo, items[i].hi, static_cast<std::uint32_t>(items[i].index));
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
    Forest forest;
    Forest::Ref root;
    if (!items.floats.empty()) {
        root = bvh_detail::build_forest(items.floats, out.order, leaf_items, threads, forest);
        BigArray<FloatItem>().swap(items.floats);  // freed before the nodes are collapsed: the peak is lower
    } else {
        root = bvh_detail::build_forest(items.exact, out.order, leaf_items, threads, forest);
        BigArray<BvhItem>().swap(items.exact);
    }
    out.lo = items.lo;  // exact, whichever records the build took
    out.hi = items.hi;
    out.bound = std::max(numerics::max_abs(out.lo), numerics::max_abs(out.hi));
    std::size_t binary = 0;
    for (const BigArray<BinaryNode>& p : forest.pieces) binary += p.size();
    if (floats) {
        out.wide.reserve(binary / 2 + 1);  // at most one per inner binary node
        Collapser<WideNode>(forest, out.wide).node(root);
    } else {
        out.nodes.reserve(binary / 2 + 1);
        Collapser<BvhNode>(forest, out.nodes).node(root);
    }
    return out;
}

}  // namespace sr::raca
