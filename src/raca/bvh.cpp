#include "sr/raca/bvh.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include <glm/common.hpp>

#include "sr/raca/bvh_box_double.h"
#include "sr/util/parallel.h"

namespace sr::raca {

namespace {

constexpr double kBig = std::numeric_limits<double>::max();
constexpr std::uint32_t kMaxBins = 16;

/// A node of the binary tree the build makes first: its left child follows it.
struct BinaryNode {
    glm::dvec3 lo, hi;
    std::uint32_t first;  ///< leaf: first index in Bvh::order; inner: right child
    std::uint16_t count;  ///< leaf: item count; inner: 0
};

/// Four doubles in two SSE2 registers: x and y, then z and a lane the build ignores (so the
/// code is the same with or without AVX). min and max are written as glm writes them,
/// (b < a ? b : a), so every box has the bits glm would give it.
struct Lanes {
    using Two = double __attribute__((vector_size(16)));
    Two xy, zw;
    double operator[](int i) const { return i < 2 ? xy[i] : zw[i - 2]; }
    Lanes operator+(const Lanes& o) const { return {xy + o.xy, zw + o.zw}; }
    Lanes operator-(const Lanes& o) const { return {xy - o.xy, zw - o.zw}; }
    Lanes operator-() const { return {-xy, -zw}; }
};
inline Lanes lanes_min(const Lanes& a, const Lanes& b) {
    return {b.xy < a.xy ? b.xy : a.xy, b.zw < a.zw ? b.zw : a.zw};
}
inline Lanes lanes_max(const Lanes& a, const Lanes& b) {
    return {a.xy < b.xy ? b.xy : a.xy, a.zw < b.zw ? b.zw : a.zw};
}
inline Lanes lanes_of(double x, double y, double z, double w) { return {Lanes::Two{x, y}, Lanes::Two{z, w}}; }
inline glm::dvec3 to_dvec3(const Lanes& v) { return {v.xy[0], v.xy[1], v.zw[0]}; }
const Lanes kAllBig = lanes_of(kBig, kBig, kBig, kBig);

/// An item's box as lanes (its fourth lanes its number and an unused zero), and twice its
/// centre (the same bits each time it is made).
static_assert(sizeof(BvhItem) == 64 && offsetof(BvhItem, index) == 24 && offsetof(BvhItem, hi) == 32);
inline Lanes lo_of(const BvhItem& it) {
    Lanes l;
    std::memcpy(&l, &it.lo, sizeof l);
    return l;
}
inline Lanes hi_of(const BvhItem& it) {
    Lanes h;
    std::memcpy(&h, &it.hi, sizeof h);
    return h;
}
inline Lanes centre_of(const BvhItem& it) { return lo_of(it) + hi_of(it); }
inline std::uint32_t index_of(const BvhItem& it) { return static_cast<std::uint32_t>(it.index); }

/// The box of a range of items and the box of their centres.
struct Bounds {
    Lanes lo = kAllBig, hi = -kAllBig, clo = kAllBig, chi = -kAllBig;
    void add(const BvhItem& it) {
        const Lanes l = lo_of(it), h = hi_of(it);
        lo = lanes_min(lo, l);
        hi = lanes_max(hi, h);
        const Lanes c = l + h;
        clo = lanes_min(clo, c);
        chi = lanes_max(chi, c);
    }
    static Bounds of(const BvhItem* first, const BvhItem* last) {
        Bounds b;
        for (const BvhItem* it = first; it != last; ++it) b.add(*it);
        return b;
    }
};

/// Builds a binary tree top-down over the items' boxes (binned SAH, see split()). Several
/// builders may work at once on disjoint ranges of one item array, each into its own nodes.
class Builder {
public:
    /// What split() decides for a range: where it is split (`end`: a leaf), and the bounds
    /// of the two sides.
    struct Split {
        std::uint32_t mid;
        Bounds left, right;
    };

    Builder(BigArray<BinaryNode>& nodes, BigArray<BvhItem>& items) : nodes_(nodes), items_(items) {}

    /// The subtree over items[begin, end), of bounds `b`, into the nodes, in preorder;
    /// returns its root.
    std::uint32_t node(std::uint32_t begin, std::uint32_t end, int depth, const Bounds& b) {
        const Split s = split(begin, end, depth, b);
        const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back({to_dvec3(b.lo), to_dvec3(b.hi), begin, static_cast<std::uint16_t>(end - begin)});
        if (s.mid == end) return index;           // a leaf
        node(begin, s.mid, depth + 1, s.left);    // the left child follows its parent directly
        const std::uint32_t right = node(s.mid, end, depth + 1, s.right);
        nodes_[index].first = right;
        nodes_[index].count = 0;
        return index;
    }

    /// Where to split items[begin, end), of bounds `b`, the range partitioned there.
    Split split(std::uint32_t begin, std::uint32_t end, int depth, const Bounds& b) {
        BvhItem* items = items_.data();
        const std::uint32_t count = end - begin;
        const Split leaf{end, {}, {}};
        if (count <= 2) return leaf;

        // Binned surface-area heuristic: up to 16 bins along each axis of the centres' box, filled
        // in one pass over the items; the cheapest plane wins, or a leaf when splitting does
        // not pay (leaves hold at most 8).
        // A node of fewer items than that has as many bins as items (a bin set up costs
        // more than the item it holds).
        const int bins_n = static_cast<int>(std::min<std::uint32_t>(kMaxBins, count));
        auto area = [](const Lanes& lo, const Lanes& hi) {
            const Lanes e = lanes_max(hi - lo, lanes_of(0, 0, 0, 0));
            return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
        };
        struct Bin {
            Lanes lo, hi;
            std::uint32_t n;
        } bins[3][kMaxBins], odd[3][kMaxBins];
        double scale[3];
        for (int axis = 0; axis < 3; ++axis) {
            const double extent = b.chi[axis] - b.clo[axis];
            scale[axis] = extent > 0 ? bins_n / extent : 0.0;
            for (int k = 0; k < bins_n; ++k) bins[axis][k] = odd[axis][k] = {kAllBig, -kAllBig, 0};
        }
        auto bin_of = [&](const Lanes& centre, int axis) {
            return std::min(bins_n - 1, static_cast<int>((centre[axis] - b.clo[axis]) * scale[axis]));
        };
        auto put = [&](Bin (&into)[3][kMaxBins], const BvhItem& it) {
            const Lanes l = lo_of(it), h = hi_of(it), c = l + h;
            for (int axis = 0; axis < 3; ++axis) {
                Bin& bin = into[axis][bin_of(c, axis)];
                bin.lo = lanes_min(bin.lo, l);
                bin.hi = lanes_max(bin.hi, h);
                ++bin.n;
            }
        };
        // Neighbouring items mostly fall in the same bins: the odd ones go to bins of their
        // own, so that an item need not wait for its neighbour's update (min, max and
        // counts merge exactly).
        std::uint32_t j = begin;
        for (; j + 1 < end; j += 2) {
            put(bins, items[j]);
            put(odd, items[j + 1]);
        }
        if (j < end) put(bins, items[j]);
        for (int axis = 0; axis < 3; ++axis)
            for (int k = 0; k < bins_n; ++k) {
                Bin& bin = bins[axis][k];
                bin.lo = lanes_min(bin.lo, odd[axis][k].lo);
                bin.hi = lanes_max(bin.hi, odd[axis][k].hi);
                bin.n += odd[axis][k].n;
            }
        double best_cost = std::numeric_limits<double>::infinity();
        int best_axis = -1, best_split = 0;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(scale[axis] > 0)) continue;
            double right_area[kMaxBins];
            std::uint32_t right_n[kMaxBins];
            Lanes rlo = kAllBig, rhi = -kAllBig;
            std::uint32_t rn = 0;
            for (int k = bins_n - 1; k > 0; --k) {
                rlo = lanes_min(rlo, bins[axis][k].lo);
                rhi = lanes_max(rhi, bins[axis][k].hi);
                rn += bins[axis][k].n;
                right_area[k] = rn ? area(rlo, rhi) : 0;
                right_n[k] = rn;
            }
            Lanes llo = kAllBig, lhi = -kAllBig;
            std::uint32_t ln = 0;
            for (int k = 0; k < bins_n - 1; ++k) {
                llo = lanes_min(llo, bins[axis][k].lo);
                lhi = lanes_max(lhi, bins[axis][k].hi);
                ln += bins[axis][k].n;
                if (ln == 0 || right_n[k + 1] == 0) continue;
                const double cost = ln * area(llo, lhi) + right_n[k + 1] * right_area[k + 1];
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = axis;
                    best_split = k + 1;
                }
            }
        }
        // A leaf costs about one polygon test per item; a split one box test more. Past
        // depth 48 (or when the centres coincide) split at the middle instead, which keeps
        // the depth, and so the traversal stack, bounded.
        const double leaf_cost = count * area(b.lo, b.hi);
        if (count <= 8 && (best_axis < 0 || best_cost + 0.5 * area(b.lo, b.hi) >= leaf_cost)) return leaf;
        Split s{begin + count / 2, {}, {}};
        const int axis = best_axis < 0 ? 0 : best_axis;
        if (best_axis >= 0 && depth < 48) {
            // The sides' bounds are gathered as the range is partitioned: std::partition
            // applies its predicate exactly once to each item ([alg.partitions]).
            s.mid = static_cast<std::uint32_t>(std::partition(items + begin, items + end, [&](const BvhItem& it) {
                                                   const bool left = bin_of(centre_of(it), axis) < best_split;
                                                   (left ? s.left : s.right).add(it);
                                                   return left;
                                               }) -
                                               items);
            return s;
        }
        if (best_axis >= 0) {
            std::nth_element(items + begin, items + s.mid, items + end, [&](const BvhItem& p, const BvhItem& q) {
                const double cp = centre_of(p)[axis], cq = centre_of(q)[axis];
                return cp != cq ? cp < cq : p.index < q.index;
            });
        }
        s.left = Bounds::of(items + begin, items + s.mid);
        s.right = Bounds::of(items + s.mid, items + end);
        return s;
    }

private:
    BigArray<BinaryNode>& nodes_;
    BigArray<BvhItem>& items_;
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

/// Builds the forest on `threads`. The splits depend on the ranges alone, so the tree is the
/// same, node for node, at any thread count.
class ParallelBuild {
public:
    ParallelBuild(BigArray<BvhItem>& items, BigArray<std::uint32_t>& order, int threads)
        : items_(items), order_(order), threads_(threads) {}

    /// Returns the root; `order` then holds the items in leaf order.
    Forest::Ref run(Forest& f) {
        // Subtrees enough for each thread to take four, none under kGrain items.
        int levels = 0;
        while (threads_ > 1 && (1 << levels) < 4 * threads_) ++levels;
        f.pieces.emplace_back();
        BigArray<BinaryNode> unused;
        Builder splitter(unused, items_);
        const Bounds all = Bounds::of(items_.data(), items_.data() + items_.size());
        const Forest::Ref root = plan(f, splitter, 0, static_cast<std::uint32_t>(items_.size()), 0, levels, all);
        parallel_for(static_cast<int>(tasks_.size()), threads_, [&](int t, int) {
            const Task& k = tasks_[t];
            BigArray<BinaryNode>& nodes = f.pieces[k.piece];
            nodes.reserve(2 * (k.end - k.begin));  // a binary tree of n leaves has 2n - 1 nodes
            Builder(nodes, items_).node(k.begin, k.end, k.depth, k.bounds);
            for (std::uint32_t i = k.begin; i < k.end; ++i) order_[i] = index_of(items_[i]);
        });
        return root;
    }

private:
    static constexpr std::uint32_t kGrain = 1u << 14;
    struct Task {
        std::uint32_t begin, end;
        int depth;
        std::size_t piece;
        Bounds bounds;
    };

    Forest::Ref plan(Forest& f, Builder& b, std::uint32_t begin, std::uint32_t end, int depth, int levels,
                     const Bounds& bounds) {
        if (depth >= levels || end - begin < kGrain) {
            tasks_.push_back({begin, end, depth, f.pieces.size(), bounds});
            f.pieces.emplace_back();
            return Forest::ref(f.pieces.size() - 1, 0);
        }
        const Builder::Split s = b.split(begin, end, depth, bounds);
        const std::uint32_t index = static_cast<std::uint32_t>(f.pieces[0].size());
        f.pieces[0].push_back({to_dvec3(bounds.lo), to_dvec3(bounds.hi), begin,
                               static_cast<std::uint16_t>(s.mid == end ? end - begin : 0)});
        f.top_children.emplace_back();
        if (s.mid == end) {  // a leaf (of at most 8)
            for (std::uint32_t i = begin; i < end; ++i) order_[i] = index_of(items_[i]);
            return index;
        }
        const Forest::Ref left = plan(f, b, begin, s.mid, depth + 1, levels, s.left);
        const Forest::Ref right = plan(f, b, s.mid, end, depth + 1, levels, s.right);
        f.top_children[index] = {left, right};
        return index;
    }

    BigArray<BvhItem>& items_;
    BigArray<std::uint32_t>& order_;
    int threads_;
    std::vector<Task> tasks_;
};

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

Bvh build_bvh(BigArray<BvhItem> items, int threads, BvhBoxes boxes) {
    Bvh out;
    if (items.empty()) return out;
    out.order.resize(items.size());  // each written once the build has placed its item
    Forest forest;
    const Forest::Ref root = ParallelBuild(items, out.order, threads).run(forest);
    BigArray<BvhItem>().swap(items);  // freed before the nodes are collapsed: the peak is lower
    out.lo = forest.at(root).lo;
    out.hi = forest.at(root).hi;
    out.bound = std::max(numerics::max_abs(out.lo), numerics::max_abs(out.hi));
    std::size_t binary = 0;
    for (const BigArray<BinaryNode>& p : forest.pieces) binary += p.size();
    const bool floats = boxes == BvhBoxes::Float || (boxes == BvhBoxes::Auto && bvh_detail::float_boxes_fit(out.lo, out.hi));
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
