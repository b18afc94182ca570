#include "engine/raster/BlockCache.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace tessera::raster {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'T', 'S', 'R', 'B', 'L', 'O', 'C', 'K'};
constexpr std::uint32_t kVersion = 1;

struct Header {
    char magic[8];
    std::uint32_t version, reserved;
    std::int64_t created;  // seconds since the epoch
    std::uint64_t keyBytes, bytes, checksum;
};

// FNV-1a over 8-byte words (the tail bytewise): a check against torn and altered files, not an
// authentication; the entry's key is compared in full, so a name collision is only a miss.
struct Fnv {
    std::uint64_t h = 0xcbf29ce484222325ull;
    void add(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (; n >= 8; n -= 8, p += 8) {
            std::uint64_t word;
            std::memcpy(&word, p, 8);
            h = (h ^ word) * 0x100000001b3ull;
        }
        for (; n > 0; --n, ++p) h = (h ^ *p) * 0x100000001b3ull;
    }
};

std::uint64_t checksum(const std::string& key, std::span<const std::byte> bytes) {
    Fnv f;
    f.add(key.data(), key.size());
    f.add(bytes.data(), bytes.size());
    return f.h;
}

bool isEntry(const fs::path& p) { return p.extension() == ".blk"; }

}  // namespace

std::string describe(const CacheCounts& c) {
    return "block cache: " + std::to_string(c.hits) + " hit, " + std::to_string(c.misses) + " missed" +
           (c.discarded ? ", " + std::to_string(c.discarded) + " discarded" : "");
}

fs::path defaultCacheFolder() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "tessera";
    if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "tessera";
    return {};
}

BlockCache::BlockCache(CachePolicy policy, std::string identity, bool validated)
    : mPolicy(std::move(policy)), mIdentity(std::move(identity)), mValidated(validated) {}

fs::path BlockCache::entryPath(const std::string& key) const {
    Fnv f;
    f.add(key.data(), key.size());
    char name[17];
    std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(f.h));
    return mPolicy.folder / std::string(name, 2) / (std::string(name + 2) + ".blk");
}

bool BlockCache::get(const std::string& block, std::span<std::byte> out) {
    const std::string key = mIdentity + "\n" + block;
    const fs::path path = entryPath(key);
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        ++mCounts.misses;
        return false;
    }
    const auto discard = [&] {
        in.close();
        std::error_code ignored;
        fs::remove(path, ignored);
        ++mCounts.discarded;
        ++mCounts.misses;
        return false;
    };
    Header h{};
    std::error_code sizeError;
    const auto fileBytes = fs::file_size(path, sizeError);
    if (!in.read(reinterpret_cast<char*>(&h), sizeof h) || std::memcmp(h.magic, kMagic, 8) != 0 || h.version != kVersion ||
        sizeError || fileBytes != sizeof h + h.keyBytes + h.bytes)
        return discard();
    std::string stored(h.keyBytes, '\0');
    if (!in.read(stored.data(), static_cast<std::streamsize>(stored.size()))) return discard();
    if (stored != key || h.bytes != out.size()) {  // another block under the same name: not this one's
        ++mCounts.misses;
        return false;
    }
    if (!mValidated && double(std::time(nullptr) - h.created) >= mPolicy.maxAgeHours * 3600.0) return discard();
    if (!in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size())) ||
        checksum(key, out) != h.checksum)
        return discard();
    std::error_code ignored;
    fs::last_write_time(path, fs::file_time_type::clock::now(), ignored);  // recently read: trimmed last
    ++mCounts.hits;
    mCounts.bytesRead += static_cast<std::int64_t>(fileBytes);
    return true;
}

void BlockCache::put(const std::string& block, std::span<const std::byte> data) {
    const std::string key = mIdentity + "\n" + block;
    const fs::path path = entryPath(key);
    const std::int64_t bytes = static_cast<std::int64_t>(sizeof(Header) + key.size() + data.size());
    if (bytes > mPolicy.maxBytes) return;
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    if (error) return;
    static std::atomic<unsigned> counter{0};
    // Written whole under a name of this process's own, then renamed over the entry: a reader (of
    // this or another process) sees the old entry, none, or the new one whole.
    const fs::path temporary = path.string() + ".tmp." + std::to_string(getpid()) + "." + std::to_string(counter++);
    Header h{};
    std::memcpy(h.magic, kMagic, 8);
    h.version = kVersion;
    h.created = static_cast<std::int64_t>(std::time(nullptr));
    h.keyBytes = key.size();
    h.bytes = data.size();
    h.checksum = checksum(key, data);
    {
        std::ofstream o(temporary, std::ios::binary | std::ios::trunc);
        o.write(reinterpret_cast<const char*>(&h), sizeof h);
        o.write(key.data(), static_cast<std::streamsize>(key.size()));
        o.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
        o.close();
        if (!o) {
            fs::remove(temporary, error);
            return;
        }
    }
    fs::rename(temporary, path, error);
    if (error) {
        fs::remove(temporary, error);
        return;
    }
    mCounts.bytesWritten += bytes;
}

void BlockCache::trim() {
    struct Entry {
        fs::path path;
        fs::file_time_type used;
        std::int64_t bytes;
    };
    std::vector<Entry> entries;
    std::int64_t total = 0;
    const auto abandoned = fs::file_time_type::clock::now() - std::chrono::hours(1);
    std::error_code walk, ec;  // another process may delete entries under the walk: each is skipped
    for (auto it = fs::recursive_directory_iterator(mPolicy.folder, walk); !walk && it != fs::recursive_directory_iterator();
         it.increment(walk)) {
        if (!it->is_regular_file(ec)) continue;
        const fs::file_time_type used = it->last_write_time(ec);
        if (ec) continue;
        if (isEntry(it->path())) {
            const auto bytes = it->file_size(ec);
            if (ec) continue;
            entries.push_back({it->path(), used, static_cast<std::int64_t>(bytes)});
            total += entries.back().bytes;
        } else if (it->path().string().find(".blk.tmp.") != std::string::npos && used < abandoned) {
            fs::remove(it->path(), ec);  // a writer that died before its rename
        }
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
    for (const Entry& e : entries) {
        if (total <= mPolicy.maxBytes) break;
        if (fs::remove(e.path, ec)) total -= e.bytes;
    }
}

}  // namespace tessera::raster
