// Data too large to hold in memory, kept in a scratch file the process maps read-only, so that the
// kernel pages it in where it is read and drops it under memory pressure (clean file pages need no
// swap). The file is unlinked as soon as it is made: it never outlives the process, crash or not.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "engine/core/Result.h"

namespace tessera::core {

class ScratchMapping {
public:
    /// A file of `bytes` in `folder`, to be written with write() and then map()ped. OutputFailed names
    /// the folder when it cannot be made there or the folder has less than `bytes` free.
    static Result<ScratchMapping> create(const std::filesystem::path& folder, std::size_t bytes);

    ScratchMapping(ScratchMapping&& other) noexcept;
    ScratchMapping& operator=(ScratchMapping&& other) noexcept;
    ScratchMapping(const ScratchMapping&) = delete;
    ScratchMapping& operator=(const ScratchMapping&) = delete;
    ~ScratchMapping();

    /// Writes `n` bytes at `offset` (before map()).
    Status write(std::size_t offset, const void* data, std::size_t n);
    /// Maps the whole file read-only and closes it; the mapping holds it from then on.
    Status map();
    const void* data() const { return mData; }
    /// Whether the folder is memory itself (tmpfs, ramfs), where the file saves nothing.
    bool inMemory() const { return mInMemory; }
    /// Hands the pages read so far back to the kernel (they stay in its cache, clean); later reads
    /// fault them in again.
    void release() const;

private:
    ScratchMapping(int fd, std::size_t bytes, std::filesystem::path folder) : mFd(fd), mBytes(bytes), mFolder(std::move(folder)) {}
    int mFd = -1;
    std::size_t mBytes = 0;
    void* mData = nullptr;
    bool mInMemory = false;
    std::filesystem::path mFolder;
};

}  // namespace tessera::core
