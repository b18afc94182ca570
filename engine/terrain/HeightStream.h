// Heights streamed by view (issue 33): a map on a server is drawn before it has arrived. Frames draw
// a placeholder, the source's overview (its coarsest within kPlaceholderSide a side, upsampled to
// the full grid), while a worker thread fetches the map's tiles, those under and ahead of the
// camera first, writes each into its own copy of the map and measures the error tables again over
// it (ErrorBounds::remeasure). Each arrival goes to the frame, which applies it between frames: the
// tile's heights and the table entries that changed. A frame never waits for the network, and
// what it draws is always the map it holds, its tables measured on that map: the tables' bound holds
// against the heights drawn (the placeholder's, until a tile arrives), generated = predicted, and
// shared edges stay watertight.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/Result.h"
#include "engine/raster/GdalRaster.h"
#include "engine/terrain/ErrorBounds.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/Terrain.h"

namespace tessera::terrain {

/// The placeholder's largest side: read from the source's overviews, a few of its tiles.
inline constexpr int kPlaceholderSide = 1024;
/// The streamed tiles' side in texels: a COG's 512² block, four 256² XYZ tiles.
inline constexpr int kStreamTileSide = 512;

/// The arrivals the worker lets wait for the frames before it fetches more.
inline constexpr int kMaxPending = 8;

/// Tiles whose large patches (over kStreamTileSide texels: each tile would measure them again
/// whole) wait, drawn split into finer ones (ErrorBounds::invalidate()), until this many have
/// arrived or the worker has nothing to fetch; then they are measured once over all of them.
inline constexpr int kDeferredTiles = 16;

/// One tile's heights.
struct StreamTile {
    int tile = 0;
    TexelRect rect;
    std::vector<float> heights;  // rect's rows, metres; empty where the tile failed
    double fetchMs = 0.0;
    std::string warning;  // why the tile failed (it keeps the placeholder's heights), or its voids
};

/// What the worker hands over at once: a tile, or after the tables were built again the tiles that
/// waited, with the table entries remeasured over them (ErrorBounds::regionSpans()) and their
/// values. Applied whole, so the heights and the tables drawn always belong together.
struct StreamArrival {
    std::vector<StreamTile> tiles;
    std::vector<TableSpan> spans;
    std::vector<std::vector<float>> values;
    double tablesMs = 0.0;
};

/// What the stream holds so far.
struct StreamCounts {
    int tiles = 0, arrived = 0, failed = 0;
    double fetchMs = 0.0, tablesMs = 0.0;  // summed over the arrivals applied
    /// Every tile fetched (or failed), measured on every level and applied: the frames hold all
    /// there is, under tables a build on that map would give.
    bool settled = false;
};

class HeightStream {
public:
    /// Opens `source` (a map on a server, or any file GDAL reads) and reads its placeholder; the
    /// map's checks and options are load()'s. Starts nothing yet.
    static core::Result<std::unique_ptr<HeightStream>> open(const raster::Source& source, const HeightmapOptions& options);
    ~HeightStream();
    HeightStream(const HeightStream&) = delete;
    HeightStream& operator=(const HeightStream&) = delete;

    /// The map frames draw: the placeholder, then tile by tile the source's heights.
    Heightmap& map() { return mMap; }
    const std::vector<std::string>& warnings() const { return mWarnings; }

    /// Starts fetching, tables measured against `terrain` (built over map()), as it is now.
    void start(const Terrain& terrain);
    /// Where the camera is and where it goes, in texels (x, z): tiles are fetched nearest the
    /// point `ahead` of it first (prefetch along the motion).
    void focus(glm::dvec2 at, glm::dvec2 ahead);
    /// Applies what has arrived to map() and terrain's tables, at most `most` arrivals (0: all),
    /// and returns them (their rects and spans for the GPU copies). Never waits for the network.
    /// Where terrain's tables were built again since the last call (another policy asked for
    /// more), the worker takes a copy, and what had arrived but not been applied goes back to it,
    /// to be measured under them and handed over again as one arrival.
    std::vector<StreamArrival> take(Terrain& terrain, int most = 0);
    /// Blocks until every tile has arrived and was applied (render's one frame, tests).
    std::vector<StreamArrival> finish(Terrain& terrain);
    StreamCounts counts() const;

private:
    HeightStream() = default;
    void run();
    int nextTile() const;
    /// Under mMutex: every tile fetched, measured on every level and taken by the frames.
    bool settled() const;
    TexelRect rectOf(int tile) const;
    /// The worker's: one tile read and scaled, voids kept at the worker map's heights.
    StreamTile fetch(int tile);
    /// The worker's: its tables measured again over `rects` below mDeferFrom and left to
    /// measureDeferred() above, and the entries that changed, into `a`.
    void measureInto(StreamArrival& a, const std::vector<TexelRect>& rects);
    /// The worker's: the levels from mDeferFrom up over the tiles since the last time, into `a`.
    void measureDeferred(StreamArrival& a);
    void copySpans(StreamArrival& a, const TexelRect& rect, TreeLevels levels);
    /// Under mMutex: `a` to the frames, or back to be measured again where tables were posted
    /// after the ones it was measured under.
    void handOver(StreamArrival a, std::uint64_t measuredUnder);

    Heightmap mMap;       // the frames'
    Heightmap mWorkMap;   // the worker's: ahead of mMap by the arrivals not yet taken
    std::vector<std::string> mWarnings;
    HeightmapOptions mOptions;
    raster::WindowReader mReader;  // the worker's once started
    glm::ivec2 mTiles{0};
    PatchTree mTree;
    std::optional<ErrorBounds> mWorkBounds;  // the worker's copy of the tables
    std::optional<RingPatterns> mRings;
    int mSyncedVersion = -1;  // the frames' Terrain::boundsVersion() last posted (or started with)
    int mDeferFrom = 0;       // the first tree level whose patches exceed kStreamTileSide
    std::optional<TexelRect> mDeferred;  // the worker's: the tiles' bounding rect since the last measureDeferred()
    int mDeferredTiles = 0;

    mutable std::mutex mMutex;
    std::condition_variable mWake, mArrived;
    std::deque<StreamArrival> mReady;
    std::vector<StreamTile> mReturned;  // to measure again under tables posted since
    std::shared_ptr<const ErrorBounds> mPostedBounds;  // tables take() posted, for the worker to copy
    std::optional<RingPatterns> mPostedRings;
    std::uint64_t mPosted = 0, mAdopted = 0;
    std::vector<char> mFetched;  // per tile: taken by the worker
    glm::dvec2 mAhead{0.0};
    bool mStop = false;
    int mBusy = 0;  // the worker's fetches and measures under way
    bool mDeferredWaiting = false;  // mDeferred holds tiles (set under mMutex)
    StreamCounts mCounts;
    std::thread mWorker;
};

}  // namespace tessera::terrain
