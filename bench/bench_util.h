#pragma once
/// Small helpers shared by the side-by-side benchmark programs (not part of the library):
/// a clock, medians, and the fan triangulation scene2pov, embree_rays and osmesa_gouraud share.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "sr/util/error.h"
#include "sr/app/load.h"
#include "sr/geometry/scene.h"

namespace bench {

inline double now_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Runs fn `runs` times and returns the median wall time in seconds.
inline double median_time(int runs, const std::function<void()>& fn) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        const double t0 = now_seconds();
        fn();
        t.push_back(now_seconds() - t0);
    }
    return median(t);
}

/// The scene and user file, or nothing after printing the input error (exit status 2).
inline std::optional<sr::SceneInput> load(const std::string& scene, const std::string& user) {
    try {
        return sr::load_scene(scene, user, sr::Limits{});
    } catch (const sr::InputError& e) {
        std::cerr << e.report() << "\n";
        return std::nullopt;
    }
}

/// One fan triangle of a scene polygon (corner k of polygon p is scene.corners[p.first + k]).
struct FanTriangle {
    std::uint32_t polygon;
    std::uint32_t k1;  ///< the triangle is corners (0, k1, k1 + 1) of its polygon
};

/// Fan triangles (from each polygon's first corner) of the non-degenerate polygons,
/// leaving out fan triangles of zero area.
inline std::vector<FanTriangle> fan_triangles(const sr::Scene& s) {
    std::vector<FanTriangle> out;
    out.reserve(s.polygons.size() * 2);
    for (std::uint32_t i = 0; i < s.polygons.size(); ++i) {
        const sr::Polygon& p = s.polygons[i];
        if (p.degenerate() || p.count < 3) continue;
        const glm::dvec3& a = s.corner_position(p, 0);
        for (std::uint32_t k = 1; k + 1 < p.count; ++k) {
            const glm::dvec3 n = glm::cross(s.corner_position(p, k) - a, s.corner_position(p, k + 1) - a);
            if (n != glm::dvec3(0.0)) out.push_back({i, k});
        }
    }
    return out;
}

}  // namespace bench
