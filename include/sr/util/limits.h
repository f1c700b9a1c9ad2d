#pragma once
/// The limits that protect the machine from inputs too large to hold.
#include <cstdint>

namespace sr {

/// Limits that protect the machine; exceeding one is an input error, found before memory is spent.
struct Limits {
    int max_depth = 64;                       ///< instance nesting depth (an object calling itself counts 1 per level)
    std::uint64_t max_polygons = 20'000'000;  ///< polygons after flattening (or stored, for a renderer that keeps copies)
    std::uint64_t max_placed = 1'000'000'000'000;  ///< polygons placed (every copy counted), whichever way a renderer keeps copies
    /// Bytes the flattened scene (vertices, normals, corners, polygons, copies) may take;
    /// 0: half of the machine's physical memory. Guards against many vertices or empty copies.
    std::uint64_t max_bytes = 0;
    /// Bytes one input file may hold (object, user, included or mesh file): an input that
    /// never ends is refused here at the latest.
    std::uint64_t max_file_bytes = std::uint64_t(4) << 30;
};

}  // namespace sr
