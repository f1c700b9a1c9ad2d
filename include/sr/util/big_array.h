#pragma once
/// Arrays of millions of elements (a large scene's per-vertex and per-polygon data): their
/// memory is mapped apart, aligned to 2 MiB and marked for transparent huge pages, so
/// touching it costs one page fault per 2 MiB instead of one per 4 KiB — on a virtual
/// machine a 4 KiB fault can cost more than the work done on the page. Smaller arrays come
/// from malloc as usual. Elements are default-initialized: `resize(n)` leaves a trivial
/// type's new elements unset (nothing is written, no page touched until used); pass a
/// value (`resize(n, v)`, `assign(n, v)`) where they must start at one.
#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace sr {

namespace detail {
/// Memory for `bytes` aligned to `align` (a power of two up to 2 MiB): huge-page-backed
/// (where the system allows) from kBigBytes up.
void* big_allocate(std::size_t bytes, std::size_t align);
void big_free(void* p, std::size_t bytes) noexcept;
constexpr std::size_t kBigBytes = std::size_t{1} << 21;
}  // namespace detail

template <class T>
struct BigAllocator {
    using value_type = T;
    BigAllocator() = default;
    template <class U>
    BigAllocator(const BigAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
        return static_cast<T*>(detail::big_allocate(n * sizeof(T), alignof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { detail::big_free(p, n * sizeof(T)); }
    /// Default-initializes (a trivial T is left unset) where std::allocator would zero.
    template <class U>
    void construct(U* p) noexcept(noexcept(::new(static_cast<void*>(p)) U)) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    template <class U>
    bool operator==(const BigAllocator<U>&) const noexcept {
        return true;
    }
};

template <class T>
using BigArray = std::vector<T, BigAllocator<T>>;

}  // namespace sr
