// What each effect a scene can name costs: the flight's frames drawn alternately without and with
// it, at one LOD configuration, timed like the benchmark's frames (wall until glFinish, GPU query),
// and the memory its plan adds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/Result.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/math/Camera.h"
#include "engine/render/RenderKey.h"
#include "engine/render/TerrainRenderer.h"

namespace tessera::bench {

struct EffectCost {
    std::string name;  // the effect's scene name
    /// Means over the flight's frames of the timed draw without and with the effect; the frames
    /// alternate, so drift in the machine's speed falls on both.
    double wallMsWithout = 0.0, wallMsWith = 0.0;
    double gpuMsWithout = 0.0, gpuMsWith = 0.0;
    std::int64_t bytes = 0;  // the buffers and targets (at the benchmark's size) its plan adds
    /// Particles: how many, each frame with them simulating one step (render::kParticleStep) and
    /// drawing them all; 0 for the other effects.
    std::int64_t particles = 0;
};

/// The public effects, each measured against `base` without it (with it for culling, which the
/// benchmark's frames draw with: then "without" drops it). `timed` is bound and cleared per draw.
core::Result<std::vector<EffectCost>> measureEffectCosts(render::TerrainRenderer& renderer, const gl::OffscreenTarget& timed,
                                                         const std::vector<math::Camera>& cameras,
                                                         const render::TerrainSettings& base,
                                                         const std::vector<render::Effect>& effects, int warmup);

}  // namespace tessera::bench
