#pragma once
/// raca's box test in single precision: a ray against the eight float boxes of a WideNode
/// at once, conservative (it never culls a box the ray enters, nor one the double test
/// would have kept), so that the exact polygon test still decides every hit.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include <immintrin.h>

#include "sr/raca/bvh_types.h"

namespace sr::raca::bvh_detail {

using Floats8 = float __attribute__((vector_size(32)));
using Mask8 = std::int32_t __attribute__((vector_size(32)));

/// The nearest float at or above (below) x, |x| within float range: for the boxes.
inline float float_up(double x) {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) < x) {  // the next float up (f is not +inf here)
        std::uint32_t b;
        std::memcpy(&b, &f, sizeof b);
        b = f > 0 ? b + 1 : f < 0 ? b - 1 : 1;  // 1: the least subnormal
        std::memcpy(&f, &b, sizeof b);
    }
    return f;
}
inline float float_down(double x) { return -float_up(-x); }

/// Whether float boxes keep their meaning for a scene of box [lo, hi]: its coordinates are
/// well inside float range, and its extent is not lost in their rounding (at least 2^12
/// float steps across it where its coordinates are largest).
bool float_boxes_fit(const glm::dvec3& lo, const glm::dvec3& hi);

/// Why no box the ray enters is culled (u = 2^-24, the float unit roundoff):
/// - The boxes are rounded outward, and the origin is moved per slab to the side that keeps
///   its distance to each face safe: to o + pad + m or above for the face through which the
///   ray enters when going up (its exit when going down), to o - pad - m or below for the
///   other face, m = (|o| + pad) 2^-22 + 2^-140 being more than the rounding of those sums
///   to doubles and then to floats (at most (|o| + pad + m) u + 2^-150). That also widens
///   every box by the pad. With exact arithmetic from there on, the float slab interval
///   would contain the exact one.
/// - What rounds after that: face - origin (relative u; exact when subnormal), 1/d to double
///   and then to float (u + 2^-53), the product (u, or 2^-150 absolute on underflow). So an
///   entry t_n' <= t_n (1 + g) + e and an exit t_f' >= t_f (1 - g) - e for t >= 0, with
///   g = 3.01 u, e = 2^-149 (signs are kept: a negative t stays <= 0). max and min are
///   exact; tmax in float is >= tmax (1 - u).
/// - If the ray enters, t0 <= t1 exactly, so t0' <= t0 (1 + g) + e and the rounded t1' W
///   >= t1 (1 - g)(1 - u)^2 W - 2e: with W = 1 + 16u the test t0' <= t1' W + tau (tau =
///   2^-126, far above the e's) cannot fail. The margin, 16u against 3u, also covers the
///   4 double ulps of the double test's widening: every box it keeps is kept here.
/// - A waiting child is dropped only when t0' > tmax W + tau, in doubles: again never one
///   the ray enters before tmax.
/// - Range: set() takes only rays whose |face - origin| |1/d| stays below 2^120 and whose
///   1/d are normal floats (boxes within 2^100, by float_boxes_fit); for the others the walk
///   goes on in doubles (WideDoubleBoxes).
constexpr float kFloatWiden = 1 + 0x1p-20f;
constexpr double kFloatWidenDouble = 1 + 0x1p-20;
constexpr float kFloatTiny = 0x1p-126f;

/// tmax as the float box tests compare with it: rounded to float, or +inf beyond floats.
inline float tmax_float(double tmax) {
    return tmax < std::numeric_limits<float>::max() ? static_cast<float>(tmax) : std::numeric_limits<float>::infinity();
}

/// The ray, rounded as above for one walk with one pad.
struct FloatRay {
    float near_origin[3], far_origin[3];  ///< the origins against the entry and exit faces
    float inv[3];
    bool flat[3], negative[3];
    bool any_flat;  ///< some axis flat: the walk then takes the test that checks each axis
    /// Per axis, the byte offsets in a WideNode of the faces' lanes the ray enters and
    /// leaves through (lo[a] or hi[a]): chosen once per walk, not per node.
    std::uint32_t near_face[3], far_face[3];

    /// False where floats cannot hold the ray against boxes within `bound` (max |coordinate|).
    bool set(const SlabRay& r, double pad, double bound) {
        for (int a = 0; a < 3; ++a) {
            const double reach = std::abs(r.origin[a]) + pad, inv_abs = std::abs(r.inv[a]);
            if (!(reach <= 0x1p100)) return false;
            if (!r.flat[a] && !(inv_abs >= 0x1p-100 && inv_abs <= 0x1p100 && (bound + reach) * inv_abs <= 0x1p120))
                return false;
        }
        for (int a = 0; a < 3; ++a) {
            const double o = r.origin[a], side = pad + ((std::abs(o) + pad) * 0x1p-22 + 0x1p-140);  // pad + m
            const float up = static_cast<float>(o + side), down = static_cast<float>(o - side);
            flat[a] = r.flat[a];
            negative[a] = r.negative[a];
            near_origin[a] = negative[a] ? down : up;  // entering through hi going down, lo going up
            far_origin[a] = negative[a] ? up : down;
            inv[a] = static_cast<float>(r.inv[a]);
            const std::uint32_t lo = offsetof(WideNode, lo) + a * sizeof(WideNode::lo[0]),
                                hi = offsetof(WideNode, hi) + a * sizeof(WideNode::hi[0]);
            near_face[a] = negative[a] ? hi : lo;
            far_face[a] = negative[a] ? lo : hi;
        }
        any_flat = flat[0] || flat[1] || flat[2];
        return true;
    }
};

/// The lanes' sign bits as an 8-bit mask: one instruction with AVX2, two without. Not
/// always_inline (GCC refuses that across targets), but small: it inlines into the walk
/// compiled for its instruction set.
struct Avx2 {
    [[gnu::target("avx2")]] static unsigned bits(const Mask8& m) {
        __m256 v;
        std::memcpy(&v, &m, sizeof v);
        return static_cast<unsigned>(_mm256_movemask_ps(v));
    }
};
struct Sse2 {
    static unsigned bits(const Mask8& m) {
        __m128 lo, hi;
        std::memcpy(&lo, &m, sizeof lo);
        std::memcpy(&hi, reinterpret_cast<const char*>(&m) + sizeof lo, sizeof hi);
        return static_cast<unsigned>(_mm_movemask_ps(lo) | _mm_movemask_ps(hi) << 4);
    }
};

/// The box test walk() takes (see DoubleBoxes) on WideNodes, in floats. kAnyFlat false:
/// only for a ray with no flat axis, each face loaded from where FloatRay says, with no
/// branch or select per axis (the same arithmetic on the same operands).
template <class Isa, bool kAnyFlat = true>
struct FloatBoxes {
    using Node = WideNode;
    using Dist = float;
    static constexpr unsigned kWidth = 8;
    const FloatRay& r;

    [[gnu::always_inline]] unsigned enter(const WideNode& n, double tmax, float (&t)[8]) const {
        const float tmax_f = tmax_float(tmax);
        Floats8 t0 = Floats8{} + 0.0f, t1 = Floats8{} + tmax_f;
        Mask8 inside = Mask8{} - 1;
        const char* node = reinterpret_cast<const char*>(&n);
        for (int a = 0; a < 3; ++a) {
            if (kAnyFlat && r.flat[a]) {  // parallel to the slabs: inside them (widened by the pad) or a miss
                Floats8 lo, hi;           // loaded by memcpy: no vector crosses a call
                std::memcpy(&lo, n.lo[a], sizeof lo);
                std::memcpy(&hi, n.hi[a], sizeof hi);
                inside &= (lo <= r.near_origin[a]) & (hi >= r.far_origin[a]);
                continue;
            }
            Floats8 near, far;  // hi and lo going down, lo and hi going up
            std::memcpy(&near, node + r.near_face[a], sizeof near);
            std::memcpy(&far, node + r.far_face[a], sizeof far);
            const Floats8 tn = (near - r.near_origin[a]) * r.inv[a];
            const Floats8 tf = (far - r.far_origin[a]) * r.inv[a];
            t0 = tn > t0 ? tn : t0;
            t1 = tf < t1 ? tf : t1;
        }
        inside &= t0 <= t1 * kFloatWiden + kFloatTiny;
        std::memcpy(t, &t0, sizeof t);
        return Isa::bits(inside) & ((1u << n.children) - 1);
    }
    static bool beyond(float t, double tmax) {
        return static_cast<double>(t) > tmax * kFloatWidenDouble + static_cast<double>(kFloatTiny);
    }
};

}  // namespace sr::raca::bvh_detail
