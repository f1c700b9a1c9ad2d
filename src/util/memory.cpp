#include "sr/util/memory.h"

#include <unistd.h>

namespace sr {

std::uint64_t physical_memory() {
    long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
                                 : (std::uint64_t(1) << 34);
}

}  // namespace sr
