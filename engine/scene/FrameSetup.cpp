// The frame a scene describes.
#include "engine/scene/FrameSetup.h"

#include <limits>

#include <glm/ext/matrix_transform.hpp>

#include "engine/terrain/OverviewCamera.h"

namespace tessera::scene {

glm::dvec3 worldOffsetOf(const Scene& sc, const terrain::Heightmap& map) { return sc.worldOffset ? *sc.worldOffset : map.placement(); }

math::CameraDesc frameCamera(const Scene& sc, const terrain::Heightmap& map, double aspect, const glm::dvec3& eye,
                             const glm::dvec3& target, const glm::dvec3& worldOffset, std::optional<std::uint32_t> effects) {
    const bool particles = effects.value_or(sc.key.effects) & render::kEffectParticles;
    const double mostNear = particles ? double(sc.params.particles.volume) * 0.01 : std::numeric_limits<double>::infinity();
    math::CameraDesc d = terrain::viewCamera(map, aspect, sc.camera.fovYDegrees, eye, target, mostNear);
    d.up = sc.camera.up;
    d.depth = sc.depthSet || sc.nearFarSet ? sc.camera.depth : math::DepthMode::ReversedZ;
    if (sc.nearFarSet) {
        d.near = sc.camera.near;
        d.far = sc.camera.far;
    }
    d.eye += worldOffset;
    d.target += worldOffset;
    return d;
}

math::CameraDesc frameCamera(const Scene& sc, const terrain::Heightmap& map, double aspect, const glm::dvec3& worldOffset) {
    const math::CameraDesc o = terrain::overviewCamera(map, aspect, sc.camera.fovYDegrees);
    return frameCamera(sc, map, aspect, sc.eye.value_or(o.eye), sc.target.value_or(o.target), worldOffset);
}

render::TerrainSettings frameSettings(const Scene& sc, const terrain::Heightmap& map, const glm::dvec3& worldOffset,
                                      int viewportHeight, double time) {
    render::TerrainSettings s;
    s.key = sc.key;
    if (!sc.imagery.empty()) s.key.effects |= render::kEffectImagery;
    s.knob = sc.knob;
    s.triangleBudget = sc.triangleBudget;
    s.viewportHeight = viewportHeight;
    s.wireframeOverlay = sc.wireframe;
    s.params = sc.params;
    s.objects = placeObjects(sc.objects, time, map);
    s.modelToWorld = glm::translate(glm::dmat4(1.0), worldOffset);
    s.shading.lightPosition = glm::dvec3(terrain::northWestLight(map)) + worldOffset;
    return s;
}

}  // namespace tessera::scene
