#include "engine/core/ScratchMapping.h"

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include <fcntl.h>
#include <linux/magic.h>
#include <sys/mman.h>
#include <sys/vfs.h>
#include <unistd.h>

namespace tessera::core {
namespace {

Error ioError(const std::filesystem::path& folder, const std::string& what) {
    return makeError(ErrorCode::OutputFailed, "scratch file in '" + folder.string() + "': " + what);
}

std::string bytesText(std::uintmax_t n) { return std::to_string(n) + " bytes"; }

}  // namespace

Result<ScratchMapping> ScratchMapping::create(const std::filesystem::path& folder, std::size_t bytes) {
    std::error_code ec;
    const auto space = std::filesystem::space(folder, ec);
    if (ec) return ioError(folder, ec.message());
    if (space.available < bytes)
        return ioError(folder, "needs " + bytesText(bytes) + ", and the folder has " + bytesText(space.available) + " free");
    std::string path = (folder / "tessera-heights-XXXXXX").string();
    const int fd = mkstemp(path.data());
    if (fd < 0) return ioError(folder, std::strerror(errno));
    unlink(path.c_str());  // the descriptor and later the mapping keep it; nothing is left behind
    ScratchMapping m(fd, bytes, folder);
    struct statfs fs {};
    m.mInMemory = fstatfs(fd, &fs) == 0 && (fs.f_type == TMPFS_MAGIC || fs.f_type == RAMFS_MAGIC);
    if (ftruncate(fd, off_t(bytes)) != 0) return ioError(folder, std::strerror(errno));
    return m;
}

ScratchMapping::ScratchMapping(ScratchMapping&& other) noexcept
    : mFd(std::exchange(other.mFd, -1)), mBytes(std::exchange(other.mBytes, 0)), mData(std::exchange(other.mData, nullptr)),
      mInMemory(other.mInMemory), mFolder(std::move(other.mFolder)) {}

ScratchMapping& ScratchMapping::operator=(ScratchMapping&& other) noexcept {
    std::swap(mFd, other.mFd);  // other now holds what this held, and frees it
    std::swap(mBytes, other.mBytes);
    std::swap(mData, other.mData);
    std::swap(mInMemory, other.mInMemory);
    std::swap(mFolder, other.mFolder);
    return *this;
}

ScratchMapping::~ScratchMapping() {
    if (mData) munmap(mData, mBytes);
    if (mFd >= 0) close(mFd);
}

Status ScratchMapping::write(std::size_t offset, const void* data, std::size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t done = pwrite(mFd, p, n, off_t(offset));
        if (done < 0 && errno == EINTR) continue;
        if (done <= 0) return ioError(mFolder, std::string("writing failed: ") + std::strerror(errno));
        // Written back as it goes, so that its pages are clean, and so droppable under pressure,
        // by the time anything reads them (dirty ones wait for writeback, or for an OOM kill).
        sync_file_range(mFd, off_t(offset), done, SYNC_FILE_RANGE_WRITE);
        p += done;
        offset += std::size_t(done);
        n -= std::size_t(done);
    }
    return Ok{};
}

Status ScratchMapping::map() {
    if (fdatasync(mFd) != 0) return ioError(mFolder, std::string("writing back failed: ") + std::strerror(errno));
    void* p = mmap(nullptr, mBytes, PROT_READ, MAP_SHARED, mFd, 0);
    if (p == MAP_FAILED) return ioError(mFolder, std::string("mapping failed: ") + std::strerror(errno));
    mData = p;
    close(std::exchange(mFd, -1));
    return Ok{};
}

void ScratchMapping::release() const {
    if (mData) madvise(mData, mBytes, MADV_DONTNEED);
}

}  // namespace tessera::core
