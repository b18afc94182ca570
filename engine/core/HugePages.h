// Large tables on transparent huge pages. On this project's VMs a first touch of a 4 KiB page
// costs about 10 us, so filling an 80 MB table took 225 ms in 4 KiB pages and 7-35 ms in 2 MiB
// ones (Linux's THP mode is commonly "madvise": only regions that ask get them). Allocations under
// kHugePage go through operator new as usual.
#pragma once

#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace tessera::core {

inline constexpr std::size_t kHugePage = std::size_t(2) << 20;

/// At least `bytes` (a multiple of kHugePage), aligned to kHugePage and marked for huge pages;
/// throws std::bad_alloc. freeHuge() takes the same size back.
void* allocateHuge(std::size_t bytes);
void freeHuge(void* p, std::size_t bytes) noexcept;

template <class T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) return std::allocator<T>{}.allocate(n);
        return static_cast<T*>(allocateHuge((bytes + kHugePage - 1) / kHugePage * kHugePage));
    }
    void deallocate(T* p, std::size_t n) noexcept {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) return std::allocator<T>{}.deallocate(p, n);
        freeHuge(p, (bytes + kHugePage - 1) / kHugePage * kHugePage);
    }
    /// Default-initialises where no value is given: resize() leaves a fresh table's pages
    /// untouched, so that several threads can fill it (its first touch is most of its cost).
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0)
            ::new (static_cast<void*>(p)) U;
        else
            ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    template <class U>
    bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
};

template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace tessera::core
