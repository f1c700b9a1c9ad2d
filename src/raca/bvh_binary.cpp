#include "bvh_binary.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "bvh_bins.h"
#include "sr/util/parallel.h"

namespace sr::raca::bvh_detail {

namespace {

/// The ranges of the top levels are gone through in chunks of this many items on every
/// thread (the same chunks at any thread count), their parts merged in chunk order.
constexpr std::uint32_t kParallelBins = 1u << 17, kBinChunk = static_cast<std::uint32_t>(kBuildChunk);

/// Builds a binary tree top-down over the items' boxes (binned SAH, see split()). Several
/// builders may work at once on disjoint ranges of one item array, each into its own nodes.
template <class Item>
class Builder {
public:
    using I = ItemLanes<Item>;
    using L = typename I::L;
    /// What split() decides for a range: where it is split (`end`: a leaf), and the bounds
    /// of the two sides.
    struct Split {
        std::uint32_t mid;
        Bounds<Item> left, right;
    };

    /// `threads`: those a split of a range of kParallelBins items or more bins on;
    /// `leaf_items`: the most items a leaf holds (1 to 8).
    Builder(BigArray<BinaryNode>& nodes, BigArray<Item>& items, std::uint32_t leaf_items, int threads = 1)
        : nodes_(nodes), items_(items), leaf_items_(leaf_items), threads_(threads) {}

    /// The subtree over items[begin, end), of bounds `b`, into the nodes, in preorder;
    /// returns its root.
    std::uint32_t node(std::uint32_t begin, std::uint32_t end, int depth, const Bounds<Item>& b) {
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
    Split split(std::uint32_t begin, std::uint32_t end, int depth, const Bounds<Item>& b) {
        Item* items = items_.data();
        const std::uint32_t count = end - begin;
        const Split leaf{end, {}, {}};
        if (count <= std::min(2u, leaf_items_)) return leaf;

        // Binned surface-area heuristic: up to 16 bins along each axis of the centres' box, filled
        // in one pass over the items; the cheapest plane wins, or a leaf when splitting does
        // not pay (leaves hold at most leaf_items_).
        // A node of fewer items than that has as many bins as items (a bin set up costs
        // more than the item it holds).
        const int bins_n = static_cast<int>(std::min<std::uint32_t>(kMaxBins, count));
        BinSet<Item> set(bins_n, b);
        if (threads_ > 1 && count >= kParallelBins) {
            // A range of the top levels: binned in chunks on every thread, the chunks'
            // bins merged in order (the same bins as one pass gives).
            std::vector<BinSet<Item>> part((count + kBinChunk - 1) / kBinChunk, set);
            parallel_chunks(count, kBinChunk, threads_, [&](std::size_t c0, std::size_t c1, int c, int) {
                part[c].put(items + begin + c0, items + begin + c1);
            });
            for (const BinSet<Item>& p : part) set.merge(p);
        } else {
            set.put(items + begin, items + end);
        }
        const auto& bins = set.bins;
        double best_cost = std::numeric_limits<double>::infinity();
        int best_axis = -1, best_split = 0;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(set.scale[axis] > 0)) continue;
            double right_area[kMaxBins];
            std::uint32_t right_n[kMaxBins];
            Bin<L> right = Bin<L>::empty();
            for (int k = bins_n - 1; k > 0; --k) {
                right.merge(bins[axis][k]);
                right_area[k] = right.n ? area(right.lo, right.hi) : 0;
                right_n[k] = right.n;
            }
            Bin<L> left = Bin<L>::empty();
            for (int k = 0; k < bins_n - 1; ++k) {
                left.merge(bins[axis][k]);
                if (left.n == 0 || right_n[k + 1] == 0) continue;
                const double cost = left.n * area(left.lo, left.hi) + right_n[k + 1] * right_area[k + 1];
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
        if (count <= leaf_items_ && (best_axis < 0 || best_cost + 0.5 * area(b.lo, b.hi) >= leaf_cost)) return leaf;
        Split s{begin + count / 2, {}, {}};
        const int axis = best_axis < 0 ? 0 : best_axis;
        auto centre = [](const Item& it) { return I::lo(it) + I::hi(it); };
        if (best_axis >= 0 && depth < 48) {
            // The sides' bounds are gathered as the range is partitioned: std::partition
            // applies its predicate exactly once to each item ([alg.partitions]).
            s.mid = static_cast<std::uint32_t>(std::partition(items + begin, items + end, [&](const Item& it) {
                                                   const bool left = set.bin_of(centre(it), axis) < best_split;
                                                   (left ? s.left : s.right).add(it);
                                                   return left;
                                               }) -
                                               items);
            return s;
        }
        if (best_axis >= 0) {
            std::nth_element(items + begin, items + s.mid, items + end, [&](const Item& p, const Item& q) {
                const double cp = centre(p)[axis], cq = centre(q)[axis];
                return cp != cq ? cp < cq : I::index(p) < I::index(q);
            });
        }
        s.left = Bounds<Item>::of(items + begin, items + s.mid);
        s.right = Bounds<Item>::of(items + s.mid, items + end);
        return s;
    }

private:
    BigArray<BinaryNode>& nodes_;
    BigArray<Item>& items_;
    std::uint32_t leaf_items_;
    int threads_;
};

/// Builds the forest on `threads`. The splits depend on the ranges alone, so the tree is the
/// same, node for node, at any thread count.
template <class Item>
class ParallelBuild {
public:
    ParallelBuild(BigArray<Item>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items, int threads)
        : items_(items), order_(order), leaf_items_(leaf_items), threads_(threads) {}

    /// Returns the root; `order` then holds the items in leaf order.
    Forest::Ref run(Forest& f) {
        // Subtrees enough for each thread to take four, none under kGrain items.
        int levels = 0;
        while (threads_ > 1 && (1 << levels) < 4 * threads_) ++levels;
        f.pieces.emplace_back();
        BigArray<BinaryNode> unused;
        Builder<Item> splitter(unused, items_, leaf_items_, threads_);
        // The root's bounds, by chunks merged in order (min and max: the same at any count).
        std::vector<Bounds<Item>> part((items_.size() + kBinChunk - 1) / kBinChunk);
        parallel_chunks(items_.size(), kBinChunk, threads_, [&](std::size_t b, std::size_t e, int c, int) {
            part[c] = Bounds<Item>::of(items_.data() + b, items_.data() + e);
        });
        Bounds<Item> all;
        for (const Bounds<Item>& p : part) all.merge(p);
        const Forest::Ref root = plan(f, splitter, 0, static_cast<std::uint32_t>(items_.size()), 0, levels, all);
        parallel_for(static_cast<int>(tasks_.size()), threads_, [&](int t, int) {
            const Task& k = tasks_[t];
            BigArray<BinaryNode>& nodes = f.pieces[k.piece];
            nodes.reserve(2 * (k.end - k.begin));  // a binary tree of n leaves has 2n - 1 nodes
            Builder<Item>(nodes, items_, leaf_items_).node(k.begin, k.end, k.depth, k.bounds);
            for (std::uint32_t i = k.begin; i < k.end; ++i) order_[i] = ItemLanes<Item>::index(items_[i]);
        });
        return root;
    }

private:
    static constexpr std::uint32_t kGrain = 1u << 14;
    struct Task {
        std::uint32_t begin, end;
        int depth;
        std::size_t piece;
        Bounds<Item> bounds;
    };

    Forest::Ref plan(Forest& f, Builder<Item>& b, std::uint32_t begin, std::uint32_t end, int depth, int levels,
                     const Bounds<Item>& bounds) {
        if (depth >= levels || end - begin < kGrain) {
            tasks_.push_back({begin, end, depth, f.pieces.size(), bounds});
            f.pieces.emplace_back();
            return Forest::ref(f.pieces.size() - 1, 0);
        }
        const typename Builder<Item>::Split s = b.split(begin, end, depth, bounds);
        const std::uint32_t index = static_cast<std::uint32_t>(f.pieces[0].size());
        f.pieces[0].push_back({to_dvec3(bounds.lo), to_dvec3(bounds.hi), begin,
                               static_cast<std::uint16_t>(s.mid == end ? end - begin : 0)});
        f.top_children.emplace_back();
        if (s.mid == end) {  // a leaf (of at most leaf_items_)
            for (std::uint32_t i = begin; i < end; ++i) order_[i] = ItemLanes<Item>::index(items_[i]);
            return index;
        }
        const Forest::Ref left = plan(f, b, begin, s.mid, depth + 1, levels, s.left);
        const Forest::Ref right = plan(f, b, s.mid, end, depth + 1, levels, s.right);
        f.top_children[index] = {left, right};
        return index;
    }

    BigArray<Item>& items_;
    BigArray<std::uint32_t>& order_;
    std::uint32_t leaf_items_;
    int threads_;
    std::vector<Task> tasks_;
};

}  // namespace

Forest::Ref build_forest(BigArray<BvhItem>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items,
                         int threads, Forest& f) {
    return ParallelBuild<BvhItem>(items, order, leaf_items, threads).run(f);
}

Forest::Ref build_forest(BigArray<FloatItem>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items,
                         int threads, Forest& f) {
    return ParallelBuild<FloatItem>(items, order, leaf_items, threads).run(f);
}

}  // namespace sr::raca::bvh_detail
