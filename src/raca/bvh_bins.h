#pragma once
// raca's hierarchy build, its arithmetic (bvh_build.cpp): a box corner as SIMD lanes in
// the precision the build works in, an item's lanes for both kinds of item, and the bins
// of the binned surface-area heuristic.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <type_traits>

#include <emmintrin.h>

#include "sr/raca/bvh.h"

namespace sr::raca::bvh_detail {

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
inline L lanes_at(const void* p) {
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
inline glm::dvec3 to_dvec3(const L& v) {
    return {v[0], v[1], v[2]};
}
/// The surface area of the box [lo, hi] (an empty one: 0), in doubles.
template <class L>
inline double area(const L& lo, const L& hi) {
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
            // Centres closer than n·2^-1000 are not binned along this axis (n / extent would
            // overflow): the split falls back to the middle.
            const double extent = b.chi[axis] - b.clo[axis];
            scale[axis] = extent > 0 && extent >= n * 0x1p-1000 ? n / extent : 0.0;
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

}  // namespace sr::raca::bvh_detail
