// LOD inputs of a frame.
#include "engine/render/LodInputs.h"

#include <cmath>

#include <glm/ext/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "engine/math/Perspective.h"

namespace tessera::render {

terrain::LodParams lodParams(const math::Camera& camera, const TerrainSettings& s, int maxTessLevel) {
    terrain::LodParams p;
    p.policy = s.key.policy;
    p.knob = s.knob;
    p.maxLevel = static_cast<float>(maxTessLevel);
    const math::Camera& lod = s.lodCamera ? *s.lodCamera : camera;
    p.focalPx = static_cast<float>(math::focalPixels(s.viewportHeight, lod.desc().fovYDegrees));
    p.cornerSecant = std::sqrt(terrain::offAxisFactor(lod.desc().fovYDegrees, lod.desc().aspect));
    p.spacing = s.key.spacing;
    p.cull = s.key.effects & kEffectCulling;
    return p;
}

glm::dmat4 modelToShaderWorld(const math::Camera& camera, const TerrainSettings& s) {
    // Composed in double, rounded to float last: magnitudes are those of the view, not the world.
    return s.cameraRelative ? glm::translate(glm::dmat4(1.0), -camera.desc().eye) * s.modelToWorld : s.modelToWorld;
}

terrain::LodView lodView(const math::Camera& camera, const TerrainSettings& s) {
    const math::Camera& lod = s.lodCamera ? *s.lodCamera : camera;
    const glm::dvec3 eye = camera.desc().eye, lodEye = lod.desc().eye;
    terrain::LodView v;
    if (s.cameraRelative) {
        v.origin = eye;
        v.modelToWorld = glm::mat4(modelToShaderWorld(camera, s));
        v.worldToCamera = camera.eyeToCamera();
        v.worldToClip = glm::mat4(glm::dmat4(lod.cameraToClassicClip()) * lod.worldToCameraD() *
                                  glm::translate(glm::dmat4(1.0), eye));
    } else {
        v.modelToWorld = glm::mat4(modelToShaderWorld(camera, s));
        v.worldToCamera = camera.worldToCamera();
        v.worldToClip = lod.cameraToClassicClip() * lod.worldToCamera();
    }
    v.drawEye = glm::vec3(eye - v.origin);
    v.cameraToScreen = camera.cameraToScreen();
    v.reversedZ = camera.desc().depth == math::DepthMode::ReversedZ;
    v.cameraWorld = glm::vec3(lodEye - v.origin);
    v.cameraModel = glm::vec3(glm::inverse(s.modelToWorld) * glm::dvec4(lodEye, 1.0));
    v.forwardModel = glm::vec3(glm::normalize(glm::inverse(s.modelToWorld) * glm::dvec4(lod.desc().target - lodEye, 0.0)));
    v.modelToClip = glm::mat4(glm::dmat4(lod.cameraToClassicClip()) * lod.worldToCameraD() * s.modelToWorld);
    return v;
}

}  // namespace tessera::render
