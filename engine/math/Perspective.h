// The lecture's perspective matrix for a camera looking down +z, mapping z=near to NDC -1 and z=far
// to +1, and the reversed-Z one beside it.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace tessera::math {

/// [[1/(ar*tan(a/2)),0,0,0],[0,1/tan(a/2),0,0],[0,0,(-N-F)/(N-F),2FN/(N-F)],[0,0,1,0]];
/// fovY in radians. Inputs must be valid (see Camera::create, which checks them).
glm::mat4 perspective(float fovY, float aspect, float near, float far);

/// Classic: the lecture's matrix, depth -1..1 (GL_NEGATIVE_ONE_TO_ONE), GL_LESS, cleared to 1.
/// ReversedZ: depth 1 at near to 0 at far (GL_ZERO_TO_ONE), GL_GREATER, cleared to 0, a 32-bit
/// float depth buffer: float's dense values near 0 then meet the 1/z crowding at distance.
enum class DepthMode { Classic, ReversedZ };

/// Same x and y rows as perspective(); z_ndc = N (F - z) / (z (F - N)): near maps to 1, far to 0.
glm::mat4 perspectiveReversedZ(float fovY, float aspect, float near, float far);

/// The depth a frame is cleared to: the far plane's.
inline float farDepth(DepthMode mode) { return mode == DepthMode::ReversedZ ? 0.0f : 1.0f; }

/// Pixels per metre at distance 1 for a viewport this many pixels high: height / (2 tan(fovY/2)).
/// Projects a length to pixels at a distance (the projected-size LOD policies and error measures).
double focalPixels(double viewportHeight, double fovYDegrees);

/// Inverse transpose of the upper 3x3: carries normals through a non-uniform scale.
glm::mat3 normalMatrix(const glm::mat4& modelToWorld);

}  // namespace tessera::math
