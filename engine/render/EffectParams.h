// The parameters of the surface effects (materials take none): a scene's [contours], [fog] and
// [edges] tables, read only by the effect that names them.
#pragma once

#include <glm/vec3.hpp>

namespace tessera::render {

struct EffectParams {
    /// Contour lines every `contourInterval` metres of height, `contourWidthPx` pixels wide.
    /// prefilter false point-samples them (the antialiasing test's foil).
    float contourInterval = 100.0f;
    float contourWidthPx = 1.5f;
    bool contourPrefilter = true;
    /// Height fog: density (per metre) at sea level falling off by exp(-fogFalloff * height).
    float fogDensity = 1e-4f;
    float fogFalloff = 1e-3f;
    glm::vec3 fogColour{0.62f, 0.74f, 0.86f};
    /// Edges: a crease where the surface's normal turns by more than this across `edgeWidthPx`
    /// pixels; silhouettes where it ends or steps to another surface.
    float edgeCreaseDegrees = 35.0f;
    int edgeWidthPx = 1;
};

}  // namespace tessera::render
