#pragma once
/// raca's walk of a hierarchy with a packet of up to eight coherent rays — neighbouring
/// pixel corners of one row, or the shadow rays from them toward one light. A node's eight
/// children are tested for the whole packet at once by interval arithmetic over its rays
/// (a bound on every ray's entry and exit), so a node costs a packet about what it costs
/// one ray; a leaf's box is then tested ray by ray, each ray by FloatBoxes' own arithmetic
/// on the same floats (FloatRay's rounding), so a ray meets the items of exactly the
/// leaves it enters alone. The exact test still decides each hit, ray by ray: a packet's
/// rays find the very hits they find alone.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "sr/raca/bvh.h"

namespace sr::raca {

/// A packet's rays: bit k of a mask is its ray k.
constexpr unsigned kPacketRays = 8;
using PacketMask = unsigned;

/// The rays of a mask (8 bits; no popcnt instruction in the baseline instruction set).
inline unsigned ray_count(PacketMask m) {
    m = m - ((m >> 1) & 0x55);
    m = (m & 0x33) + ((m >> 2) & 0x33);
    return (m + (m >> 4)) & 0x0f;
}

namespace bvh_detail {

/// Vectors of two doubles (SSE2, everywhere) for the packet's set-up and the inside test,
/// of four for the set-up where the processor has AVX2, and their floats.
using Doubles2 = double __attribute__((vector_size(16)));
using Longs2 = std::int64_t __attribute__((vector_size(16)));
using Floats2 = float __attribute__((vector_size(8)));
using Floats4 = float __attribute__((vector_size(16)));
using Doubles4 = double __attribute__((vector_size(32)));
using Longs4 = std::int64_t __attribute__((vector_size(32)));
inline Doubles2 load2(const double* p) {
    Doubles2 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline float* lane(Floats8& v, unsigned k) { return reinterpret_cast<float*>(&v) + k; }
/// The least (greatest) of a Floats8's lanes.
inline float least8(const Floats8& v) {
    Floats4 lo, hi;
    std::memcpy(&lo, &v, sizeof lo);
    std::memcpy(&hi, reinterpret_cast<const char*>(&v) + sizeof lo, sizeof hi);
    const Floats4 m = lo < hi ? lo : hi;
    return std::min(std::min(m[0], m[1]), std::min(m[2], m[3]));
}
inline float most8(const Floats8& v) {
    Floats4 lo, hi;
    std::memcpy(&lo, &v, sizeof lo);
    std::memcpy(&hi, reinterpret_cast<const char*>(&v) + sizeof lo, sizeof hi);
    const Floats4 m = lo > hi ? lo : hi;
    return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}

/// The packet's rays as FloatRays, lane by lane, and their bounds across the lanes. Only
/// rays with no flat axis that all enter slabs through the same faces travel together (a
/// coherent packet): set_packet says whether the rays of a mask are such.
struct FloatPacket {
    Floats8 near_origin[3], far_origin[3], inv[3];
    std::uint32_t near_face[3], far_face[3];
    /// Per axis, for the bounds on every ray's slab entry and exit: the origin that gives
    /// the least entry t (the greatest exit t), and the least and greatest 1/d.
    float lower_origin[3], upper_origin[3], inv_lo[3], inv_hi[3];
    /// The rays start at different points (shadow rays): the packet's bounds are then loose,
    /// and the walk tests each entered child ray by ray as well (measured faster there;
    /// slower for rays from one eye, whose bounds are tight).
    bool spread;

    /// The bounds across the lanes, from the lanes (set_packet fills them).
    void bound() {
        spread = false;
        for (int a = 0; a < 3; ++a) {
            spread = spread || least8(near_origin[a]) != most8(near_origin[a]);
            inv_lo[a] = least8(inv[a]);
            inv_hi[a] = most8(inv[a]);
            // (face - o) / d grows with face - o going up (1/d > 0), shrinks going down.
            const bool up = near_face[a] == offsetof(WideNode, lo) + a * sizeof(WideNode::lo[0]);
            lower_origin[a] = up ? most8(near_origin[a]) : least8(near_origin[a]);
            upper_origin[a] = up ? least8(far_origin[a]) : most8(far_origin[a]);
        }
    }
};

/// The children of `n` that some ray of the packet may enter before `tmax` (the greatest
/// of the rays'), and a bound below every ray's entry t into each (interval arithmetic
/// over the packet's rays). A superset of each ray's own test: every rounded operation is
/// monotonic in each operand, and face - o times 1/d is bilinear, so its extremes over the
/// rays lie at the bounds of o and 1/d.
template <class Isa>
[[gnu::always_inline]] inline unsigned packet_may_enter(const FloatPacket& p, const WideNode& n, float tmax,
                                                        Floats8& t) {
    Floats8 t0 = Floats8{} + 0.0f, t1 = Floats8{} + tmax;
    const char* node = reinterpret_cast<const char*>(&n);
    for (int a = 0; a < 3; ++a) {
        Floats8 near, far;
        std::memcpy(&near, node + p.near_face[a], sizeof near);
        std::memcpy(&far, node + p.far_face[a], sizeof far);
        const Floats8 x = near - p.lower_origin[a], y = far - p.upper_origin[a];
        const Floats8 x0 = x * p.inv_lo[a], x1 = x * p.inv_hi[a], y0 = y * p.inv_lo[a], y1 = y * p.inv_hi[a];
        const Floats8 tn = x0 < x1 ? x0 : x1, tf = y0 > y1 ? y0 : y1;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
    }
    t = t0;
    return Isa::bits(t0 <= t1 * kFloatWiden + kFloatTiny);
}

/// The lanes of the packet that enter child c of `n` before their tmax: FloatBoxes<Isa,
/// false>::enter's arithmetic, ray by ray.
template <class Isa>
[[gnu::always_inline]] inline unsigned packet_enters(const FloatPacket& p, const WideNode& n, unsigned c,
                                                     const Floats8& tmax) {
    Floats8 t0 = Floats8{} + 0.0f, t1 = tmax;
    const char* node = reinterpret_cast<const char*>(&n);
    for (int a = 0; a < 3; ++a) {
        float near, far;
        std::memcpy(&near, node + p.near_face[a] + c * sizeof(float), sizeof near);
        std::memcpy(&far, node + p.far_face[a] + c * sizeof(float), sizeof far);
        const Floats8 tn = (near - p.near_origin[a]) * p.inv[a];
        const Floats8 tf = (far - p.far_origin[a]) * p.inv[a];
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
    }
    return Isa::bits(t0 <= t1 * kFloatWiden + kFloatTiny);
}

/// walk_packet's body (see there), for one instruction set. Inner nodes are tested for the
/// packet as a whole (packet_may_enter); a leaf's box then for each ray (packet_enters), so
/// a ray meets the items of exactly the leaves whose boxes it enters itself (and, for a
/// spread packet, every child box ray by ray: FloatPacket::spread).
template <class Isa, class Visit>
[[gnu::always_inline]] inline void packet_walk(const WideNode* nodes, ItemLookup items,
                                               const FloatPacket& p, const double* tmax, PacketMask alive,
                                               std::uint64_t& boxes, Visit& visit) {
    struct Pending {
        std::uint32_t first, count;  ///< as in walk()
        PacketMask mask;             ///< a leaf: the rays that enter it
        float t;                     ///< at most every ray's entry
    } stack[(8 - 1) * kMaxBinaryDepth + 1];
    Floats8 tmaxf;
    float tmax_all = 0;  // the greatest tmax of the rays in play
    auto limits = [&] {
        tmax_all = 0;
        for (unsigned k = 0; k < kPacketRays; ++k) {
            tmaxf[k] = tmax_float(tmax[k]);
            if (alive >> k & 1) tmax_all = std::max(tmax_all, tmaxf[k]);
        }
    };
    limits();
    int top = 0;
    std::uint32_t first = 0, count = 0;
    PacketMask mask = alive;
    std::uint64_t tested = 0;
    for (;;) {
        if (count > 0) {
            // This leaf, and the leaf that waits next on the stack (if one does), whose
            // records its push asked for: its data is then on its way while this one's
            // items are tested (written-out 1M: primary tracing 5 % faster).
            enter_leaf(visit, first, count);
            if (AsksAhead<Visit> && top > 0 && stack[top - 1].count > 0)
                enter_leaf(visit, stack[top - 1].first, stack[top - 1].count);
            for (std::uint32_t i = first; i < first + count && mask != 0; ++i) {
                const PacketMask left = visit(leaf_item(items, i), mask);
                alive &= ~(mask & ~left);
                mask &= left;
            }
            if (alive == 0) break;
            limits();
        } else {
            const WideNode& n = nodes[first];
            tested += n.children;
            Floats8 t;
            unsigned hits = packet_may_enter<Isa>(p, n, tmax_all, t) & ((1u << n.children) - 1);
            Pending entered[8];
            unsigned found = 0;
            while (hits != 0) {
                const unsigned c = static_cast<unsigned>(__builtin_ctz(hits));
                hits &= hits - 1;
                PacketMask m = alive;
                if (p.spread || n.count[c] > 0) {
                    tested += ray_count(alive);
                    m &= packet_enters<Isa>(p, n, c, tmaxf);
                    if (m == 0) continue;
                }
                prefetch_child(nodes, items, n.first[c], n.count[c]);
                entered[found++] = {n.first[c], n.count[c], m, t[c]};
            }
            if (found > 0) {
                unsigned go = 0;
                // The others wait in order of entry, the nearest on top (ties: the lower
                // child nearer); the nearest is taken at once. Shadow rays too: a near
                // blocker found first ends their walk sooner (measured: fewer box and
                // polygon tests than taking the children as they come).
                for (unsigned k = 1; k < found; ++k)
                    if (entered[k].t < entered[go].t) go = k;
                const int base = top;
                for (unsigned k = 0; k < found; ++k) {
                    if (k == go) continue;
                    int j = top++;
                    while (j > base && stack[j - 1].t < entered[k].t) {
                        stack[j] = stack[j - 1];
                        --j;
                    }
                    stack[j] = entered[k];
                }
                first = entered[go].first;
                count = entered[go].count;
                mask = entered[go].mask;
                continue;
            }
        }
        // The next waiting child still in front of some ray's nearest hit.
        mask = 0;
        while (mask == 0 && top > 0) {
            const Pending& e = stack[--top];
            if (static_cast<double>(e.t) > static_cast<double>(tmax_all) * kFloatWidenDouble + kFloatTiny) continue;
            mask = e.mask & alive;
            first = e.first;
            count = e.count;
        }
        if (mask == 0) break;
    }
    boxes += tested;
}

template <class Visit>
[[gnu::target("avx2")]] void packet_walk_avx2(const WideNode* nodes, ItemLookup items,
                                              const FloatPacket& p, const double* tmax, PacketMask alive,
                                              std::uint64_t& boxes, Visit& visit) {
    packet_walk<Avx2>(nodes, items, p, tmax, alive, boxes, visit);
}

template <class Visit>
void packet_walk_sse2(const WideNode* nodes, ItemLookup items, const FloatPacket& p, const double* tmax,
                      PacketMask alive, std::uint64_t& boxes, Visit& visit) {
    packet_walk<Sse2>(nodes, items, p, tmax, alive, boxes, visit);
}

}  // namespace sr::raca::bvh_detail

/// A packet's rays in one frame (the world's, or a copy's own), component by component.
struct PacketRays {
    double origin[3][kPacketRays], direction[3][kPacketRays];
    void set(unsigned k, const glm::dvec3& o, const glm::dvec3& d) {
        for (int a = 0; a < 3; ++a) {
            origin[a][k] = o[a];
            direction[a][k] = d[a];
        }
    }
    /// The lanes outside `mask` (not empty) made copies of its first.
    void repeat_first(PacketMask mask) {
        const unsigned f = static_cast<unsigned>(__builtin_ctz(mask));
        for (unsigned k = 0; k < kPacketRays; ++k)
            if (!(mask >> k & 1))
                for (int a = 0; a < 3; ++a) {
                    origin[a][k] = origin[a][f];
                    direction[a][k] = direction[a][f];
                }
    }
};

namespace bvh_detail {

/// set_packet's vectors, `D` of doubles (its lanes' masks `L`, their floats `F`): two lanes
/// (SSE2) or four (AVX2), the same operations on every lane either way. The helpers carry
/// no target attribute (so that they inline into either body) and take their vectors by
/// reference: no function built without AVX takes or returns a 32-byte vector by value.
template <class D>
[[gnu::always_inline]] inline void load_lanes(D& v, const double* p) {
    std::memcpy(&v, p, sizeof v);
}
template <class D, class L>
[[gnu::always_inline]] inline void abs_lanes(D& x) {
    L bits;
    std::memcpy(&bits, &x, sizeof bits);
    bits &= L{} + 0x7fffffffffffffff;
    std::memcpy(&x, &bits, sizeof x);
}
template <class L>
[[gnu::always_inline]] inline bool all_lanes(const L& m) {
    std::int64_t r = -1;
    for (unsigned i = 0; i < sizeof(L) / sizeof(std::int64_t); ++i) r &= m[i];
    return r != 0;
}
template <class D>
[[gnu::always_inline]] inline double most_lane(const D& v) {
    double r = v[0];
    for (unsigned i = 1; i < sizeof(D) / sizeof(double); ++i) r = std::max(r, v[i]);
    return r;
}

/// set_packet's body for one vector width (see there).
template <class D, class L, class F>
[[gnu::always_inline]] inline bool set_packet_lanes(const Bvh& bvh, const PacketRays& rays, const double* pads,
                                                    FloatPacket& p) {
    constexpr unsigned kLanes = sizeof(D) / sizeof(double);
    if (bvh.wide.empty()) return false;  // double nodes: no float walk
    // No flat axis, one sign per axis, and origins and directions within the range of the
    // float boxes (see below), before any division or rounding to float: neither then
    // overflows (a flag raised would be a false alarm of the run's exception watch).
    D reach_max = D{} + 0.0;
    L fits = L{} - 1;  // every lane's |o| + pad and |d| in range (NaN fails)
    for (int a = 0; a < 3; ++a) {
        L up = L{} - 1, down = up;  // NaN fails both
        for (unsigned k = 0; k < kPacketRays; k += kLanes) {
            D d, d_abs, o_abs, pad;
            load_lanes(d, &rays.direction[a][k]);
            load_lanes(o_abs, &rays.origin[a][k]);
            load_lanes(pad, &pads[k]);
            d_abs = d;
            abs_lanes<D, L>(d_abs);
            abs_lanes<D, L>(o_abs);
            up &= d > 0.0;
            down &= d < 0.0;
            const D reach = o_abs + pad;
            fits &= (reach <= 0x1p100) & (d_abs >= 0x1p-100) & (d_abs <= 0x1p100);
            reach_max = reach > reach_max ? reach : reach_max;
        }
        if (!all_lanes(up) && !all_lanes(down)) return false;
    }
    if (!all_lanes(fits)) return false;
    D inv_max = D{} + 0.0;
    for (int a = 0; a < 3; ++a) {
        const bool down = rays.direction[a][0] < 0;
        for (unsigned k = 0; k < kPacketRays; k += kLanes) {
            D o, pad, d;
            load_lanes(o, &rays.origin[a][k]);
            load_lanes(pad, &pads[k]);
            load_lanes(d, &rays.direction[a][k]);
            const D inv = 1.0 / d;
            D inv_abs = inv, o_abs = o;
            abs_lanes<D, L>(inv_abs);
            abs_lanes<D, L>(o_abs);
            inv_max = inv_abs > inv_max ? inv_abs : inv_max;
            const D side = pad + ((o_abs + pad) * 0x1p-22 + 0x1p-140);
            const F up = __builtin_convertvector(o + side, F), low = __builtin_convertvector(o - side, F);
            const F inv_f = __builtin_convertvector(inv, F);
            std::memcpy(lane(p.near_origin[a], k), down ? &low : &up, sizeof up);
            std::memcpy(lane(p.far_origin[a], k), down ? &up : &low, sizeof up);
            std::memcpy(lane(p.inv[a], k), &inv_f, sizeof inv_f);
        }
        const std::uint32_t lo = offsetof(WideNode, lo) + a * sizeof(WideNode::lo[0]),
                            hi = offsetof(WideNode, hi) + a * sizeof(WideNode::hi[0]);
        p.near_face[a] = down ? hi : lo;
        p.far_face[a] = down ? lo : hi;
    }
    // 1/|d| is within [2^-100, 2^100] as |d| is (rounding is monotonic, the ends exact).
    if (!((bvh.bound + most_lane(reach_max)) * most_lane(inv_max) <= 0x1p120)) return false;
    p.bound();
    return true;
}

[[gnu::target("avx2")]] inline bool set_packet_avx2(const Bvh& bvh, const PacketRays& rays, const double* pads,
                                                    FloatPacket& p) {
    return set_packet_lanes<Doubles4, Longs4, Floats4>(bvh, rays, pads, p);
}
inline bool set_packet_sse2(const Bvh& bvh, const PacketRays& rays, const double* pads, FloatPacket& p) {
    return set_packet_lanes<Doubles2, Longs2, Floats2>(bvh, rays, pads, p);
}

}  // namespace bvh_detail

/// The packet's rays, each rounded for the float boxes as FloatRay::set rounds a ray alone
/// with pad pads[k] (the same arithmetic, lane by lane), made ready for walk_packet on
/// `bvh`. Every lane must hold a ray (a packet of fewer repeats one). False where they
/// cannot travel together (a flat axis, different signs, floats too narrow for them, double
/// nodes): then each ray goes alone. The range is checked lane by lane, and the reach of the
/// boxes for the packet's extremes, which is at least as strict as checking each ray. Four
/// lanes to a vector with `lanes` Avx2 (only where the processor has AVX2: native_lanes()),
/// else two.
inline bool set_packet(const Bvh& bvh, const PacketRays& rays, const double* pads, bvh_detail::FloatPacket& p,
                       Lanes4 lanes = native_lanes()) {
    return lanes == Lanes4::Avx2 ? bvh_detail::set_packet_avx2(bvh, rays, pads, p)
                                 : bvh_detail::set_packet_sse2(bvh, rays, pads, p);
}

/// walk_bvh for a packet made by set_packet: calls visit(item, lanes) for the items of each
/// leaf that some rays of `alive` enter before their tmax[k] (read again after each leaf: a
/// visit may lower them), with those rays' lanes, nearer leaves first (by the packet's
/// bound on the entry); a visit returns the lanes that still want items (a ray whose answer
/// is found, a blocked shadow ray, drops out). Box tests counted into `boxes`: one a box
/// for the packet's test, one a ray and box for the ray-by-ray test.
template <class Visit>
void walk_packet(const Bvh& bvh, const bvh_detail::FloatPacket& p, const double* tmax, PacketMask alive,
                 std::uint64_t& boxes, Visit&& visit, Lanes4 lanes = native_lanes()) {
    if (lanes == Lanes4::Avx2)
        bvh_detail::packet_walk_avx2(bvh.wide.data(), bvh.lookup(), p, tmax, alive, boxes, visit);
    else
        bvh_detail::packet_walk_sse2(bvh.wide.data(), bvh.lookup(), p, tmax, alive, boxes, visit);
}

}  // namespace sr::raca
