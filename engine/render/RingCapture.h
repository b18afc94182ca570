// Captures this driver's transition rings (terrain::RingPatterns) by transform feedback: one
// patch per (edge, outer, inner) with the other edges at the inner level, equal spacing; and by
// the same means the data's mesh (terrain::DataMesh), each base patch size at a segment per texel.
#pragma once

#include <array>
#include <vector>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/terrain/DataMesh.h"
#include "engine/terrain/RingPatterns.h"

namespace tessera::render {

/// Inner levels 1..maxInner, outer levels within terrain::kRingBand of each, up to the driver's
/// maximum level; and the (outer, inner) pairs of `wide` outside that band (RingPatterns::widePairs).
core::Result<terrain::RingPatterns> captureRingPatterns(const gl::ContextInfo& info, int maxInner,
                                                        const std::vector<std::array<int, 2>>& wide = {});

/// The data's mesh of `map` in base patches of `patchTexels`, each size's cell diagonals as this
/// driver draws it at a segment per texel; refused where a patch is wider than the driver's
/// largest level.
core::Result<terrain::DataMesh> captureDataMesh(const gl::ContextInfo& info, const terrain::Heightmap& map, int patchTexels);

}  // namespace tessera::render
