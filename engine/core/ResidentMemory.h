// The process's resident memory, from Linux's /proc/self/status, and the peak a piece of work
// reaches: the kernel's high-water mark (VmHWM), reset at the work's start by writing 5 to
// /proc/self/clear_refs (proc(5), Linux 4.0 on).
#pragma once

#include <cstdint>

namespace tessera::core {

/// VmRSS in bytes; 0 where /proc/self/status cannot be read.
std::int64_t residentBytes();

/// Resets the high-water mark and takes the resident set then; peakAbove() is how far the
/// resident set rose above that since. Not measured (-1) where the mark cannot be reset.
class ResidentPeak {
public:
    ResidentPeak();
    std::int64_t peakAbove() const;

private:
    std::int64_t mStart = -1;
};

}  // namespace tessera::core
