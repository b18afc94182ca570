// A look-at camera: validated parameters, worldToCamera and cameraToScreen matrices.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/math/Perspective.h"

namespace tessera::math {

struct CameraDesc {
    glm::dvec3 eye{0.0, 0.0, -1.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fovYDegrees = 60.0;
    double aspect = 1.0;
    double near = 0.1;
    double far = 1000.0;
    DepthMode depth = DepthMode::Classic;
};

class Camera {
public:
    /// Checks every value: finite, fov in (0,180), aspect > 0, near > 0, far > near, eye != target.
    /// Refuses with InvalidCamera naming the value. An up vector parallel to the view (looking
    /// straight down) is replaced by the world axis most nearly perpendicular to the view.
    static core::Result<Camera> create(const CameraDesc& desc);

    const CameraDesc& desc() const { return mDesc; }
    glm::vec3 position() const { return glm::vec3(mDesc.eye); }
    /// Camera space: x right, y up, z forward (the view looks down +z, as perspective() expects).
    /// In float: exact only near the world origin (see worldToCameraD()).
    const glm::mat4& worldToCamera() const { return mWorldToCamera; }
    /// The same in double precision, for camera-relative transforms far from the origin.
    const glm::dmat4& worldToCameraD() const { return mWorldToCameraD; }
    /// The rotation part alone: world offsets from the eye to camera space.
    glm::mat4 eyeToCamera() const;
    /// perspective() or perspectiveReversedZ(), as desc().depth says.
    const glm::mat4& cameraToScreen() const { return mCameraToScreen; }
    /// The classic [-1, 1] projection whatever the depth mode (frustum tests in clip space).
    glm::mat4 cameraToClassicClip() const;

private:
    CameraDesc mDesc;
    glm::dmat4 mWorldToCameraD{1.0};
    glm::mat4 mWorldToCamera{1.0f};
    glm::mat4 mCameraToScreen{1.0f};
};

/// Look-at in double precision: rows right, up, forward; eye maps to the origin.
glm::dmat4 lookAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up);

}  // namespace tessera::math
