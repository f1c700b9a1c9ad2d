#include "sr/raca/bvh.h"

#include <algorithm>
#include <limits>

#include <glm/common.hpp>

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

/// Builds a binary tree top-down over the items' boxes (binned SAH, see node()).
class Builder {
public:
    Builder(BigArray<BinaryNode>& nodes, BigArray<std::uint32_t>& order, const BigArray<glm::dvec3>& lo,
            const BigArray<glm::dvec3>& hi)
        : nodes_(nodes), order_(order), lo_(lo), hi_(hi), centre_(lo.size()) {
        for (std::uint32_t i : order) centre_[i] = lo[i] + hi[i];  // twice the centre: no rounding
    }

    std::uint32_t node(std::uint32_t begin, std::uint32_t end, int depth) {
        BigArray<BinaryNode>& nodes = nodes_;
        std::uint32_t* order = order_.data();
        const std::uint32_t index = static_cast<std::uint32_t>(nodes.size());
        nodes.push_back({});
        glm::dvec3 blo(kBig), bhi(-kBig), clo(kBig), chi(-kBig);
        for (std::uint32_t k = begin; k < end; ++k) {
            const std::uint32_t i = order[k];
            blo = glm::min(blo, lo_[i]);
            bhi = glm::max(bhi, hi_[i]);
            clo = glm::min(clo, centre_[i]);
            chi = glm::max(chi, centre_[i]);
        }
        nodes[index].lo = blo;
        nodes[index].hi = bhi;
        const std::uint32_t count = end - begin;
        auto make_leaf = [&] {
            nodes[index].first = begin;
            nodes[index].count = static_cast<std::uint16_t>(count);
            return index;
        };
        if (count <= 2) return make_leaf();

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
        if (count <= 8 && (best_axis < 0 || best_cost + 0.5 * area(blo, bhi) >= leaf_cost)) return make_leaf();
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
        node(begin, mid, depth + 1);  // the left child follows its parent directly
        const std::uint32_t right = node(mid, end, depth + 1);
        nodes[index].first = right;
        nodes[index].count = 0;
        return index;
    }

private:
    BigArray<BinaryNode>& nodes_;
    BigArray<std::uint32_t>& order_;
    const BigArray<glm::dvec3>& lo_;
    const BigArray<glm::dvec3>& hi_;
    BigArray<glm::dvec3> centre_;  ///< lo + hi of each item (those not items unset)
};

/// Collapses the binary tree into nodes of up to four children: a node takes its binary
/// node's two children and opens the largest inner one among them until it holds four.
class Collapser {
public:
    Collapser(const BigArray<BinaryNode>& binary, BigArray<BvhNode>& out) : binary_(binary), out_(out) {}

    std::uint32_t node(std::uint32_t b) {
        std::uint32_t kids[4];
        std::uint32_t n = 0;
        if (binary_[b].count > 0) {
            kids[n++] = b;  // a root that is a leaf
        } else {
            kids[n++] = b + 1;
            kids[n++] = binary_[b].first;
            while (n < 4) {
                int open = -1;
                double widest = -1;
                for (std::uint32_t k = 0; k < n; ++k)
                    if (binary_[kids[k]].count == 0 && area(kids[k]) > widest) {
                        widest = area(kids[k]);
                        open = static_cast<int>(k);
                    }
                if (open < 0) break;
                const std::uint32_t c = kids[open];
                for (std::uint32_t k = n; k > static_cast<std::uint32_t>(open) + 1; --k) kids[k] = kids[k - 1];
                kids[open] = c + 1;
                kids[open + 1] = binary_[c].first;
                ++n;
            }
        }
        const std::uint32_t index = static_cast<std::uint32_t>(out_.size());
        out_.emplace_back();
        BvhNode filled{};
        filled.children = n;
        for (std::uint32_t k = 0; k < 4; ++k)
            for (int a = 0; a < 3; ++a) {
                filled.lo[a][k] = k < n ? binary_[kids[k]].lo[a] : std::numeric_limits<double>::infinity();
                filled.hi[a][k] = k < n ? binary_[kids[k]].hi[a] : -std::numeric_limits<double>::infinity();
            }
        for (std::uint32_t k = 0; k < n; ++k) {
            const BinaryNode& c = binary_[kids[k]];
            filled.count[k] = c.count;
            filled.first[k] = c.count > 0 ? c.first : node(kids[k]);
        }
        out_[index] = filled;
        return index;
    }

private:
    double area(std::uint32_t b) const {
        const glm::dvec3 e = binary_[b].hi - binary_[b].lo;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }

    const BigArray<BinaryNode>& binary_;
    BigArray<BvhNode>& out_;
};

}  // namespace

Lanes4 native_lanes() {
    static const Lanes4 lanes = __builtin_cpu_supports("avx2") ? Lanes4::Avx2 : Lanes4::Sse2;
    return lanes;
}

Bvh build_bvh(BigArray<std::uint32_t> items, const BigArray<glm::dvec3>& lo, const BigArray<glm::dvec3>& hi) {
    Bvh out;
    out.order = std::move(items);
    if (out.order.empty()) return out;
    BigArray<BinaryNode> binary;
    binary.reserve(2 * out.order.size());  // a binary tree of n leaves has 2n - 1 nodes
    Builder(binary, out.order, lo, hi).node(0, static_cast<std::uint32_t>(out.order.size()), 0);
    out.lo = binary[0].lo;
    out.hi = binary[0].hi;
    out.nodes.reserve(binary.size() / 2 + 1);
    Collapser(binary, out.nodes).node(0);
    return out;
}

}  // namespace sr::raca
