#include "bvh_binary.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include <emmintrin.h>

#include "sr/util/parallel.h"

namespace sr::raca::bvh_detail {

namespace {

constexpr std::uint32_t kMaxBins = 16;

/// A box corner as lanes, in the precision the build works in: four doubles in two SSE2
/// registers (x and y, then z and a lane the build ignores, so the code is the same with
/// or without AVX), or four floats in one. min and max are written as glm writes them,
/// (b < a ? b : a), so every box has the bits glm would give it.
struct DoubleLanes {
    using Scalar = double;
    using Two = double __attribute__((vector_size(16)));
    Two xy, zw;
    double operator[](int i) const { return i < 2 ? xy[i] : zw[i - 2]; }
    DoubleLanes operator+(const DoubleLanes& o) const { return {xy + o.xy, zw + o.zw}; }
    DoubleLanes operator-(const DoubleLanes& o) const { return {xy - o.xy, zw - o.zw}; }
    static DoubleLanes all(double v) { return {Two{v, v}, Two{v, v}}; }
    friend DoubleLanes lanes_min(const DoubleLanes& a, const DoubleLanes& b) {
        return {b.xy < a.xy ? b.xy : a.xy, b.zw < a.zw ? b.zw : a.zw};
    }
    friend DoubleLanes lanes_max(const DoubleLanes& a, const DoubleLanes& b) {
        return {a.xy < b.xy ? b.xy : a.xy, a.zw < b.zw ? b.zw : a.zw};
    }
};
struct FloatLanes {
    using Scalar = float;
    using Four = float __attribute__((vector_size(16)));
    Four v;
    float operator[](int i) const { return v[i]; }
    FloatLanes operator+(const FloatLanes& o) const { return {v + o.v}; }
    FloatLanes operator-(const FloatLanes& o) const { return {v - o.v}; }
    static FloatLanes all(float x) { return {Four{x, x, x, x}}; }
    friend FloatLanes lanes_min(const FloatLanes& a, const FloatLanes& b) { return {b.v < a.v ? b.v : a.v}; }
    friend FloatLanes lanes_max(const FloatLanes& a, const FloatLanes& b) { return {a.v < b.v ? b.v : a.v}; }
};

/// An item's box as lanes (the fourth lane of no meaning to the build), twice its centre
/// (the same bits each time it is made) and its number, for the two kinds of item.
/// BvhItem's fourth lanes are its number (a double) and an unused zero; FloatItem's lo
/// holds the number's bits there, cleared on loading (they may read as a subnormal, which
/// some processors add slowly).
static_assert(sizeof(BvhItem) == 64 && offsetof(BvhItem, index) == 24 && offsetof(BvhItem, hi) == 32);
static_assert(sizeof(FloatItem) == 32 && offsetof(FloatItem, index) == 12 && offsetof(FloatItem, hi) == 16);
/// The lanes stored at `p` (a box corner and the field after it).
template <class L>
L lanes_at(const void* p) {
    L l;
    std::memcpy(&l, p, sizeof l);
    return l;
}
template <class Item>
struct ItemLanes;
template <>
struct ItemLanes<BvhItem> {
    using L = DoubleLanes;
    static L lo(const BvhItem& it) { return lanes_at<L>(&it.lo); }
    static L hi(const BvhItem& it) { return lanes_at<L>(&it.hi); }
    static std::uint32_t index(const BvhItem& it) { return static_cast<std::uint32_t>(it.index); }
};
template <>
struct ItemLanes<FloatItem> {
    using L = FloatLanes;
    static L lo(const FloatItem& it) {
        L l = lanes_at<L>(it.lo);
        l.v[3] = 0;
        return l;
    }
    static L hi(const FloatItem& it) { return lanes_at<L>(it.hi); }
    static std::uint32_t index(const FloatItem& it) { return it.index; }
};

template <class L>
glm::dvec3 to_dvec3(const L& v) {
    return {v[0], v[1], v[2]};
}
/// The surface area of the box [lo, hi] (an empty one: 0), in doubles.
template <class L>
double area(const L& lo, const L& hi) {
    const L e = lanes_max(hi - lo, L::all(0));
    const double x = e[0], y = e[1], z = e[2];
    return x * y + y * z + z * x;
}

/// The box of a range of items and the box of their centres.
template <class Item>
struct Bounds {
    using I = ItemLanes<Item>;
    using L = typename I::L;
    static constexpr auto kBig = std::numeric_limits<typename L::Scalar>::max();
    L lo = L::all(kBig), hi = L::all(-kBig), clo = L::all(kBig), chi = L::all(-kBig);
    void add(const Item& it) {
        const L l = I::lo(it), h = I::hi(it);
        lo = lanes_min(lo, l);
        hi = lanes_max(hi, h);
        const L c = l + h;
        clo = lanes_min(clo, c);
        chi = lanes_max(chi, c);
    }
    void merge(const Bounds& o) {
        lo = lanes_min(lo, o.lo);
        hi = lanes_max(hi, o.hi);
        clo = lanes_min(clo, o.clo);
        chi = lanes_max(chi, o.chi);
    }
    static Bounds of(const Item* first, const Item* last) {
        Bounds b;
        for (const Item* it = first; it != last; ++it) b.add(*it);
        return b;
    }
};

/// A bin: the box of the items in it, and their count.
template <class L>
struct Bin {
    static constexpr auto kBig = std::numeric_limits<typename L::Scalar>::max();
    L lo, hi;
    std::uint32_t n;
    static Bin empty() { return {L::all(kBig), L::all(-kBig), 0}; }
    void merge(const Bin& o) {
        lo = lanes_min(lo, o.lo);
        hi = lanes_max(hi, o.hi);
        n += o.n;
    }
};

/// The bins of one range along each axis: `count` bins across the centres' box [clo, chi].
template <class Item>
struct BinSet {
    using I = ItemLanes<Item>;
    using L = typename I::L;
    using Bins = Bin<L>[3][kMaxBins];
    static constexpr bool kFloats = std::is_same_v<L, FloatLanes>;
    Bins bins;
    int count;
    double scale[3];
    alignas(16) float fscale[4] = {0, 0, 0, 0};  ///< scale in floats, for float items
    L clo;

    BinSet(int n, const Bounds<Item>& b) : count(n), clo(b.clo) {
        for (int axis = 0; axis < 3; ++axis) {
            const double extent = b.chi[axis] - b.clo[axis];
            scale[axis] = extent > 0 ? n / extent : 0.0;
            // In floats the offsets are at most the extent, so no product overflows.
            fscale[axis] = static_cast<float>(std::min<double>(scale[axis], std::numeric_limits<float>::max()));
        }
        clear(bins);
    }
    /// The bin along `axis` of an item of twice-centre `centre`: in doubles, or in floats
    /// (then bins_of's arithmetic, lane for lane).
    int bin_of(const L& centre, int axis) const {
        if constexpr (kFloats) {
            const float at = (centre[axis] - clo[axis]) * fscale[axis];
            return std::min(count - 1, static_cast<int>(at));
        } else {
            const double offset = centre[axis] - clo[axis];  // >= 0
            return std::min(count - 1, static_cast<int>(offset * scale[axis]));
        }
    }
    /// The bins along the three axes at once (floats: in one register).
    void bins_of(const L& centre, int (&k)[4]) const {
        if constexpr (kFloats) {
            const __m128 at = _mm_mul_ps(_mm_sub_ps(centre.v, clo.v), _mm_load_ps(fscale));
            const __m128i i = _mm_cvttps_epi32(at), last = _mm_set1_epi32(count - 1);
            const __m128i over = _mm_cmpgt_epi32(i, last);
            _mm_storeu_si128(reinterpret_cast<__m128i*>(k), _mm_or_si128(_mm_and_si128(over, last), _mm_andnot_si128(over, i)));
        } else {
            for (int axis = 0; axis < 3; ++axis) k[axis] = bin_of(centre, axis);
        }
    }
    void merge(const BinSet& o) { merge(o.bins); }
    /// Puts items [first, last): the odd ones into bins of their own, merged at the end —
    /// neighbouring items mostly fall in the same bins, and each would wait on its
    /// neighbour's update (min, max and counts merge exactly).
    void put(const Item* first, const Item* last) {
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
            for (int k = 0; k < count; ++k) b[axis][k] = Bin<L>::empty();
    }
    void merge(const Bins& o) {
        for (int axis = 0; axis < 3; ++axis)
            for (int k = 0; k < count; ++k) bins[axis][k].merge(o[axis][k]);
    }
    void put(const Item& it, Bins& into) const {
        const L l = I::lo(it), h = I::hi(it);
        int k[4];
        bins_of(l + h, k);
        for (int axis = 0; axis < 3; ++axis) {
            Bin<L>& bin = into[axis][k[axis]];
            bin.lo = lanes_min(bin.lo, l);
            bin.hi = lanes_max(bin.hi, h);
            ++bin.n;
        }
    }
};

/// The ranges of the top levels are gone through in chunks of this many items on every
/// thread (the same chunks at any thread count), their parts merged in chunk order.
constexpr std::uint32_t kParallelBins = 1u << 17, kBinChunk = kParallelBins / 8;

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
