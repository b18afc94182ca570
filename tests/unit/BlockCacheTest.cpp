// The block cache keeps what it was given and nothing else: an entry altered, truncated, past its
// age or of another source version is never returned, and the folder stays within its size.
#include <cstdint>
#include <ctime>
#include <fstream>
#include <numeric>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "engine/raster/BlockCache.h"
#include "tests/support/Scratch.h"

namespace {

namespace fs = std::filesystem;
using tessera::raster::BlockCache;
using tessera::raster::CachePolicy;

CachePolicy policyIn(const fs::path& folder, std::int64_t maxBytes = std::int64_t(1) << 30) {
    CachePolicy p;
    p.folder = folder;
    p.maxBytes = maxBytes;
    return p;
}

std::vector<float> ramp(std::size_t n, float start) {
    std::vector<float> v(n);
    std::iota(v.begin(), v.end(), start);
    return v;
}

// The cache holds bytes; these tests store floats, as a band of rows is.
std::span<const std::byte> bytes(const std::vector<float>& v) { return std::as_bytes(std::span(v)); }
std::span<std::byte> bytes(std::vector<float>& v) { return std::as_writable_bytes(std::span(v)); }

std::vector<fs::path> entries(const fs::path& folder) {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(folder))
        if (e.is_regular_file()) out.push_back(e.path());
    return out;
}

// Overwrites `n` bytes of `file` at `offset`.
void patch(const fs::path& file, std::streamoff offset, const void* bytes, std::size_t n) {
    std::fstream f(file, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(offset);
    f.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(n));
}

TEST(BlockCacheTest, ReturnsWhatWasStoredForTheSameSourceVersionOnly) {
    const fs::path dir = tessera::test::scratchDir() / "cache";
    const auto samples = ramp(1000, 0.5f);
    BlockCache cache(policyIn(dir), "http://h/a.tif etag \"1\"", true);
    std::vector<float> out(1000);
    EXPECT_FALSE(cache.get("rows 0+10", bytes(out)));
    cache.put("rows 0+10", bytes(samples));
    ASSERT_TRUE(cache.get("rows 0+10", bytes(out)));
    EXPECT_EQ(out, samples);
    EXPECT_FALSE(cache.get("rows 10+10", bytes(out)));  // another block
    std::vector<float> wrongSize(999);
    EXPECT_FALSE(cache.get("rows 0+10", bytes(wrongSize)));
    EXPECT_EQ(cache.counts().hits, 1);
    EXPECT_EQ(cache.counts().misses, 3);
    EXPECT_EQ(cache.counts().discarded, 0);
    // The same block of the source once its server's validator changed: a miss, not the old samples.
    BlockCache changed(policyIn(dir), "http://h/a.tif etag \"2\"", true);
    EXPECT_FALSE(changed.get("rows 0+10", bytes(out)));
    // A later run of the same version finds it.
    BlockCache again(policyIn(dir), "http://h/a.tif etag \"1\"", true);
    std::fill(out.begin(), out.end(), 0.0f);
    ASSERT_TRUE(again.get("rows 0+10", bytes(out)));
    EXPECT_EQ(out, samples);
}

TEST(BlockCacheTest, AnAlteredOrTruncatedEntryIsDeletedNotUsed) {
    const fs::path dir = tessera::test::scratchDir() / "cache";
    const auto samples = ramp(4096, -7.25f);
    std::vector<float> out(samples.size());
    {
        BlockCache cache(policyIn(dir), "id", true);
        cache.put("b", bytes(samples));
    }
    auto files = entries(dir);
    ASSERT_EQ(files.size(), 1u);
    const auto size = fs::file_size(files[0]);
    const float altered = 1e9f;
    patch(files[0], static_cast<std::streamoff>(size - 100 * sizeof(float)), &altered, sizeof altered);  // one sample
    BlockCache cache(policyIn(dir), "id", true);
    EXPECT_FALSE(cache.get("b", bytes(out)));
    EXPECT_EQ(cache.counts().discarded, 1);
    EXPECT_FALSE(fs::exists(files[0]));
    cache.put("b", bytes(samples));
    fs::resize_file(files[0], size - 1);  // a torn copy
    EXPECT_FALSE(cache.get("b", bytes(out)));
    EXPECT_EQ(cache.counts().discarded, 2);
    EXPECT_TRUE(entries(dir).empty());
}

// Entries of a source with no validator last maxAgeHours from when they were written; a
// validated source's never expire. (The age is set by rewriting the header's time field.)
TEST(BlockCacheTest, AnUnvalidatedEntryLastsItsAgeAValidatedOneUntilItChanges) {
    const fs::path dir = tessera::test::scratchDir() / "cache";
    const auto samples = ramp(64, 1.0f);
    std::vector<float> out(samples.size());
    for (bool validated : {false, true}) {
        const std::string id = validated ? "validated" : "tiles";
        BlockCache cache(policyIn(dir), id, validated);
        cache.put("b", bytes(samples));
    }
    const std::int64_t dayAndAnHourAgo = std::int64_t(std::time(nullptr)) - 25 * 3600;
    for (const fs::path& f : entries(dir)) patch(f, 16, &dayAndAnHourAgo, sizeof dayAndAnHourAgo);  // Header::created
    BlockCache tiles(policyIn(dir), "tiles", false);
    EXPECT_FALSE(tiles.get("b", bytes(out)));
    EXPECT_EQ(tiles.counts().discarded, 1);
    BlockCache validated(policyIn(dir), "validated", true);
    EXPECT_TRUE(validated.get("b", bytes(out)));
    CachePolicy longer = policyIn(dir);
    longer.maxAgeHours = 48.0;
    BlockCache kept(longer, "tiles", false);
    kept.put("b", bytes(samples));
    EXPECT_TRUE(kept.get("b", bytes(out)));
}

TEST(BlockCacheTest, TrimKeepsTheFolderWithinItsSizeLeastRecentlyReadFirst) {
    const fs::path dir = tessera::test::scratchDir() / "cache";
    const auto samples = ramp(25000, 0.0f);  // 100 kB an entry
    const std::int64_t entry = 100000 + 64;  // and its header and key, at most
    BlockCache cache(policyIn(dir, 2 * entry + 1000), "id", true);
    std::vector<float> out(samples.size());
    for (const char* b : {"a", "b", "c"}) {
        cache.put(b, bytes(samples));
        // File times have a resolution of their own: make each entry's use strictly later.
        for (const fs::path& f : entries(dir)) fs::last_write_time(f, fs::last_write_time(f) - std::chrono::seconds(10));
    }
    ASSERT_TRUE(cache.get("a", bytes(out)));  // a read now: the most recent
    cache.trim();
    EXPECT_EQ(entries(dir).size(), 2u);
    EXPECT_TRUE(cache.get("a", bytes(out)));
    EXPECT_FALSE(cache.get("b", bytes(out)));  // the least recently read went
    EXPECT_TRUE(cache.get("c", bytes(out)));
    // An entry larger than the whole cache is not written at all.
    BlockCache tiny(policyIn(dir / "tiny", 1000), "id", true);
    tiny.put("a", bytes(samples));
    EXPECT_FALSE(fs::exists(dir / "tiny"));
}

}  // namespace
