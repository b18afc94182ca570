#include "engine/core/HugePages.h"

#include <cstdint>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tessera::core {

// On Linux (but under AddressSanitizer, which checks only what malloc hands out) the tables are
// mapped, not taken from malloc: freed, their pages go back to the system at once. From malloc's
// heap they stayed resident after a rebuild, 2-4 MiB at a time, once malloc had raised its mapping
// threshold past a freed table's size (the soak test's renderers, rebuilt every 500 frames, read
// that as a leak). The mapping is aligned to a huge page, which transparent huge pages need.
#if defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
void* allocateHuge(std::size_t bytes) {
    const std::size_t span = bytes + kHugePage;
    void* mapped = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) throw std::bad_alloc();
    const auto at = reinterpret_cast<std::uintptr_t>(mapped);
    const std::uintptr_t aligned = (at + kHugePage - 1) / kHugePage * kHugePage, end = aligned + bytes;
    if (aligned > at) munmap(mapped, aligned - at);
    if (at + span > end) munmap(reinterpret_cast<void*>(end), at + span - end);
    madvise(reinterpret_cast<void*>(aligned), bytes, MADV_HUGEPAGE);  // advice only: without THP the pages stay small
    return reinterpret_cast<void*>(aligned);
}

void freeHuge(void* p, std::size_t bytes) noexcept { munmap(p, bytes); }
#else
void* allocateHuge(std::size_t bytes) {
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (!p) throw std::bad_alloc();
#if defined(__linux__)
    madvise(p, bytes, MADV_HUGEPAGE);
#endif
    return p;
}

void freeHuge(void* p, std::size_t) noexcept { std::free(p); }
#endif

}  // namespace tessera::core
