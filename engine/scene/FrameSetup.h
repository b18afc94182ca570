// One frame setup for every command: the camera and the render settings a scene describes over
// its map, so that render, fly, bench and plan draw the same frame from the same scene (a command
// line is made a scene first, with the scene's defaults).
#pragma once

#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "engine/math/Camera.h"
#include "engine/render/TerrainSettings.h"
#include "engine/scene/Scene.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::scene {

/// Where the terrain's model origin lies in the world: the scene's world_offset, else where a
/// projected map's georeferencing puts it (Heightmap::placement()).
glm::dvec3 worldOffsetOf(const Scene& sc, const terrain::Heightmap& map);

/// The frame's camera in the world for an eye and target in model space (the world offset is
/// added): the scene's fov, up and aspect from `aspect`; its near, far and depth mode where it
/// gives them. Without near/far, far reaches the whole terrain (terrain::reachWholeTerrain()), near
/// follows the eye's clearance (terrain::clearanceNear(), at most the overview's near and, with
/// particles, a hundredth of their cube's side, so that they are drawn over any map), and the
/// depth is reversed-Z (32-bit float, which that near needs far off) unless the scene names one.
/// effects: the frame's (a flight toggles them), the scene's by default.
math::CameraDesc frameCamera(const Scene& sc, const terrain::Heightmap& map, double aspect, const glm::dvec3& eye,
                             const glm::dvec3& target, const glm::dvec3& worldOffset, std::optional<std::uint32_t> effects = {});
/// frameCamera() at the scene's eye and target, else the overview's.
math::CameraDesc frameCamera(const Scene& sc, const terrain::Heightmap& map, double aspect, const glm::dvec3& worldOffset);

/// The frame's render settings: the scene's key, knob, triangle budget, wireframe, effect
/// parameters and objects at `time` seconds, the north-west light, the terrain at `worldOffset`,
/// LOD for `viewportHeight` pixels.
render::TerrainSettings frameSettings(const Scene& sc, const terrain::Heightmap& map, const glm::dvec3& worldOffset,
                                      int viewportHeight, double time);

}  // namespace tessera::scene
