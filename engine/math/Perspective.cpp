// The lecture's perspective matrix, written out element by element (glm is column-major: m[col][row]).
#include "engine/math/Perspective.h"

#include <cmath>

#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

namespace tessera::math {

glm::mat4 perspective(float fovY, float aspect, float near, float far) {
    const float tanHalf = std::tan(fovY / 2.0f);
    glm::mat4 m(0.0f);
    m[0][0] = 1.0f / (aspect * tanHalf);
    m[1][1] = 1.0f / tanHalf;
    m[2][2] = (-near - far) / (near - far);
    m[3][2] = 2.0f * far * near / (near - far);
    m[2][3] = 1.0f;
    return m;
}

glm::mat4 perspectiveReversedZ(float fovY, float aspect, float near, float far) {
    glm::mat4 m = perspective(fovY, aspect, near, far);
    m[2][2] = near / (near - far);
    m[3][2] = far * near / (far - near);
    return m;
}

double focalPixels(double viewportHeight, double fovYDegrees) {
    return viewportHeight / (2.0 * std::tan(glm::radians(fovYDegrees) / 2.0));
}

glm::mat3 normalMatrix(const glm::mat4& modelToWorld) {
    return glm::transpose(glm::inverse(glm::mat3(modelToWorld)));
}

}  // namespace tessera::math
