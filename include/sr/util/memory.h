#pragma once
/// How much memory this process may use: the scale of the limits that refuse inputs too
/// large to hold.
#include <cstdint>

namespace sr {

/// The machine's physical memory in bytes (16 GiB where it cannot be read).
std::uint64_t physical_memory();

}  // namespace sr
