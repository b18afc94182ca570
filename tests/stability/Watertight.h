// The shared-edge check on captured vertices, for any terrain: one frame with vertex and level
// capture, then every shared edge compared bit for bit between its two patches.
#pragma once

#include <string>

#include "engine/math/Camera.h"
#include "engine/render/TerrainRenderer.h"

namespace tessera::test {

/// Draws `s` (with kEffectVertexCapture and kEffectLevelCapture added, Phong, true-world
/// coordinates) and adds a failure for each edge whose vertices differ between its two patches,
/// each shared side without segments + 1 distinct vertices (fractional spacing may merge up to 2: the
/// two short segments of a level just above a step can round to zero length in the
/// tessellator's fixed point), and each normal not finite and of unit length.
void expectWatertight(render::TerrainRenderer& renderer, const math::Camera& camera, render::TerrainSettings s,
                      const std::string& where);

}  // namespace tessera::test
