// The height stream: the placeholder, the worker's loop, and the hand-over between frames.
#include "engine/terrain/HeightStream.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace tessera::terrain {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// Stored units to metres, as a load scales them (float of offset + scale * v, in double).
float metres(const HeightmapOptions& o, float v) { return static_cast<float>(o.heightOffset + o.heightScale * v); }

// The coarse grid (cw x ch over the map's w x h texels, corners on corners) bilinear at every texel.
std::vector<float> upsample(const std::vector<float>& coarse, int cw, int ch, int w, int h) {
    std::vector<float> out(std::size_t(w) * std::size_t(h));
    for (int z = 0; z < h; ++z) {
        const double fz = h > 1 ? double(z) * (ch - 1) / (h - 1) : 0.0;
        const int z0 = std::min(int(fz), std::max(ch - 2, 0)), z1 = std::min(z0 + 1, ch - 1);
        const double tz = fz - z0;
        for (int x = 0; x < w; ++x) {
            const double fx = w > 1 ? double(x) * (cw - 1) / (w - 1) : 0.0;
            const int x0 = std::min(int(fx), std::max(cw - 2, 0)), x1 = std::min(x0 + 1, cw - 1);
            const double tx = fx - x0;
            const auto at = [&](int i, int j) { return double(coarse[std::size_t(j) * cw + i]); };
            out[std::size_t(z) * w + x] = float((at(x0, z0) * (1 - tx) + at(x1, z0) * tx) * (1 - tz) + (at(x0, z1) * (1 - tx) + at(x1, z1) * tx) * tz);
        }
    }
    return out;
}

}  // namespace

core::Result<std::unique_ptr<HeightStream>> HeightStream::open(const raster::Source& source, const HeightmapOptions& options) {
    auto reader = raster::WindowReader::open(source, {options.maxSize, options.encoding});
    if (!reader) return reader.error();
    std::unique_ptr<HeightStream> s(new HeightStream());
    s->mReader = std::move(reader).value();
    s->mOptions = options;
    raster::Raster r = s->mReader.header();
    const int w = r.width, h = r.height;
    int factor = 1;
    while ((std::max(w, h) - 1) / factor + 1 > kPlaceholderSide) factor *= 2;
    const int cw = (w - 1) / factor + 1, ch = (h - 1) / factor + 1;
    std::vector<float> coarse(std::size_t(cw) * ch, 0.0f);
    if (factor > 1 && source.network && s->mReader.overviews() == 0) {
        s->mWarnings.push_back("heightmap '" + source.name + "': has no overviews; until its tiles arrive the map is drawn flat at 0 m");
    } else {
        // Every factor-th texel's area: GDAL reads the overview nearest that size.
        auto read = s->mReader.read(0, 0, w, h, cw, ch);
        if (!read) return read.error();
        coarse = std::move(read).value();
        double sum = 0.0;
        std::size_t finite = 0;
        for (float v : coarse)
            if (std::isfinite(v)) sum += v, ++finite;
        for (float& v : coarse) v = metres(options, std::isfinite(v) ? v : float(finite ? sum / double(finite) : 0.0));
    }
    r.samples = factor == 1 ? std::move(coarse) : upsample(coarse, cw, ch, w, h);
    // Scaled already: the map takes the placeholder's metres as they are.
    HeightmapOptions asMetres = options;
    asMetres.heightScale = 1.0;
    asMetres.heightOffset = 0.0;
    r.noData = 0;
    auto map = Heightmap::fromRaster(std::move(r), asMetres, source.name);
    if (!map) return map.error();
    s->mMap = std::move(map).value();
    for (const std::string& warning : s->mMap.warnings()) s->mWarnings.push_back(warning);
    // The worker's own copy, in its own store.
    auto copy = Heightmap::fromSamples(w, h, std::vector<float>(s->mMap.metres().begin(), s->mMap.metres().end()), asMetres, source.name);
    if (!copy) return copy.error();
    s->mWorkMap = std::move(copy).value();
    s->mTiles = {(w + kStreamTileSide - 1) / kStreamTileSide, (h + kStreamTileSide - 1) / kStreamTileSide};
    // A map within the placeholder's side is its own placeholder: nothing more to fetch.
    s->mFetched.assign(std::size_t(s->mTiles.x * s->mTiles.y), factor == 1 ? 1 : 0);
    s->mCounts.tiles = s->mTiles.x * s->mTiles.y;
    if (factor == 1) s->mCounts.arrived = s->mCounts.tiles;
    return s;
}

HeightStream::~HeightStream() {
    {
        std::lock_guard lock(mMutex);
        mStop = true;
    }
    mWake.notify_all();
    if (mWorker.joinable()) mWorker.join();
}

TexelRect HeightStream::rectOf(int tile) const {
    const int i = tile % mTiles.x, j = tile / mTiles.x;
    return {i * kStreamTileSide, j * kStreamTileSide, std::min((i + 1) * kStreamTileSide, mMap.width()) - 1,
            std::min((j + 1) * kStreamTileSide, mMap.height()) - 1};
}

void HeightStream::start(const Terrain& terrain) {
    {
        std::lock_guard lock(mMutex);
        mTree = terrain.tree();
        if (terrain.bounds()) mWorkBounds = *terrain.bounds();
        if (terrain.rings()) mRings = *terrain.rings();
        mSyncedVersion = terrain.boundsVersion();  // the worker's tables are these
        mDeferFrom = mTree.levelCount();
        for (int k = 0; k < mTree.levelCount(); ++k)
            if (mTree.levels[std::size_t(k)].patchTexels > kStreamTileSide) {
                mDeferFrom = k;
                break;
            }
    }
    if (std::find(mFetched.begin(), mFetched.end(), char(0)) != mFetched.end()) mWorker = std::thread([this] { run(); });
}

void HeightStream::focus(glm::dvec2 at, glm::dvec2 ahead) {
    {
        std::lock_guard lock(mMutex);
        mAhead = at + ahead;
    }
    mWake.notify_all();
}

int HeightStream::nextTile() const {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int t = 0; t < int(mFetched.size()); ++t) {
        if (mFetched[std::size_t(t)]) continue;
        const TexelRect r = rectOf(t);
        const glm::dvec2 d = glm::max(glm::max(glm::dvec2(r.x0, r.z0) - mAhead, mAhead - glm::dvec2(r.x1, r.z1)), glm::dvec2(0.0));
        const double distance = d.x * d.x + d.y * d.y;
        if (distance < bestDistance) best = t, bestDistance = distance;
    }
    return best;
}

void HeightStream::copySpans(StreamArrival& a, const TexelRect& rect, TreeLevels levels) {
    for (const TableSpan& s : regionSpans(*mWorkBounds, mTree, rect, levels)) {
        const ErrorBounds::Table& table = (*mWorkBounds).*(s.table);
        a.spans.push_back(s);
        a.values.emplace_back(table.begin() + std::ptrdiff_t(s.first), table.begin() + std::ptrdiff_t(s.first + s.count));
    }
}

void HeightStream::measureInto(StreamArrival& a, const std::vector<TexelRect>& rects) {
    if (!mWorkBounds) return;
    const auto start = Clock::now();
    for (const TexelRect& r : rects) {
        mWorkBounds->remeasure(mTree, mWorkMap, r, mRings ? &*mRings : nullptr, 1, {}, {0, mDeferFrom});
        mWorkBounds->invalidate(mTree, mWorkMap, r, mDeferFrom);
        if (mDeferFrom < mTree.levelCount()) {
            mDeferred = mDeferred ? TexelRect{std::min(mDeferred->x0, r.x0), std::min(mDeferred->z0, r.z0), std::max(mDeferred->x1, r.x1),
                                              std::max(mDeferred->z1, r.z1)}
                                  : r;
            ++mDeferredTiles;
        }
    }
    for (const TexelRect& r : rects) copySpans(a, r, {});
    a.tablesMs += msSince(start);
}

void HeightStream::measureDeferred(StreamArrival& a) {
    const auto start = Clock::now();
    mWorkBounds->remeasure(mTree, mWorkMap, *mDeferred, mRings ? &*mRings : nullptr, 1, {}, {mDeferFrom, mTree.levelCount()});
    copySpans(a, *mDeferred, {mDeferFrom, mTree.levelCount()});
    a.tablesMs += msSince(start);
    mDeferred.reset();
    mDeferredTiles = 0;
}

void HeightStream::handOver(StreamArrival a, std::uint64_t measuredUnder) {
    // Tables posted since it was measured: its entries belong to the old ones, so its tiles go back
    // to be measured under the new (their heights are in the worker's map already).
    if (measuredUnder != mPosted) {
        for (StreamTile& t : a.tiles) mReturned.push_back(std::move(t));
        return;
    }
    mReady.push_back(std::move(a));
    mArrived.notify_all();
}

void HeightStream::run() {
    std::unique_lock lock(mMutex);
    for (;;) {
        // Fetching waits while kMaxPending arrivals wait for the frames: never far ahead of what
        // the frames take, so that tables built again send back only a few tiles to measure.
        const auto fetching = [&] { return nextTile() >= 0 && mReady.size() + mReturned.size() < std::size_t(kMaxPending); };
        mWake.wait(lock, [&] { return mStop || fetching() || !mReturned.empty() || mAdopted != mPosted || mDeferredWaiting; });
        if (mStop) return;
        // The worker's own map and tables are its alone: measured without the lock, so that a
        // frame's take() never waits for a measure.
        std::shared_ptr<const ErrorBounds> adopted;  // copied below, without the lock
        if (mAdopted != mPosted) {
            adopted = std::move(mPostedBounds);
            mPostedBounds.reset();
            if (mPostedRings) mRings = std::move(mPostedRings);
            mPostedRings.reset();
            mAdopted = mPosted;
            // A build on the frames' map: every tile it holds is measured there on every level.
            mDeferred.reset();
            mDeferredTiles = 0;
            mDeferredWaiting = false;
        }
        const std::uint64_t under = mAdopted;
        StreamArrival returned;
        returned.tiles = std::move(mReturned);
        mReturned.clear();
        const int tile = fetching() ? nextTile() : -1;
        if (tile >= 0) mFetched[std::size_t(tile)] = 1;
        // The large patches over the tiles so far, when there is nothing to fetch or enough of them.
        const bool flush = mDeferredWaiting && (tile < 0 || mDeferredTiles + 1 >= kDeferredTiles);
        ++mBusy;
        lock.unlock();
        if (adopted) {
            mWorkBounds = *adopted;
            adopted.reset();  // the frames' tables are theirs alone again
        }
        if (!returned.tiles.empty()) {
            std::vector<TexelRect> rects;
            for (const StreamTile& t : returned.tiles)
                if (!t.heights.empty()) rects.push_back(t.rect);
            measureInto(returned, rects);
        }
        StreamArrival fetched;
        if (tile >= 0) {
            StreamTile t = fetch(tile);
            if (!t.heights.empty()) {
                mWorkMap.write(t.rect, t.heights);
                measureInto(fetched, {t.rect});
            }
            fetched.tiles.push_back(std::move(t));
        }
        StreamArrival deferred;
        if (flush && mDeferred) measureDeferred(deferred);
        lock.lock();
        --mBusy;
        if (!returned.tiles.empty()) handOver(std::move(returned), under);
        if (tile >= 0) handOver(std::move(fetched), under);
        if (!deferred.spans.empty()) handOver(std::move(deferred), under);
        mDeferredWaiting = mDeferred.has_value();
        if (tile >= 0 && nextTile() < 0) mReader.trimCache();
        mArrived.notify_all();
    }
}

StreamTile HeightStream::fetch(int tile) {
    StreamTile t;
    t.tile = tile;
    t.rect = rectOf(tile);
    const auto start = Clock::now();
    auto read = mReader.read(t.rect.x0, t.rect.z0, t.rect.width(), t.rect.height(), t.rect.width(), t.rect.height());
    t.fetchMs = msSince(start);
    if (!read) {
        t.warning = read.error().message;
        return t;
    }
    t.heights = std::move(read).value();
    int voids = 0;
    for (int z = 0; z < t.rect.height(); ++z)
        for (int x = 0; x < t.rect.width(); ++x) {
            float& v = t.heights[std::size_t(z) * t.rect.width() + x];
            if (std::isfinite(v)) v = metres(mOptions, v);
            if (!std::isfinite(v)) v = mWorkMap.at(t.rect.x0 + x, t.rect.z0 + z), ++voids;
        }
    if (voids > 0) t.warning = std::to_string(voids) + " void or non-finite texels keep the overview's heights";
    return t;
}

std::vector<StreamArrival> HeightStream::take(Terrain& terrain, int most) {
    std::vector<StreamArrival> out;
    // Tables built again on the frame's map (another policy asked for more): lent to the worker,
    // which copies them on its own thread.
    std::shared_ptr<const ErrorBounds> rebuilt;
    if (terrain.bounds() && terrain.boundsVersion() != mSyncedVersion) rebuilt = terrain.sharedBounds();
    {
        std::lock_guard lock(mMutex);
        if (rebuilt) {
            // What arrived since goes back to be measured under them (the worker's map holds it),
            // and is applied when it comes again.
            for (StreamArrival& a : mReady)
                for (StreamTile& t : a.tiles) mReturned.push_back(std::move(t));
            mReady.clear();
            mPostedBounds = std::move(rebuilt);
            if (terrain.rings()) mPostedRings = *terrain.rings();
            ++mPosted;
            mSyncedVersion = terrain.boundsVersion();
        }
        const std::size_t n = most <= 0 ? mReady.size() : std::min(mReady.size(), std::size_t(most));
        for (std::size_t i = 0; i < n; ++i) {
            out.push_back(std::move(mReady.front()));
            mReady.pop_front();
        }
        for (const StreamArrival& a : out) {
            for (const StreamTile& t : a.tiles) {
                ++(t.heights.empty() ? mCounts.failed : mCounts.arrived);
                mCounts.fetchMs += t.fetchMs;
            }
            mCounts.tablesMs += a.tablesMs;
        }
    }
    mWake.notify_all();
    for (const StreamArrival& a : out) {
        for (const StreamTile& t : a.tiles)
            if (!t.heights.empty()) mMap.write(t.rect, t.heights);
        if (!a.spans.empty()) terrain.applyEntries(a.spans, a.values);
    }
    return out;
}

std::vector<StreamArrival> HeightStream::finish(Terrain& terrain) {
    if (!mWorker.joinable()) return take(terrain);  // the placeholder was the whole map
    std::vector<StreamArrival> all;
    for (;;) {
        std::vector<StreamArrival> some = take(terrain);
        for (StreamArrival& a : some) all.push_back(std::move(a));
        std::unique_lock lock(mMutex);
        if (settled() && (terrain.bounds() == nullptr || terrain.boundsVersion() == mSyncedVersion)) return all;
        mArrived.wait_for(lock, std::chrono::milliseconds(50), [&] { return !mReady.empty() || settled(); });
    }
}

bool HeightStream::settled() const {
    return mReady.empty() && mReturned.empty() && mBusy == 0 && mAdopted == mPosted && !mDeferredWaiting && nextTile() < 0;
}

StreamCounts HeightStream::counts() const {
    std::lock_guard lock(mMutex);
    StreamCounts c = mCounts;
    c.settled = settled();
    return c;
}

}  // namespace tessera::terrain
