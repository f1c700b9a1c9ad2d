/// InstanceTracer's two levels, built: each stored object's hierarchy and its candidates in
/// leaf order, then each placed copy's inverse, box padding and world box, and the
/// hierarchy over the copies. instances.cpp walks them.
#include "sr/raca/instances.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "sr/util/numerics.h"
#include "sr/util/parallel.h"

namespace sr::raca {

namespace {

/// The largest row sum of |a_ij| over the linear part of `m`: a bound on how much it
/// stretches a vector, componentwise.
double linear_norm(const glm::dmat4& m) {
    double worst = 0;
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(m[0][r]) + std::abs(m[1][r]) + std::abs(m[2][r]));
    return worst;
}

double translation_norm(const glm::dmat4& m) { return numerics::max_abs(glm::dvec3(m[3])); }

double box_norm(const Box& b) { return std::max(numerics::max_abs(b.lo), numerics::max_abs(b.hi)); }

/// The inverse of the affine map `m`, computed on its linear part scaled by a power of two
/// (exactly), so that a copy scaled by 1e120 has no determinant overflow; false where the
/// map is singular (nested scales small enough to underflow flatten the copy).
bool affine_inverse(const glm::dmat4& m, glm::dmat4& out) {
    double big = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) big = std::max(big, std::abs(m[c][r]));
    if (!(big > 0) || !std::isfinite(big)) return false;
    const int e = std::ilogb(big);
    glm::dmat3 l;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) l[c][r] = std::ldexp(m[c][r], -e);
    const double det = glm::determinant(l);
    if (!(std::abs(det) > numerics::kSingularDeterminant) || !std::isfinite(det)) return false;
    glm::dmat3 li = glm::inverse(l);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) li[c][r] = std::ldexp(li[c][r], -e);
    out = glm::dmat4(li);
    out[3] = glm::dvec4(-(li * glm::dvec3(m[3])), 1.0);
    return true;
}

}  // namespace

InstanceTracer::InstanceTracer(const PlacedScene& scene, int threads) : scene_(scene) {
    // One hierarchy per stored object, over its own polygons' boxes in its own coordinates.
    // A polygon of fewer than 3 corners has no area anywhere; whether a placed one has is
    // decided by the exact test, in world space.
    const std::vector<StoredObject>& objects = scene.objects();
    for (const StoredObject& o : objects)  // a candidate's kRun and kBentRun are no vertex's number
        if (o.positions.size() >= Candidate::kBentRun) throw std::length_error("raca: an object of 2^32 - 2 vertices or more");
    objects_.resize(objects.size());
    candidates_.resize(objects.size());
    auto build = [&](std::size_t oi, int build_threads) {
        const StoredObject& o = objects[oi];
        auto keep = [&](std::uint32_t k) { return o.starts[k + 1] - o.starts[k] >= 3; };
        auto box_of = [&](std::uint32_t k, glm::dvec3& lo, glm::dvec3& hi) {
            lo = hi = o.positions[o.corners[o.starts[k]]];
            for (std::uint32_t c = o.starts[k] + 1; c < o.starts[k + 1]; ++c) {
                lo = glm::min(lo, o.positions[o.corners[c]]);
                hi = glm::max(hi, o.positions[o.corners[c]]);
            }
        };
        Bvh& bvh = objects_[oi];
        bvh = build_bvh(bvh_items(o.polygon_count(), build_threads, keep, box_of), build_threads);
        // The candidates in leaf order; the walks then visit them by place.
        BigArray<Candidate>& list = candidates_[oi];
        list.resize(bvh.order.size());
        const BigArray<std::uint32_t> order = bvh.take_order(list.data(), sizeof(Candidate));
        parallel_chunks(order.size(), kBuildChunk, build_threads, [&](std::size_t b, std::size_t e, int, int) {
            for (std::size_t i = b; i < e; ++i) {
                const std::uint32_t k = order[i], first = o.starts[k], n = o.starts[k + 1] - first;
                Candidate& c = list[i];
                c.local = k;
                if (n == 3) {
                    c.vertex[0] = o.corners[first], c.vertex[1] = o.corners[first + 1], c.vertex[2] = o.corners[first + 2];
                    continue;
                }
                c.vertex[0] = bent(o, k) ? Candidate::kBentRun : Candidate::kRun;  // as flatten decides
                c.vertex[1] = first;
                c.vertex[2] = n;
            }
        });
    };
    // A large object is built on every thread, one after another; the others at once, one
    // object a thread.
    constexpr std::uint32_t kLarge = 1u << 16;
    std::vector<std::uint32_t> small;
    for (std::uint32_t oi = 0; oi < objects.size(); ++oi) {
        if (objects[oi].polygon_count() >= kLarge) build(oi, threads);
        else small.push_back(oi);
    }
    parallel_for(static_cast<int>(small.size()), threads, [&](int k, int) { build(small[k], 1); });
    // The copies, by their objects' boxes placed. Rounding moves a placed corner by at most
    // a few ulps of |matrix| · |corner|: the world box and the object-space ray allow for it
    // (8 ulps against the 4 a 4-term product can lose), so no hit is ever culled.
    constexpr double kUlps = numerics::kInstanceUlps * numerics::kEpsilon;
    const std::vector<Placement>& placements = scene.placements();
    BigArray<BvhItem> tops;
    for (std::uint32_t pi = 0; pi < placements.size(); ++pi) {
        const Placement& pl = placements[pi];
        const Bvh& bvh = objects_[pl.object];
        if (bvh.empty()) continue;
        const Box local{bvh.lo, bvh.hi};
        Box world = place_box(pl.matrix, local);
        const double placing = linear_norm(pl.matrix) * box_norm(local) + translation_norm(pl.matrix);
        world.lo -= kUlps * placing;
        world.hi += kUlps * placing;
        Instance in;
        // A singular map (scales that underflow) flattens a copy: it has no inverse (and its
        // polygons may still show).
        in.inverse = glm::dmat4(0.0);
        in.invertible = affine_inverse(pl.matrix, in.inverse);
        in.placement = pi;
        // The object-space ray o' + t d' = inverse · (o + t d) is off by at most a few ulps of
        // |inverse| · (|o| + |o + t d|) + |its translation|, and the hit point, within the
        // world box, by |o + t d| <= |o| + |box|; the placed corners, taken back, are off
        // by |inverse| · placing.
        const double inv = linear_norm(in.inverse);
        in.pad_fixed = kUlps * (inv * box_norm(world) + translation_norm(in.inverse) + inv * placing);
        in.pad_per_origin = kUlps * 2 * inv;
        in.invertible = in.invertible && std::isfinite(in.pad_fixed) && std::isfinite(in.pad_per_origin);
        in.as_stored = pl.matrix == glm::dmat4(1.0) && !pl.mirrored;  // see Instance::as_stored
        tops.emplace_back(world.lo, world.hi, static_cast<std::uint32_t>(instances_.size()));
        instances_.push_back(in);
    }
    // One copy a leaf: entering a copy (its inverse, its rays set up) costs far more than
    // testing its box.
    top_ = build_bvh(std::move(tops), threads, BvhBoxes::Auto, 1);
}

}  // namespace sr::raca
