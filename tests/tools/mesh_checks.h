#pragma once
/// Checks on generated objects shared by the generator tests: running a generator and
/// parsing its output, watertightness, orientation, planarity, signed volume.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sr/file/library.h"
#include "sr/geometry/flatten.h"
#include "sr/file/parser.h"
#include "sr/geometry/scene.h"
#include "support/test_support.h"

namespace toolstest {

/// A generator's output, parsed and flattened.
struct Generated {
    std::string text;
    sr::Scene scene;
    std::string name;  ///< the name of its (only) define
};

/// Runs `tool args` (which must succeed, silently on stderr) and parses what it wrote.
inline Generated generate(const std::string& tool, const std::string& args, const std::string& stdin_text = "") {
    srtest::RunResult r = srtest::run_program(tool, args, stdin_text);
    EXPECT_EQ(r.status, 0) << tool << " " << args << ": " << r.err;
    EXPECT_EQ(r.err, "") << tool << " " << args;
    Generated g;
    g.text = r.out;
    sr::ObjectLibrary lib;
    sr::parse_object_text(r.out, tool + ".obj", lib);
    EXPECT_EQ(lib.definitions().size(), 1u) << tool << " " << args;
    if (!lib.definitions().empty()) g.name = lib.definitions().front().name;
    g.scene = sr::flatten(lib);
    return g;
}

/// Mean of a polygon's corners.
inline glm::dvec3 centroid(const sr::Scene& s, const sr::Polygon& p) {
    glm::dvec3 c(0.0);
    for (std::uint32_t i = 0; i < p.count; ++i) c += s.corner_position(p, i);
    return c / static_cast<double>(p.count);
}

/// Every polygon has ≥ 3 corners and a non-zero area; none was dropped as degenerate.
inline void expect_no_degenerate(const sr::Scene& s) {
    EXPECT_EQ(s.degenerate_polygons, 0u);
    for (const sr::Polygon& p : s.polygons) {
        EXPECT_GE(p.count, 3u);
        EXPECT_FALSE(p.degenerate());
    }
}

/// Each directed edge appears once and its reverse once: every undirected edge belongs to
/// exactly two polygons which run along it in opposite directions.
inline void expect_watertight(const sr::Scene& s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const sr::Polygon& p : s.polygons)
        for (std::uint32_t i = 0; i < p.count; ++i)
            ++directed[{s.corners[p.first + i], s.corners[p.first + (i + 1) % p.count]}];
    int bad = 0;
    for (const auto& [edge, n] : directed) {
        auto rev = directed.find({edge.second, edge.first});
        if (n != 1 || rev == directed.end() || rev->second != 1) ++bad;
    }
    EXPECT_EQ(bad, 0) << "edges not shared by exactly two oppositely running polygons";
}

/// No two vertices stand at the same place: neighbours share vertices instead of copying them.
inline void expect_distinct_positions(const sr::Scene& s) {
    std::set<std::tuple<double, double, double>> seen;
    for (const glm::dvec3& p : s.positions) seen.insert({p.x, p.y, p.z});
    EXPECT_EQ(seen.size(), s.positions.size()) << "duplicated vertex positions";
}

/// Every corner lies in its polygon's plane (to `tol`).
inline void expect_planar(const sr::Scene& s, double tol) {
    for (const sr::Polygon& p : s.polygons)
        for (std::uint32_t i = 0; i < p.count; ++i)
            ASSERT_NEAR(glm::dot(p.normal, s.corner_position(p, i)), p.offset, tol);
}

/// What every generated solid must be: no degenerate polygon, no vertex copied, watertight,
/// and planar to 1e-12.
inline void expect_clean_solid(const sr::Scene& s) {
    expect_no_degenerate(s);
    expect_distinct_positions(s);
    expect_watertight(s);
    expect_planar(s, 1e-12);
}

/// Counts polygons whose normal does not point the way `outward(centroid)` says.
inline int inward_count(const sr::Scene& s, const std::function<glm::dvec3(const glm::dvec3&)>& outward) {
    int n = 0;
    for (const sr::Polygon& p : s.polygons)
        if (!(glm::dot(p.normal, outward(centroid(s, p))) > 0)) ++n;
    return n;
}

/// Signed volume enclosed (divergence theorem over fan triangles): positive when a closed
/// surface faces outward.
inline double signed_volume(const sr::Scene& s) {
    double v = 0;
    for (const sr::Polygon& p : s.polygons)
        for (std::uint32_t i = 1; i + 1 < p.count; ++i)
            v += glm::dot(s.corner_position(p, 0), glm::cross(s.corner_position(p, i), s.corner_position(p, i + 1)));
    return v / 6;
}

/// Polygons with exactly `corners` corners.
inline int count_with(const sr::Scene& s, std::uint32_t corners) {
    int n = 0;
    for (const sr::Polygon& p : s.polygons) n += p.count == corners;
    return n;
}

/// `tool args` must fail with status 2, print nothing on stdout and one line on stderr.
inline void expect_refused(const std::string& tool, const std::string& args, const std::string& stdin_text = "") {
    srtest::RunResult r = srtest::run_program(tool, args, stdin_text);
    EXPECT_EQ(r.status, 2) << tool << " " << args;
    EXPECT_EQ(r.out, "") << tool << " " << args;
    EXPECT_FALSE(r.err.empty()) << tool << " " << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << tool << " " << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind(tool + ": error: ", 0), 0u) << r.err;
}

}  // namespace toolstest
