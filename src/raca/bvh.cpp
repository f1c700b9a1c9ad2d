#include "sr/raca/bvh.h"

#include <algorithm>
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

/// Builds a binary tree top-down over the items' boxes (binned SAH, see split()). Several
/// builders may work at once on disjoint ranges of one `order`, each into its own nodes.
class Builder {
public:
    /// What split() decides for a range: its box, and where it is split (`end`: a leaf).
    struct Split {
        glm::dvec3 lo, hi;
        std::uint32_t mid;
    };

    Builder(BigArray<BinaryNode>& nodes, BigArray<std::uint32_t>& order, const BigArray<glm::dvec3>& lo,
            const BigArray<glm::dvec3>& hi, const BigArray<glm::dvec3>& centre)
        : nodes_(nodes), order_(order), lo_(lo), hi_(hi), centre_(centre) {}

    /// The subtree over order[begin, end) into the nodes, in preorder; returns its root.
    std::uint32_t node(std::uint32_t begin, std::uint32_t end, int depth) {
        const Split s = split(begin, end, depth);
        const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back({s.lo, s.hi, begin, static_cast<std::uint16_t>(end - begin)});
        if (s.mid == end) return index;  // a leaf
        node(begin, s.mid, depth + 1);   // the left child follows its parent directly
        const std::uint32_t right = node(s.mid, end, depth + 1);
        nodes_[index].first = right;
        nodes_[index].count = 0;
        return index;
    }

    /// The box of order[begin, end) and where to split it, the range partitioned there.
    Split split(std::uint32_t begin, std::uint32_t end, int depth) {
        std::uint32_t* order = order_.data();
        glm::dvec3 blo(kBig), bhi(-kBig), clo(kBig), chi(-kBig);
        for (std::uint32_t k = begin; k < end; ++k) {
            const std::uint32_t i = order[k];
            blo = glm::min(blo, lo_[i]);
            bhi = glm::max(bhi, hi_[i]);
            clo = glm::min(clo, centre_[i]);
            chi = glm::max(chi, centre_[i]);
        }
        const std::uint32_t count = end - begin;
        const Split leaf{blo, bhi, end};
        if (count <= 2) return leaf;

        // Binned surface-area heuristic: up to 16 bins along each axis of the centres' box, filled
        // in one pass over the items; the cheapest plane wins, or a leaf when splitting does
        // not pay (leaves hold at most 8).
        // A node of fewer items than that has as many bins as items (a bin set up costs
        // more than the item it holds).
        const int bins_n = static_cast<int>(std::min<std::uint32_t>(kMaxBins, count));
        auto area = [](const glm::dvec3& lo, const glm::dvec3& hi) {
            const glm::dvec3 e = glm::max(hi - lo, glm::dvec3(0.0));
            return e.x * e.y + e.y * e.z + e.z * e.x;
        };
        struct Bin {
            glm::dvec3 lo, hi;
            std::uint32_t n;
        } bins[3][kMaxBins];
        double scale[3];
        for (int axis = 0; axis < 3; ++axis) {
            const double extent = chi[axis] - clo[axis];
            scale[axis] = extent > 0 ? bins_n / extent : 0.0;
            for (int b = 0; b < bins_n; ++b) bins[axis][b] = {glm::dvec3(kBig), glm::dvec3(-kBig), 0};
        }
        auto bin_of = [&](std::uint32_t i, int axis) {
            return std::min(bins_n - 1, static_cast<int>((centre_[i][axis] - clo[axis]) * scale[axis]));
        };
        for (std::uint32_t j = begin; j < end; ++j) {
            const std::uint32_t i = order[j];
            for (int axis = 0; axis < 3; ++axis) {
                Bin& b = bins[axis][bin_of(i, axis)];
                b.lo = glm::min(b.lo, lo_[i]);
                b.hi = glm::max(b.hi, hi_[i]);
                ++b.n;
            }
        }
        double best_cost = std::numeric_limits<double>::infinity();
        int best_axis = -1, best_split = 0;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(scale[axis] > 0)) continue;
            double right_area[kMaxBins];
            std::uint32_t right_n[kMaxBins];
            glm::dvec3 rlo(kBig), rhi(-kBig);
            std::uint32_t rn = 0;
            for (int b = bins_n - 1; b > 0; --b) {
                rlo = glm::min(rlo, bins[axis][b].lo);
                rhi = glm::max(rhi, bins[axis][b].hi);
                rn += bins[axis][b].n;
                right_area[b] = rn ? area(rlo, rhi) : 0;
                right_n[b] = rn;
            }
            glm::dvec3 llo(kBig), lhi(-kBig);
            std::uint32_t ln = 0;
            for (int b = 0; b < bins_n - 1; ++b) {
                llo = glm::min(llo, bins[axis][b].lo);
                lhi = glm::max(lhi, bins[axis][b].hi);
                ln += bins[axis][b].n;
                if (ln == 0 || right_n[b + 1] == 0) continue;
                const double cost = ln * area(llo, lhi) + right_n[b + 1] * right_area[b + 1];
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = axis;
                    best_split = b + 1;
                }
            }
        }
        // A leaf costs about one polygon test per item; a split one box test more. Past
        // depth 48 (or when the centres coincide) split at the middle instead, which keeps
        // the depth, and so the traversal stack, bounded.
        const double leaf_cost = count * area(blo, bhi);
        if (count <= 8 && (best_axis < 0 || best_cost + 0.5 * area(blo, bhi) >= leaf_cost)) return leaf;
        std::uint32_t mid = begin + count / 2;
        const int axis = best_axis < 0 ? 0 : best_axis;
        if (best_axis >= 0 && depth < 48) {
            mid = static_cast<std::uint32_t>(
                std::partition(order + begin, order + end, [&](std::uint32_t i) { return bin_of(i, axis) < best_split; }) -
                order);
        } else if (best_axis >= 0) {
            std::nth_element(order + begin, order + mid, order + end, [&](std::uint32_t a, std::uint32_t b) {
                const double ca = centre_[a][axis], cb = centre_[b][axis];
                return ca != cb ? ca < cb : a < b;
            });
        }
        return {blo, bhi, mid};
    }

private:
    BigArray<BinaryNode>& nodes_;
    BigArray<std::uint32_t>& order_;
    const BigArray<glm::dvec3>& lo_;
    const BigArray<glm::dvec3>& hi_;
    const BigArray<glm::dvec3>& centre_;  ///< lo + hi of each item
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
    ParallelBuild(BigArray<std::uint32_t>& order, const BigArray<glm::dvec3>& lo, const BigArray<glm::dvec3>& hi,
                  int threads)
        : order_(order), lo_(lo), hi_(hi), centre_(lo.size()), threads_(threads) {
        for (std::uint32_t i : order) centre_[i] = lo[i] + hi[i];  // twice the centre: no rounding
    }

    /// Returns the root.
    Forest::Ref run(Forest& f) {
        // Subtrees enough for each thread to take four, none under kGrain items.
        int levels = 0;
        while (threads_ > 1 && (1 << levels) < 4 * threads_) ++levels;
        f.pieces.emplace_back();
        BigArray<BinaryNode> unused;
        Builder splitter(unused, order_, lo_, hi_, centre_);
        const Forest::Ref root = plan(f, splitter, 0, static_cast<std::uint32_t>(order_.size()), 0, levels);
        parallel_for(static_cast<int>(tasks_.size()), threads_, [&](int t, int) {
            const Task& k = tasks_[t];
            BigArray<BinaryNode>& nodes = f.pieces[k.piece];
            nodes.reserve(2 * (k.end - k.begin));  // a binary tree of n leaves has 2n - 1 nodes
            Builder(nodes, order_, lo_, hi_, centre_).node(k.begin, k.end, k.depth);
        });
        return root;
    }

private:
    static constexpr std::uint32_t kGrain = 1u << 14;
    struct Task {
        std::uint32_t begin, end;
        int depth;
        std::size_t piece;
    };

    Forest::Ref plan(Forest& f, Builder& b, std::uint32_t begin, std::uint32_t end, int depth, int levels) {
        if (depth >= levels || end - begin < kGrain) {
            tasks_.push_back({begin, end, depth, f.pieces.size()});
            f.pieces.emplace_back();
            return Forest::ref(f.pieces.size() - 1, 0);
        }
        const Builder::Split s = b.split(begin, end, depth);
        const std::uint32_t index = static_cast<std::uint32_t>(f.pieces[0].size());
        f.pieces[0].push_back({s.lo, s.hi, begin, static_cast<std::uint16_t>(s.mid == end ? end - begin : 0)});
        f.top_children.emplace_back();
        if (s.mid == end) return index;  // a leaf (of at most 8)
        const Forest::Ref left = plan(f, b, begin, s.mid, depth + 1, levels);
        const Forest::Ref right = plan(f, b, s.mid, end, depth + 1, levels);
        f.top_children[index] = {left, right};
        return index;
    }

    BigArray<std::uint32_t>& order_;
    const BigArray<glm::dvec3>& lo_;
    const BigArray<glm::dvec3>& hi_;
    BigArray<glm::dvec3> centre_;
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

Bvh build_bvh(BigArray<std::uint32_t> items, const BigArray<glm::dvec3>& lo, const BigArray<glm::dvec3>& hi,
              int threads, BvhBoxes boxes) {
    Bvh out;
    out.order = std::move(items);
    if (out.order.empty()) return out;
    Forest forest;
    const Forest::Ref root = ParallelBuild(out.order, lo, hi, threads).run(forest);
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
