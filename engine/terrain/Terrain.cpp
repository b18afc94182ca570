// Terrain: the tree and its bounds.
#include "engine/terrain/Terrain.h"

#include <algorithm>
#include <string>

#include "engine/core/ResidentMemory.h"
#include "engine/terrain/PatchSelection.h"
#include "engine/terrain/PrimitiveCount.h"

namespace tessera::terrain {

core::Result<Terrain> Terrain::create(const Heightmap& map, int patchTexels, int levels, int maxSegments, ErrorReference reference) {
    if (patchTexels < 1)
        return core::makeError(core::ErrorCode::InvalidValue,
                               "patch size " + std::to_string(patchTexels) + " texels must be at least 1");
    if (levels < 0 || levels > kMaxPatchLevels)
        return core::makeError(core::ErrorCode::InvalidValue, "patch levels " + std::to_string(levels) +
                                                                  " must be 0 (as many as fit) to " + std::to_string(kMaxPatchLevels));
    Terrain t;
    t.mMap = &map;
    t.mTree = PatchTree::build(map.width(), map.height(), patchTexels, levels);
    t.mMaxSegments = maxSegments;
    t.mReference = reference;
    return t;
}

ErrorBounds& Terrain::writableBounds() {
    if (mBounds.use_count() > 1) mBounds = std::make_shared<ErrorBounds>(*mBounds);
    return *mBounds;
}

void Terrain::preprocess(const std::function<void()>& step) {
    const std::int64_t held = mBounds ? mBounds->bytes() : 0, before = mBounds ? mBounds->peakBytes : 0;
    const core::ResidentPeak peak;
    step();
    const std::int64_t rose = peak.peakAbove();
    mBounds->peakBytes = rose < 0 || before < 0 ? -1 : std::max(before, held + rose);
    ++mBoundsVersion;
}

const ErrorBounds& Terrain::patchBounds() {
    if (!mBounds) preprocess([&] { mBounds = std::make_shared<ErrorBounds>(ErrorBounds::buildPatchBounds(mTree, *mMap)); });
    return *mBounds;
}

const ErrorBounds& Terrain::errorTables() {
    if (!mBounds || !mBounds->hasTables())
        preprocess([&] { mBounds = std::make_shared<ErrorBounds>(ErrorBounds::build(mTree, *mMap, mMaxSegments, 0, nullptr, {}, true, mReference)); });
    else if (mBounds->windowsFrom > 0)
        preprocess([&] { writableBounds().addWindows(mTree, *mMap); });
    return *mBounds;
}

const ErrorBounds& Terrain::errorTables(const LodParams& lod) {
    const bool exact = mBounds && mBounds->exactRings() && lod.spacing == Spacing::Equal;
    return exact ? *mBounds : errorTables();
}

void Terrain::applyEntries(const std::vector<TableSpan>& spans, const std::vector<std::vector<float>>& values) {
    if (!mBounds) return;
    ErrorBounds& bounds = writableBounds();
    for (std::size_t i = 0; i < spans.size(); ++i) {
        ErrorBounds::Table& table = bounds.*(spans[i].table);
        std::copy(values[i].begin(), values[i].end(), table.begin() + std::ptrdiff_t(spans[i].first));
    }
}

void Terrain::addRings(const RingPatterns& rings) {
    mRings = rings;
    if (!mBounds || !mBounds->hasTables())
        preprocess([&] { mBounds = std::make_shared<ErrorBounds>(ErrorBounds::build(mTree, *mMap, mMaxSegments, 0, &rings, {}, true, mReference)); });
    else
        preprocess([&] { writableBounds().addRings(mTree, *mMap, rings); });
}

const ErrorBounds* Terrain::boundsFor(const LodParams& lod) {
    return lod.policy == LodPolicy::ErrorBounded ? &errorTables(lod) : lod.cull ? &patchBounds() : nullptr;
}

bool Terrain::drawsBaseGrid(const LodParams& lod) const { return mTree.levelCount() == 1 || lod.policy == LodPolicy::Uniform; }

std::vector<PatchNode> Terrain::select(const LodParams& lod, const LodView& view, const std::vector<char>* coarse) {
    if (drawsBaseGrid(lod)) return basePatches(mTree);
    return selectPatches(mTree, LevelPicker(mTree, *mMap, lod, view, boundsFor(lod)), coarse);
}

Terrain::Frame Terrain::frame(const LodParams& lod, const LodView& view, const std::vector<char>* coarse) {
    const LevelPicker picker(mTree, *mMap, lod, view, boundsFor(lod));
    Frame f;
    f.drawn = drawsBaseGrid(lod) ? basePatches(mTree) : selectPatches(mTree, picker, coarse);
    f.levels.reserve(f.drawn.size());
    for (const PatchNode& node : f.drawn) f.levels.push_back(picker.levels(node));
    f.triangles = predictTriangles(f.levels, lod.spacing, static_cast<int>(lod.maxLevel));
    return f;
}

std::vector<QuadLevels> Terrain::levels(const std::vector<PatchNode>& drawn, const LodParams& lod, const LodView& view) const {
    return computeLevels(mTree, drawn, *mMap, lod, view, bounds());
}

}  // namespace tessera::terrain
