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
    Camera camera;
    camera.mDesc = d;
    // sin of the angle between up and view below 1e-6: the right vector would be noise, so take
    // the world axis along which the view has the smallest component (z when looking straight down).
    const glm::dvec3 f = view / viewLength;
    if (!(glm::length(glm::cross(f, glm::normalize(d.up))) > 1e-6)) {
        const glm::dvec3 a = glm::abs(f);
        camera.mDesc.up = a.z <= a.x && a.z <= a.y ? glm::dvec3(0, 0, 1)
                          : a.x <= a.y            ? glm::dvec3(1, 0, 0)
                                                  : glm::dvec3(0, 1, 0);
    }
    camera.mWorldToCameraD = lookAt(d.eye, d.target, camera.mDesc.up);
    camera.mWorldToCamera = glm::mat4(camera.mWorldToCameraD);
    const auto fov = static_cast<float>(glm::radians(d.fovYDegrees));
    const auto aspect = static_cast<float>(d.aspect), near = static_cast<float>(d.near), far = static_cast<float>(d.far);
    camera.mCameraToScreen = d.depth == DepthMode::ReversedZ ? perspectiveReversedZ(fov, aspect, near, far)
                                                              : perspective(fov, aspect, near, far);
    return camera;
}

glm::mat4 Camera::eyeToCamera() const {
    glm::dmat4 r = mWorldToCameraD;
    r[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    return glm::mat4(r);
}

glm::mat4 Camera::cameraToClassicClip() const {
    return perspective(static_cast<float>(glm::radians(mDesc.fovYDegrees)), static_cast<float>(mDesc.aspect),
                       static_cast<float>(mDesc.near), static_cast<float>(mDesc.far));
}

}  // namespace tessera::math
