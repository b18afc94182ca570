// Resident memory from /proc/self/status.
#include "engine/core/ResidentMemory.h"

#include <algorithm>
#include <fstream>
#include <string>

namespace tessera::core {
namespace {

// A "Name:  N kB" line of /proc/self/status, in bytes; 0 if absent.
std::int64_t statusBytes(const std::string& name) {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind(name + ":", 0) == 0) return std::stoll(line.substr(name.size() + 1)) * 1024;
    return 0;
}

}  // namespace

std::int64_t residentBytes() { return statusBytes("VmRSS"); }

ResidentPeak::ResidentPeak() {
    std::ofstream clear("/proc/self/clear_refs");
    if (clear << "5" << std::flush) mStart = residentBytes();
}

std::int64_t ResidentPeak::peakAbove() const {
    return mStart < 0 ? -1 : std::max<std::int64_t>(0, statusBytes("VmHWM") - mStart);
}

}  // namespace tessera::core
