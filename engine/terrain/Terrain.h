// One map as the LOD sees it: the heightmap, its patch tree and the bounds built over them on
// first need. The terrain pass (render::TerrainRenderer) draws it and the CPU twin reads it, so
// both select and level the same patches from the same data.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "engine/core/Result.h"
#include "engine/terrain/ErrorBounds.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/PatchTree.h"

namespace tessera::terrain {

class Terrain {
public:
    /// A tree of `levels` patch sizes from patchTexels up (1: the fixed grid; 0: as many as fit),
    /// its error tables sized for `maxSegments` per edge (GL_MAX_TESS_GEN_LEVEL) and measured
    /// against `reference`. The map must outlive the terrain.
    static core::Result<Terrain> create(const Heightmap& map, int patchTexels, int levels, int maxSegments,
                                        ErrorReference reference = ErrorReference::Data);

    const Heightmap& heightmap() const { return *mMap; }
    const PatchTree& tree() const { return mTree; }
    int maxSegments() const { return mMaxSegments; }
    ErrorReference reference() const { return mReference; }

    /// The patch bounds (culling, the world-position check), unless the tables exist already.
    const ErrorBounds& patchBounds();
    /// The error tables with the patch bounds (error-bounded LOD) and every window bound, built on
    /// all cores the first time.
    const ErrorBounds& errorTables();
    /// What error-bounded frames of `lod` read: the tables as they are where they have exact rings
    /// and lod is equally spaced, else errorTables().
    const ErrorBounds& errorTables(const LodParams& lod);
    /// Adds the driver's transition rings to the tables (equal spacing reads them), building the
    /// tables with them, but the window bounds on the levels with rings, where there are none yet.
    void addRings(const RingPatterns& rings);
    /// The ring patterns the tables were measured with (addRings()); null before.
    const RingPatterns* rings() const { return mRings ? &*mRings : nullptr; }
    /// Entries measured elsewhere on the same map and tables (HeightStream's worker), written in;
    /// the version stays: whoever copies the tables to the GPU copies these spans too.
    void applyEntries(const std::vector<TableSpan>& spans, const std::vector<std::vector<float>>& values);
    /// Null until a frame or a caller asked for them.
    const ErrorBounds* bounds() const { return mBounds.get(); }
    /// The same, held for a reader on another thread (HeightStream's worker copies them there):
    /// while it holds them, a change here goes to a copy of its own.
    std::shared_ptr<const ErrorBounds> sharedBounds() const { return mBounds; }
    /// Changes whenever the bounds do, so a GPU copy knows to upload them again.
    int boundsVersion() const { return mBoundsVersion; }

    /// The patches a frame of `lod` and `view` draws, in draw order (building what it reads);
    /// coarse: base patches it may not draw (selectPatches()).
    std::vector<PatchNode> select(const LodParams& lod, const LodView& view, const std::vector<char>* coarse = nullptr);
    /// The control shader's levels for each of `drawn`, from the bounds built so far.
    std::vector<QuadLevels> levels(const std::vector<PatchNode>& drawn, const LodParams& lod, const LodView& view) const;

    /// A frame as the CPU twin sees it: the patches select() draws, their levels, and the
    /// triangles the tessellator makes of them (PrimitiveCount.h).
    struct Frame {
        std::vector<PatchNode> drawn;
        std::vector<QuadLevels> levels;
        std::int64_t triangles = 0;
    };
    /// select() and levels() through one LevelPicker, which finds each edge's level once for both.
    Frame frame(const LodParams& lod, const LodView& view, const std::vector<char>* coarse = nullptr);

private:
    /// Whether a frame of `lod` draws the base grid (one patch size, or uniform LOD) without selecting.
    bool drawsBaseGrid(const LodParams& lod) const;
    /// What a frame of `lod` selects and levels by: the error tables, the patch bounds (culling) or nothing.
    const ErrorBounds* boundsFor(const LodParams& lod);
    /// Runs a step that builds or extends mBounds and keeps its peak memory (ErrorBounds::peakBytes).
    void preprocess(const std::function<void()>& step);

    const Heightmap* mMap = nullptr;
    PatchTree mTree;
    int mMaxSegments = 0;
    ErrorReference mReference = ErrorReference::Data;
    /// The bounds, to be changed in place: a copy first where sharedBounds() lent them.
    ErrorBounds& writableBounds();

    std::shared_ptr<ErrorBounds> mBounds;
    std::optional<RingPatterns> mRings;
    int mBoundsVersion = 0;
};

}  // namespace tessera::terrain
