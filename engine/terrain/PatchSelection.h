// Which patches of a PatchTree a frame draws: from the coarsest down, a patch whose levels stay at
// or below a split level and which costs no more than its four children would (triangles, and a
// fixed cost per drawn patch), neighbours within one level of each other (a restricted quadtree, as
// in Pajarola 1998 and the CDLOD / Dupuy terrain demos), and the level of every 2:1 join chosen
// once here, so the patches on both sides read the same number; error-bounded patches that the
// joins would leave without a verified level split too. The control shader picks every other level.
#pragma once

#include <vector>

#include "engine/terrain/LodPolicy.h"

namespace tessera::terrain {

/// Every base patch, no joins: the fixed grid (uniform LOD, or a one-level tree).
std::vector<PatchNode> basePatches(const PatchTree& tree);

/// The frame's patches, in draw order: level after level from the coarsest, row-major in each.
/// coarse: per base patch, nonzero where it must not be drawn itself (its heights are not
/// resident: render::HeightResidency), so that a level-1 patch over it is drawn instead; only
/// base patches under complete level-1 patches, all four of such a patch alike. A level-1 patch
/// the balance would split over them stays, its joins clamped to the largest drawable level.
std::vector<PatchNode> selectPatches(const PatchTree& tree, const LevelPicker& picker, const std::vector<char>* coarse = nullptr);

}  // namespace tessera::terrain
