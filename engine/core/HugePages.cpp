#include "engine/core/HugePages.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tessera::core {

void* allocateHuge(std::size_t bytes) {
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (!p) throw std::bad_alloc();
#if defined(__linux__)
    madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without THP the pages stay small
#endif
    return p;
}

void freeHuge(void* p) noexcept { std::free(p); }

}  // namespace tessera::core
