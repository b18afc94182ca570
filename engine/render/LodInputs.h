// The per-frame inputs of LOD, shared by the control shader's uniforms and the CPU twin
// (terrain::LevelPicker, terrain::computeLevels): the same parameters and spaces for both.
#pragma once

#include "engine/math/Camera.h"
#include "engine/render/TerrainSettings.h"
#include "engine/terrain/LodPolicy.h"

namespace tessera::render {

/// The policy's parameters for a frame of `camera` and `settings` on a driver whose largest
/// tessellation level is maxTessLevel.
terrain::LodParams lodParams(const math::Camera& camera, const TerrainSettings& settings, int maxTessLevel);
/// The spaces the frame is drawn in (camera-relative unless settings.cameraRelative is false).
/// The terrain's model space to the shaders' world (camera-relative unless the settings ask for
/// the true world), in double: objects compose under it before rounding.
glm::dmat4 modelToShaderWorld(const math::Camera& camera, const TerrainSettings& settings);
terrain::LodView lodView(const math::Camera& camera, const TerrainSettings& settings);

}  // namespace tessera::render
