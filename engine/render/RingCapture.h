// Captures this driver's transition rings (terrain::RingPatterns) by transform feedback: one
// patch per (edge, outer, inner) with the other edges at the inner level, equal spacing.
#pragma once

#include <array>
#include <vector>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/terrain/RingPatterns.h"

namespace tessera::render {

/// Inner levels 1..maxInner, outer levels within terrain::kRingBand of each, up to the driver's
/// maximum level; and the (outer, inner) pairs of `wide` outside that band (RingPatterns::widePairs).
core::Result<terrain::RingPatterns> captureRingPatterns(const gl::ContextInfo& info, int maxInner,
                                                        const std::vector<std::array<int, 2>>& wide = {});

}  // namespace tessera::render
