#include "sr/util/memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace sr {

std::uint64_t physical_memory() {
    long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
                                 : (std::uint64_t(1) << 34);
}

std::uint64_t cgroup_memory_limit(const std::string& self_cgroup, const std::string& root) {
    std::istringstream groups(self_cgroup);
    std::string line;
    while (std::getline(groups, line)) {
        const std::size_t a = line.find(':'), b = line.find(':', a + 1);
        if (a == std::string::npos || b == std::string::npos) continue;
        const std::string controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
        const std::string file = controllers.empty() ? root + path + "/memory.max"
                                 : controllers == "memory" ? root + "/memory" + path + "/memory.limit_in_bytes"
                                                           : "";
        if (file.empty()) continue;
        std::ifstream f(file);
        std::string value;
        if (f >> value && value != "max") {
            try {
                return std::stoull(value);
            } catch (...) {
            }
        }
    }
    return 0;
}

std::uint64_t memory_budget() {
    std::uint64_t budget = physical_memory();
    struct rlimit as {};
    if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
        budget = std::min<std::uint64_t>(budget, as.rlim_cur);
    std::ifstream self("/proc/self/cgroup");
    std::ostringstream text;
    text << self.rdbuf();
    if (const std::uint64_t group = cgroup_memory_limit(text.str(), "/sys/fs/cgroup"); group > 0)
        budget = std::min(budget, group);
    return budget;
}

}  // namespace sr
