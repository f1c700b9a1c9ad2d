#pragma once
/// How much memory this process may use: the scale of the limits that refuse inputs and
/// images too large to hold, checked before the memory is spent.
#include <cstdint>
#include <string>

namespace sr {

/// The machine's physical memory in bytes (16 GiB where it cannot be read).
std::uint64_t physical_memory();

/// The most memory this process can have: the smallest of the physical memory, its
/// address-space limit (`ulimit -v`, RLIMIT_AS) and its control group's limit
/// (/sys/fs/cgroup/memory.max, or memory.limit_in_bytes under cgroup v1).
std::uint64_t memory_budget();

/// The memory limit of the control group that `self_cgroup` (the text of /proc/self/cgroup)
/// names, under the cgroup file system at `root`: "0::/PATH" reads ROOT/PATH/memory.max
/// (cgroup v2), "N:memory:/PATH" ROOT/memory/PATH/memory.limit_in_bytes (v1); 0 for none
/// or "max".
std::uint64_t cgroup_memory_limit(const std::string& self_cgroup, const std::string& root);

}  // namespace sr
