// The draped imagery on the GPU (shaders/terrain/imagery.glsl): one RGBA8 texture with its full
// mip chain, sampled trilinearly (anisotropically where the context offers it) and clamped.
#pragma once

#include <cstdint>
#include <string_view>

#include <glm/vec2.hpp>

#include "engine/gl/GlObject.h"
#include "engine/raster/Imagery.h"

namespace tessera::render {

/// The unit the terrain's fragment stage reads the imagery from: clear of the heights (0), the
/// pyramid (1) and the tables (2 on).
inline constexpr unsigned kImageryUnit = 15;

/// The bytes of an RGBA8 image of `size` and every mip level below it.
std::int64_t imageryBytes(glm::ivec2 size);

gl::Texture uploadImagery(const raster::Imagery& imagery, std::string_view label);

}  // namespace tessera::render
