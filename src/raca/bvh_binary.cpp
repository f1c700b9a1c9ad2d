#include "bvh_binary.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

#include "sr/util/parallel.h"

namespace sr::raca::bvh_detail {

namespace {

constexpr double kBig = std::numeric_limits<double>::max();
constexpr std::uint32_t kMaxBins = 16;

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

/// A bin: the box of the items in it, and their count.
struct Bin {
    Lanes lo, hi;
    std::uint32_t n;
    static Bin empty() { return {kAllBig, -kAllBig, 0}; }
    void merge(const Bin& o) {
        lo = lanes_min(lo, o.lo);
        hi = lanes_max(hi, o.hi);
        n += o.n;
    }
};
using Bins = Bin[3][kMaxBins];

/// The bins of one range along each axis: `count` bins across the centres' box [clo, chi].
struct BinSet {
    Bins bins;
    int count;
    double scale[3];
    Lanes clo;

    BinSet(int n, const Bounds& b) : count(n), clo(b.clo) {
        for (int axis = 0; axis < 3; ++axis) {
            const double extent = b.chi[axis] - b.clo[axis];
            scale[axis] = extent > 0 ? n / extent : 0.0;
        }
        clear(bins);
    }
    int bin_of(const Lanes& centre, int axis) const {
        return std::min(count - 1, static_cast<int>((centre[axis] - clo[axis]) * scale[axis]));
    }
    void merge(const BinSet& o) { merge(o.bins); }
    /// Puts items [first, last): the odd ones into bins of their own, merged at the end —
    /// neighbouring items mostly fall in the same bins, and each would wait on its
    /// neighbour's update (min, max and counts merge exactly).
    void put(const BvhItem* first, const BvhItem* last) {
        Bins odd;
        clear(odd);
        for (; first + 1 < last; first += 2) {
            put(first[0], bins);
            put(first[1], odd);
        }
        if (first < last) put(*first, bins);
        merge(odd);
    }

private:
    void clear(Bins& b) const {  // only the bins in use
        for (int axis = 0; axis < 3; ++axis)
            for (int k = 0; k < count; ++k) b[axis][k] = Bin::empty();
    }
    void merge(const Bins& o) {
        for (int axis = 0; axis < 3; ++axis)
            for (int k = 0; k < count; ++k) bins[axis][k].merge(o[axis][k]);
    }
    void put(const BvhItem& it, Bins& into) const {
        const Lanes l = lo_of(it), h = hi_of(it), c = l + h;
        for (int axis = 0; axis < 3; ++axis) {
            Bin& bin = into[axis][bin_of(c, axis)];
            bin.lo = lanes_min(bin.lo, l);
            bin.hi = lanes_max(bin.hi, h);
            ++bin.n;
        }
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

    /// `threads`: those a split of a range of kParallelBins items or more bins on;
    /// `leaf_items`: the most items a leaf holds (1 to 8).
    Builder(BigArray<BinaryNode>& nodes, BigArray<BvhItem>& items, std::uint32_t leaf_items, int threads = 1)
        : nodes_(nodes), items_(items), leaf_items_(leaf_items), threads_(threads) {}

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
        if (count <= std::min(2u, leaf_items_)) return leaf;

        // Binned surface-area heuristic: up to 16 bins along each axis of the centres' box, filled
        // in one pass over the items; the cheapest plane wins, or a leaf when splitting does
        // not pay (leaves hold at most leaf_items_).
        // A node of fewer items than that has as many bins as items (a bin set up costs
        // more than the item it holds).
        const int bins_n = static_cast<int>(std::min<std::uint32_t>(kMaxBins, count));
        auto area = [](const Lanes& lo, const Lanes& hi) {
            const Lanes e = lanes_max(hi - lo, lanes_of(0, 0, 0, 0));
            return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
        };
        BinSet set(bins_n, b);
        if (threads_ > 1 && count >= kParallelBins) {
            // A range of the top levels: binned in chunks on every thread, the chunks'
            // bins merged in order (the same bins as one pass gives).
            const int chunks = static_cast<int>((count + kBinChunk - 1) / kBinChunk);
            std::vector<BinSet> part(static_cast<std::size_t>(chunks), set);
            parallel_for(chunks, threads_, [&](int c, int) {
                const std::uint32_t c0 = begin + static_cast<std::uint32_t>(c) * kBinChunk;
                part[c].put(items + c0, items + std::min(end, c0 + kBinChunk));
            });
            for (const BinSet& p : part) set.merge(p);
        } else {
            set.put(items + begin, items + end);
        }
        const auto& bins = set.bins;
        const double* scale = set.scale;
        auto bin_of = [&](const Lanes& centre, int axis) { return set.bin_of(centre, axis); };
        double best_cost = std::numeric_limits<double>::infinity();
        int best_axis = -1, best_split = 0;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(scale[axis] > 0)) continue;
            double right_area[kMaxBins];
            std::uint32_t right_n[kMaxBins];
            Bin right = Bin::empty();
            for (int k = bins_n - 1; k > 0; --k) {
                right.merge(bins[axis][k]);
                right_area[k] = right.n ? area(right.lo, right.hi) : 0;
                right_n[k] = right.n;
            }
            Bin left = Bin::empty();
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
    static constexpr std::uint32_t kParallelBins = 1u << 17, kBinChunk = kParallelBins / 8;
    BigArray<BinaryNode>& nodes_;
    BigArray<BvhItem>& items_;
    std::uint32_t leaf_items_;
    int threads_;
};

/// Builds the forest on `threads`. The splits depend on the ranges alone, so the tree is the
/// same, node for node, at any thread count.
class ParallelBuild {
public:
    ParallelBuild(BigArray<BvhItem>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items, int threads)
        : items_(items), order_(order), leaf_items_(leaf_items), threads_(threads) {}

    /// Returns the root; `order` then holds the items in leaf order.
    Forest::Ref run(Forest& f) {
        // Subtrees enough for each thread to take four, none under kGrain items.
        int levels = 0;
        while (threads_ > 1 && (1 << levels) < 4 * threads_) ++levels;
        f.pieces.emplace_back();
        BigArray<BinaryNode> unused;
        Builder splitter(unused, items_, leaf_items_, threads_);
        const Bounds all = Bounds::of(items_.data(), items_.data() + items_.size());
        const Forest::Ref root = plan(f, splitter, 0, static_cast<std::uint32_t>(items_.size()), 0, levels, all);
        parallel_for(static_cast<int>(tasks_.size()), threads_, [&](int t, int) {
            const Task& k = tasks_[t];
            BigArray<BinaryNode>& nodes = f.pieces[k.piece];
            nodes.reserve(2 * (k.end - k.begin));  // a binary tree of n leaves has 2n - 1 nodes
            Builder(nodes, items_, leaf_items_).node(k.begin, k.end, k.depth, k.bounds);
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
        if (s.mid == end) {  // a leaf (of at most leaf_items_)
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
    std::uint32_t leaf_items_;
    int threads_;
    std::vector<Task> tasks_;
};

}  // namespace

Forest::Ref build_forest(BigArray<BvhItem>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items,
                         int threads, Forest& f) {
    return ParallelBuild(items, order, leaf_items, threads).run(f);
}

}  // namespace sr::raca::bvh_detail
