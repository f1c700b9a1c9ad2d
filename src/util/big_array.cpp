#include "sr/util/big_array.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace sr::detail {

namespace {

constexpr std::size_t kHugePage = std::size_t{1} << 21;

std::size_t mapped_size(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

}  // namespace

void* big_allocate(std::size_t bytes, std::size_t align) {
#if defined(__SANITIZE_ADDRESS__)
    const bool small = true;  // the sanitizer's own allocator checks every access
#else
    const bool small = bytes < kBigBytes;
#endif
    if (small) {
        // aligned_alloc wants a size that is a multiple of the alignment.
        const std::size_t a = std::max(align, alignof(std::max_align_t));
        void* p = std::aligned_alloc(a, (std::max<std::size_t>(bytes, 1) + a - 1) / a * a);
        if (!p) throw std::bad_alloc();
        return p;
    }
    // Map a huge page more than needed and unmap the ends, for a 2 MiB-aligned block whose
    // every page can be a huge one.
    const std::size_t size = mapped_size(bytes);
    void* raw = ::mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > start) ::munmap(raw, aligned - start);
    if (const std::uintptr_t tail = start + size + kHugePage - (aligned + size); tail > 0)
        ::munmap(reinterpret_cast<void*>(aligned + size), tail);
    void* p = reinterpret_cast<void*>(aligned);
    ::madvise(p, size, MADV_HUGEPAGE);  // advice: where the system refuses, 4 KiB pages serve
    return p;
}

void big_free(void* p, std::size_t bytes) noexcept {
    if (!p) return;
#if defined(__SANITIZE_ADDRESS__)
    const bool small = true;
#else
    const bool small = bytes < kBigBytes;
#endif
    if (small) std::free(p);
    else ::munmap(p, mapped_size(bytes));
}

}  // namespace sr::detail
