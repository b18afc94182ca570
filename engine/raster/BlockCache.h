// Blocks read from a server, kept on disk between runs (issue 33). An entry is one read's decoded
// bytes (a band of rows' samples, a warped image) under the source's identity: its URL and the validator the server gave (ETag, else
// Last-Modified and length), so a changed source misses; a source with no validator (a service
// description's tiles, a connection string) keeps entries for a stated age, as GDAL's WMS cache
// does. Each entry carries its key and a checksum and is written under a temporary name, then
// renamed: a torn write, a truncated or altered file is found on reading, deleted and fetched
// again, never used. Past the size limit the least recently read entries go first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace tessera::raster {

struct CachePolicy {
    std::filesystem::path folder;  // empty: no cache
    std::int64_t maxBytes = std::int64_t(2) << 30;
    /// How long an entry of a source with no validator is used.
    double maxAgeHours = 24.0;

    bool on() const { return !folder.empty() && maxBytes > 0; }
};

/// $XDG_CACHE_HOME/tessera, else $HOME/.cache/tessera; empty where neither is set.
std::filesystem::path defaultCacheFolder();

struct CacheCounts {
    std::int64_t hits = 0, misses = 0;
    std::int64_t discarded = 0;  // entries found corrupt or past their age, deleted
    std::int64_t bytesRead = 0, bytesWritten = 0;
};

/// "block cache: H hit, M missed" and ", D discarded" where any were: the log's and the report's words.
std::string describe(const CacheCounts& counts);

class BlockCache {
public:
    /// The entries of one version of one source. `validated`: the identity holds a validator, so
    /// entries never expire; else they last policy.maxAgeHours.
    BlockCache(CachePolicy policy, std::string identity, bool validated);

    /// Fills `out` from the entry for `block` where one is whole and its size matches.
    bool get(const std::string& block, std::span<std::byte> out);
    /// Stores `bytes` for `block`; a failure to write costs only the entry (the read goes on).
    void put(const std::string& block, std::span<const std::byte> bytes);
    /// Deletes the least recently read entries until the folder holds at most maxBytes.
    void trim();

    const CacheCounts& counts() const { return mCounts; }

private:
    std::filesystem::path entryPath(const std::string& key) const;

    CachePolicy mPolicy;
    std::string mIdentity;
    bool mValidated = false;
    CacheCounts mCounts;
};

}  // namespace tessera::raster
