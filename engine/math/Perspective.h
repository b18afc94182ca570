// The lecture's perspective matrix for a camera looking down +z, mapping z=near to NDC -1 and z=far to +1.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace tessera::math {

/// [[1/(ar*tan(a/2)),0,0,0],[0,1/tan(a/2),0,0],[0,0,(-N-F)/(N-F),2FN/(N-F)],[0,0,1,0]];
/// fovY in radians. Inputs must be valid (see Camera::create, which checks them).
glm::mat4 perspective(float fovY, float aspect, float near, float far);

/// Pixels per metre at distance 1 for a viewport this many pixels high: height / (2 tan(fovY/2)).
/// Projects a length to pixels at a distance (the projected-size LOD policies and error measures).
double focalPixels(double viewportHeight, double fovYDegrees);

/// Inverse transpose of the upper 3x3: carries normals through a non-uniform scale.
glm::mat3 normalMatrix(const glm::mat4& modelToWorld);

}  // namespace tessera::math
