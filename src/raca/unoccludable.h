#pragma once
/// Which (light, placed copy) pairs need no shadow rays: nothing can lie between them.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "sr/geometry/scene.h"
#include "sr/geometry/shading.h"
#include "sr/util/numerics.h"
#include "sr/util/parallel.h"

namespace sr::raca {

/// The convex hull of a light and a ball: where the segment from the light to any point of
/// the ball lies. Its distance to a point is worked out in the plane through the light, the
/// ball's centre and the point: the hull is the ball and the cone from the light tangent to it.
struct Shadowed {
    glm::dvec3 light, axis;  // axis: unit, from the light to the ball's centre
    double d, r, tan_a = 0, x_t = 0, y_t = 0, slack;  // (x_t, y_t): the tangent point
    glm::dvec3 centre;
    Shadowed(const glm::dvec3& l, const Sphere& ball) : light(l), r(ball.radius), centre(ball.center) {
        d = glm::length(centre - light);
        axis = d > 0 ? (centre - light) / d : glm::dvec3(0.0);
        if (d > r) {
            const double l_t = std::sqrt(d * d - r * r);
            x_t = l_t * l_t / d;
            y_t = l_t * r / d;
            tan_a = y_t / x_t;
        }
        slack = numerics::kTie * (d + r);
    }
    double distance(const glm::dvec3& q) const {
        const double to_ball = std::max(0.0, glm::length(q - centre) - r);
        if (!(d > r)) return to_ball;  // the light within the ball: the hull is the ball
        const glm::dvec3 lq = q - light;
        const double x = glm::dot(lq, axis), y = glm::length(lq - x * axis);
        if (x >= 0 && x <= x_t && y <= x * tan_a) return 0;  // inside the cone
        // Else the nearest of the ball and the cone's side, the segment (0,0)-(x_t,y_t).
        // (Coordinates are within 1e150: the squares cannot overflow, as in glm::length;
        // std::hypot's care costs more than the rest of the test.)
        const double t = std::clamp((x * x_t + y * y_t) / (x_t * x_t + y_t * y_t), 0.0, 1.0);
        const double ex = x - t * x_t, ey = y - t * y_t;
        return std::min(to_ball, std::sqrt(ex * ex + ey * ey));
    }
};

/// For each light and each group (placed copy) of `view` whose own polygons are convex:
/// whether any other group could lie between the light and it. A point P on the group's
/// front side, lit from in front of its polygon's plane, sees the light past its own
/// polygons (they are convex); and the segment from P to the light lies inside the convex
/// hull of the light and the group's sphere (Shadowed). If no other group's polygon sphere
/// meets that hull, no shadow ray from that group to that light can be blocked. Groups are
/// walked down the tree (a subtree whose sphere misses the hull is skipped; a group whose
/// sphere meets it has its polygons' spheres tested), with a budget of sphere tests so that
/// it stays cheap. Returns [light · groups + group]: 1 where unoccludable; empty where more
/// than the budget's tests were needed in all. The groups are examined on `threads`
/// threads, each (light, group) pair apart, so the result does not depend on their number.
template <class View>
std::vector<std::uint8_t> find_unoccludable(const View& view, const std::vector<Light>& lights, double radius,
                                            int threads) {
    const std::size_t nn = view.groups(), nl = lights.size();
    if (nl == 0 || nn == 0) return {};
    constexpr std::size_t kChunk = 64;  // groups per item of work
    std::vector<Sphere> own(nn);
    parallel_chunks(nn, kChunk, threads, [&](std::size_t b, std::size_t e, int, int) {
        for (std::size_t k = b; k < e; ++k) own[k] = view.own_sphere(k);
    });
    // Convexity is affine-invariant: examined once per definition, on its first copy.
    std::unordered_map<std::uint32_t, std::size_t> object_slot;
    std::vector<std::size_t> first_copy;
    for (std::size_t k = 0; k < nn; ++k)
        if (own[k].radius != 0 && object_slot.emplace(view.object_of(k), first_copy.size()).second)
            first_copy.push_back(k);
    std::vector<int> object_convex(first_copy.size(), 0);
    parallel_for(static_cast<int>(first_copy.size()), threads, [&](int i, int) {
        object_convex[i] = view.own_polygons_convex(first_copy[i], numerics::kTie * radius);
    });
    constexpr std::uint64_t kBudget = 50'000'000;  // sphere tests in all (some 0.1 s at most)
    std::atomic<std::uint64_t> spent{0};
    std::vector<std::uint8_t> result(nl * nn, 0);
    parallel_chunks(nn, kChunk, threads, [&](std::size_t b, std::size_t e, int, int) {
        std::vector<std::size_t> stack;
        for (std::size_t k = b; k < e; ++k) {
            if (own[k].radius == 0 || !object_convex[object_slot.at(view.object_of(k))]) continue;
            for (std::size_t li = 0; li < nl; ++li) {
                const Shadowed hull(lights[li].position, own[k]);
                auto meets = [&](const Sphere& q) {
                    return hull.distance(q.center) <= q.radius * (1 + numerics::kTie) + hull.slack;
                };
                // This pair's tests, added to the total as it goes; past the budget the whole
                // result is dropped, so the pair may stop.
                std::uint64_t tests = 0;
                auto within_budget = [&] {
                    if (++tests % 4096 == 0) spent.fetch_add(4096, std::memory_order_relaxed);
                    return spent.load(std::memory_order_relaxed) + tests % 4096 <= kBudget;
                };
                bool clear = true;
                stack.assign(1, 0);
                while (clear && !stack.empty()) {
                    if (!within_budget()) break;
                    const std::size_t j = stack.back();
                    stack.pop_back();
                    if (!meets(view.tree_sphere(j))) continue;
                    if (j != k && own[j].radius > 0 && meets(own[j])) {
                        // The paper's second level: the group's polygons' own spheres.
                        view.polygon_spheres(j, [&](const Sphere& s) {
                            if (!within_budget()) return false;
                            if (meets(s)) clear = false;
                            return clear;
                        });
                    }
                    view.children(j, [&](std::size_t ch) { stack.push_back(ch); });
                }
                spent.fetch_add(tests % 4096, std::memory_order_relaxed);
                result[li * nn + k] = clear ? 1 : 0;
            }
        }
    });
    if (spent.load() > kBudget) return {};  // too costly here: cast every shadow ray
    return result;
}

}  // namespace sr::raca
