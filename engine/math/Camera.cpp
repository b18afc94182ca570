// Camera validation and the look-at matrix.
#include "engine/math/Camera.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/math/Perspective.h"

namespace tessera::math {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

core::Error invalid(const std::string& what) {
    return core::makeError(core::ErrorCode::InvalidCamera, "Camera::create(): " + what);
}

}  // namespace

glm::dmat4 lookAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
    const glm::dvec3 f = glm::normalize(target - eye);
    const glm::dvec3 r = glm::normalize(glm::cross(f, up));
    const glm::dvec3 u = glm::cross(r, f);
    glm::dmat4 m(1.0);
    for (int i = 0; i < 3; ++i) {
        m[i][0] = r[i];
        m[i][1] = u[i];
        m[i][2] = f[i];
    }
    m[3][0] = -glm::dot(r, eye);
    m[3][1] = -glm::dot(u, eye);
    m[3][2] = -glm::dot(f, eye);
    return m;
}

core::Result<Camera> Camera::create(const CameraDesc& d) {
    if (!finite(d.eye)) return invalid("eye is not finite");
    if (!finite(d.target)) return invalid("target is not finite");
    if (!finite(d.up) || glm::length(d.up) == 0.0) return invalid("up vector is zero or not finite");
    if (!(d.fovYDegrees > 0.0 && d.fovYDegrees < 180.0))
        return invalid("fov " + std::to_string(d.fovYDegrees) + " is outside (0, 180) degrees");
    if (!(d.aspect > 0.0) || !std::isfinite(d.aspect))
        return invalid("aspect " + std::to_string(d.aspect) + " must be positive and finite");
    if (!(d.near > 0.0) || !std::isfinite(d.near))
        return invalid("near " + std::to_string(d.near) + " must be positive and finite");
    if (!(d.far > d.near) || !std::isfinite(d.far))
        return invalid("far " + std::to_string(d.far) + " must be finite and greater than near " +
                       std::to_string(d.near));
    const glm::dvec3 view = d.target - d.eye;
    const double viewLength = glm::length(view);
    if (!(viewLength > 0.0)) return invalid("eye and target are the same point");
    // sin of the angle between up and view below 1e-6: the right vector would be noise.
    const double sinAngle = glm::length(glm::cross(view / viewLength, glm::normalize(d.up)));
    if (!(sinAngle > 1e-6)) return invalid("up vector is parallel to the view direction");

    Camera camera;
    camera.mDesc = d;
    camera.mWorldToCamera = glm::mat4(lookAt(d.eye, d.target, d.up));
    camera.mCameraToScreen = perspective(static_cast<float>(glm::radians(d.fovYDegrees)),
                                         static_cast<float>(d.aspect), static_cast<float>(d.near),
                                         static_cast<float>(d.far));
    return camera;
}

}  // namespace tessera::math
