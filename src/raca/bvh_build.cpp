#include "bvh_build.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

#include "bvh_bins.h"
#include "sr/util/parallel.h"

namespace sr::raca::bvh_detail {

namespace {

/// The ranges of the top levels are gone through in chunks of this many items on every
/// thread (the same chunks at any thread count), their parts merged in chunk order.
constexpr std::uint32_t kParallelBins = 1u << 17, kBinChunk = static_cast<std::uint32_t>(kBuildChunk);

/// Splits ranges of the items in two by their boxes (binned SAH, see split()). Several
/// splitters may work at once on disjoint ranges of one item array.
template <class Item>
class Splitter {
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
    Splitter(BigArray<Item>& items, std::uint32_t leaf_items, int threads)
        : items_(items), leaf_items_(leaf_items), threads_(threads),
          node_cost_(items.size() >= kOutOfCacheItems ? 2.0 : 0.5) {}

    /// Where to split items[begin, end), of bounds `b`, the range partitioned there.
    Split split(std::uint32_t begin, std::uint32_t end, int depth, const Bounds<Item>& b) const {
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
        // A leaf costs about one polygon test per item; a split one box test more (see
        // node_cost_). Past depth 48 (or when the centres coincide) split at the middle
        // instead, which keeps the depth, and so the traversal stack, bounded.
        const double leaf_cost = count * area(b.lo, b.hi);
        if (count <= leaf_items_ && (best_axis < 0 || best_cost + node_cost_ * area(b.lo, b.hi) >= leaf_cost))
            return leaf;
        Split s{begin + count / 2, {}, {}};
        const int axis = best_axis < 0 ? 0 : best_axis;
        auto centre = [](const Item& it) { return I::lo(it) + I::hi(it); };
        if (best_axis >= 0 && depth < 48) {
            auto left_of = [&](const Item& it) { return set.bin_of(centre(it), axis) < best_split; };
            s.mid = count >= kParallelBins ? partition_chunks(begin, end, left_of, s.left, s.right)
                                           : partition(items + begin, items + end, left_of, s.left, s.right);
            return s;
        }
        // The middle by (centre, number): the halves depend on the range's items, not on the
        // order the partitions above left them in.
        std::nth_element(items + begin, items + s.mid, items + end, [&](const Item& p, const Item& q) {
            const double cp = centre(p)[axis], cq = centre(q)[axis];
            return cp != cq ? cp < cq : I::index(p) < I::index(q);
        });
        s.left = Bounds<Item>::of(items + begin, items + s.mid);
        s.right = Bounds<Item>::of(items + s.mid, items + end);
        return s;
    }

private:
    /// std::partition of [first, last) by `left_of`, the sides' bounds gathered into `lb` and
    /// `rb` on the way (it applies its predicate exactly once to each item,
    /// [alg.partitions]); returns the split point's index.
    template <class LeftOf>
    std::uint32_t partition(Item* first, Item* last, LeftOf& left_of, Bounds<Item>& lb, Bounds<Item>& rb) const {
        return static_cast<std::uint32_t>(std::partition(first, last, [&](const Item& it) {
                                              const bool left = left_of(it);
                                              (left ? lb : rb).add(it);
                                              return left;
                                          }) -
                                          items_.data());
    }

    /// The same sides for a range of the top levels, on every thread: each chunk of
    /// kBinChunk items partitioned in place, then the right items before the split point
    /// swapped with the left items after it, the k-th with the k-th. The order within a
    /// side is not std::partition's, but the same at any thread count (it is taken for
    /// every range this long, whatever the threads).
    template <class LeftOf>
    std::uint32_t partition_chunks(std::uint32_t begin, std::uint32_t end, LeftOf& left_of, Bounds<Item>& lb,
                                   Bounds<Item>& rb) const {
        Item* items = items_.data();
        const std::uint32_t count = end - begin;
        struct Part {
            std::uint32_t split;  ///< the chunk's first right item
            Bounds<Item> left, right;
        };
        std::vector<Part> part((count + kBinChunk - 1) / kBinChunk);
        parallel_chunks(count, kBinChunk, threads_, [&](std::size_t c0, std::size_t c1, int c, int) {
            Part& p = part[static_cast<std::size_t>(c)];
            p.split = partition(items + begin + c0, items + begin + c1, left_of, p.left, p.right);
        });
        std::uint32_t mid = begin;
        for (std::size_t c = 0; c < part.size(); ++c) {
            mid += part[c].split - (begin + static_cast<std::uint32_t>(c) * kBinChunk);
            lb.merge(part[c].left);
            rb.merge(part[c].right);
        }
        // The misplaced items as runs in order: the right ones before mid, the left ones from
        // mid on (as many of each).
        struct Runs {
            std::vector<std::uint32_t> from, n, before;  ///< a run's first index, length, items before it
            void add(std::uint32_t a, std::uint32_t b) {
                if (b <= a) return;
                before.push_back(before.empty() ? 0 : before.back() + n.back());
                from.push_back(a);
                n.push_back(b - a);
            }
            std::uint32_t total() const { return before.empty() ? 0 : before.back() + n.back(); }
            std::size_t run_of(std::size_t k) const {
                return static_cast<std::size_t>(std::upper_bound(before.begin(), before.end(), k) - before.begin()) - 1;
            }
        } rights, lefts;
        for (std::size_t c = 0; c < part.size(); ++c) {
            const std::uint32_t c0 = begin + static_cast<std::uint32_t>(c) * kBinChunk;
            const auto c1 = static_cast<std::uint32_t>(std::min<std::uint64_t>(end, std::uint64_t(c0) + kBinChunk));
            const std::uint32_t split = part[c].split;
            rights.add(split, std::min(c1, mid));
            lefts.add(std::max(c0, mid), split);
        }
        parallel_chunks(rights.total(), kBinChunk, threads_, [&](std::size_t k0, std::size_t k1, int, int) {
            std::size_t r = rights.run_of(k0), l = lefts.run_of(k0);
            std::uint32_t ri = static_cast<std::uint32_t>(k0 - rights.before[r]);
            std::uint32_t li = static_cast<std::uint32_t>(k0 - lefts.before[l]);
            for (std::size_t k = k0; k < k1; ++k) {
                if (ri == rights.n[r]) ++r, ri = 0;
                if (li == lefts.n[l]) ++l, li = 0;
                std::swap(items[rights.from[r] + ri++], items[lefts.from[l] + li++]);
            }
        });
        return mid;
    }

    BigArray<Item>& items_;
    std::uint32_t leaf_items_;
    int threads_;
    /// What a box test costs against a polygon test, to the heuristic: half of one where the
    /// nodes stay in the caches; two where they do not (measured: at 2M triangles bigger
    /// leaves make fewer nodes to miss, at 200k they only add polygon tests).
    double node_cost_;
};

/// A child's box into a node: copied into a BvhNode, rounded outward into a WideNode.
inline void set_box(BvhNode& n, int a, std::uint32_t k, double lo, double hi) {
    n.lo[a][k] = lo;
    n.hi[a][k] = hi;
}
inline void set_box(WideNode& n, int a, std::uint32_t k, double lo, double hi) {
    n.lo[a][k] = float_down(lo);
    n.hi[a][k] = float_up(hi);
}

/// Builds nodes of up to kWidth children top-down: a node takes its range's two halves and
/// splits the one of largest box area that is not a leaf, until it holds kWidth children
/// or only leaves (every range is split, leaf or not, as it is made: that decides which
/// are leaves). A child range of fewer than `task_below` items is not built here but handed
/// to `tasks`, its lane's `first` left to be set when the nodes are laid out.
template <class Item, class Node>
class NodeBuilder {
public:
    static constexpr std::uint32_t kWidth = sizeof(Node::first) / sizeof(Node::first[0]);
    using Split = typename Splitter<Item>::Split;
    /// A range of the items, its bounds, binary depth and split.
    struct Range {
        std::uint32_t begin, end;
        int depth;
        Bounds<Item> bounds;
        Split split;
        bool leaf() const { return split.mid == end; }
        /// The surface area of its box, in doubles.
        double area() const {
            const glm::dvec3 e = to_dvec3(bounds.hi) - to_dvec3(bounds.lo);
            return e.x * e.y + e.y * e.z + e.z * e.x;
        }
    };
    /// A range left to a task, and the lane of the node that takes it.
    struct Task {
        Range range;
        std::uint32_t node, lane;
    };

    NodeBuilder(const Splitter<Item>& splitter, BigArray<Node>& out, std::uint32_t task_below = 0,
                std::vector<Task>* tasks = nullptr)
        : splitter_(splitter), out_(out), task_below_(task_below), tasks_(tasks) {}

    Range range(std::uint32_t begin, std::uint32_t end, int depth, const Bounds<Item>& b) const {
        return {begin, end, depth, b, splitter_.split(begin, end, depth, b)};
    }

    /// The node of range `r` (a root that is a leaf: a node of that one leaf) and the
    /// nodes below it, in preorder; returns its index.
    std::uint32_t node(const Range& r) {
        Range kids[kWidth];
        std::uint32_t n = 0;
        if (r.leaf()) {
            kids[n++] = r;
        } else {
            kids[n++] = left(r);
            kids[n++] = right(r);
            while (n < kWidth) {
                int open = -1;
                double widest = -1;
                for (std::uint32_t k = 0; k < n; ++k)
                    if (!kids[k].leaf() && kids[k].area() > widest) {
                        widest = kids[k].area();
                        open = static_cast<int>(k);
                    }
                if (open < 0) break;
                const Range c = kids[open];
                for (std::uint32_t k = n; k > static_cast<std::uint32_t>(open) + 1; --k) kids[k] = kids[k - 1];
                kids[open] = left(c);
                kids[open + 1] = right(c);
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
                set_box(filled, a, k, k < n ? kids[k].bounds.lo[a] : inf, k < n ? kids[k].bounds.hi[a] : -inf);
            }
        for (std::uint32_t k = 0; k < n; ++k) {
            const Range& c = kids[k];
            filled.count[k] = static_cast<std::uint16_t>(c.leaf() ? c.end - c.begin : 0);
            if (c.leaf()) filled.first[k] = c.begin;
            else if (c.end - c.begin < task_below_) tasks_->push_back({c, index, k});
            else filled.first[k] = node(c);
        }
        out_[index] = filled;
        return index;
    }

private:
    Range left(const Range& r) const { return range(r.begin, r.split.mid, r.depth + 1, r.split.left); }
    Range right(const Range& r) const { return range(r.split.mid, r.end, r.depth + 1, r.split.right); }

    const Splitter<Item>& splitter_;
    BigArray<Node>& out_;
    std::uint32_t task_below_;
    std::vector<Task>* tasks_;
};

}  // namespace

/// Builds the nodes on `threads`: the top nodes on this thread (their large ranges binned on
/// every thread), the subtrees below them as tasks at once, each into nodes of its own, then
/// all of them laid out in one array in the preorder one thread would have made. The splits
/// depend on the ranges alone, so the nodes are the same, in the same places, at any
/// thread count.
template <class Item, class Node>
void build_nodes(BigArray<Item>& items, BigArray<std::uint32_t>& order, std::uint32_t leaf_items, int threads,
                 BigArray<Node>& out) {
    using Builder = NodeBuilder<Item, Node>;
    const std::uint32_t n = static_cast<std::uint32_t>(items.size());
    // The root's bounds, by chunks merged in order (min and max: the same at any count).
    std::vector<Bounds<Item>> part((items.size() + kBinChunk - 1) / kBinChunk);
    parallel_chunks(items.size(), kBinChunk, threads, [&](std::size_t b, std::size_t e, int c, int) {
        part[c] = Bounds<Item>::of(items.data() + b, items.data() + e);
    });
    Bounds<Item> all;
    for (const Bounds<Item>& p : part) all.merge(p);
    // Subtrees enough for each thread to take four, none under kGrain items; on one thread
    // (or for few items) the nodes go straight into `out`.
    constexpr std::uint32_t kGrain = 1u << 14;
    const bool split_up = threads > 1 && n >= 2 * kGrain;
    const std::uint32_t task_below = split_up ? std::max(kGrain, n / (4 * static_cast<std::uint32_t>(threads))) : 0;
    const Splitter<Item> top_splitter(items, leaf_items, threads), task_splitter(items, leaf_items, 1);
    std::vector<typename Builder::Task> tasks;
    BigArray<Node> top;
    Builder top_builder(top_splitter, split_up ? top : out, task_below, &tasks);
    top_builder.node(top_builder.range(0, n, 0, all));
    // The tasks, largest first (each into its own nodes, its root at 0).
    std::vector<BigArray<Node>> pieces(tasks.size());
    std::vector<std::uint32_t> by_size(tasks.size());
    std::iota(by_size.begin(), by_size.end(), 0u);
    auto size_of = [&](std::uint32_t t) { return tasks[t].range.end - tasks[t].range.begin; };
    std::stable_sort(by_size.begin(), by_size.end(), [&](std::uint32_t a, std::uint32_t b) { return size_of(a) > size_of(b); });
    parallel_for(static_cast<int>(tasks.size()), threads, [&](int k, int) {
        const std::uint32_t t = by_size[static_cast<std::size_t>(k)];
        pieces[t].reserve(size_of(t) / 2 + 1);
        Builder(task_splitter, pieces[t]).node(tasks[t].range);
    });
    // The leaves cover the items, each in its final place.
    parallel_chunks(items.size(), kBinChunk, threads, [&](std::size_t b, std::size_t e, int, int) {
        for (std::size_t i = b; i < e; ++i) order[i] = ItemLanes<Item>::index(items[i]);
    });
    BigArray<Item>().swap(items);  // freed before the nodes are laid out: the peak is lower
    if (!split_up) return;

    // The layout: each top node's place, and each task's first, in preorder.
    std::vector<std::int64_t> task_at(top.size() * Builder::kWidth, -1);  // (node, lane) -> task
    for (std::uint32_t t = 0; t < tasks.size(); ++t) task_at[tasks[t].node * Builder::kWidth + tasks[t].lane] = t;
    std::vector<std::uint32_t> top_at(top.size()), piece_at(tasks.size());
    std::uint32_t next = 0;
    auto place = [&](auto&& self, std::uint32_t i) -> void {
        top_at[i] = next++;
        const Node& node = top[i];
        for (std::uint32_t k = 0; k < node.children; ++k) {
            if (node.count[k] > 0) continue;
            const std::int64_t t = task_at[i * Builder::kWidth + k];
            if (t < 0) {
                self(self, node.first[k]);
            } else {
                piece_at[t] = next;
                next += static_cast<std::uint32_t>(pieces[t].size());
            }
        }
    };
    place(place, 0);
    out.resize(next);
    for (std::uint32_t i = 0; i < top.size(); ++i) {
        Node node = top[i];
        for (std::uint32_t k = 0; k < node.children; ++k) {
            if (node.count[k] > 0) continue;
            const std::int64_t t = task_at[i * Builder::kWidth + k];
            node.first[k] = t < 0 ? top_at[node.first[k]] : piece_at[t];
        }
        out[top_at[i]] = node;
    }
    parallel_for(static_cast<int>(tasks.size()), threads, [&](int t, int) {
        const std::uint32_t base = piece_at[t];
        Node* to = out.data() + base;
        for (const Node& from : pieces[t]) {
            Node node = from;
            for (std::uint32_t k = 0; k < node.children; ++k)
                if (node.count[k] == 0) node.first[k] += base;
            *to++ = node;
        }
        BigArray<Node>().swap(pieces[t]);
    });
}

template void build_nodes(BigArray<BvhItem>&, BigArray<std::uint32_t>&, std::uint32_t, int, BigArray<BvhNode>&);
template void build_nodes(BigArray<BvhItem>&, BigArray<std::uint32_t>&, std::uint32_t, int, BigArray<WideNode>&);
template void build_nodes(BigArray<FloatItem>&, BigArray<std::uint32_t>&, std::uint32_t, int, BigArray<BvhNode>&);
template void build_nodes(BigArray<FloatItem>&, BigArray<std::uint32_t>&, std::uint32_t, int, BigArray<WideNode>&);

}  // namespace sr::raca::bvh_detail
