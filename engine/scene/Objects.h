// A scene's objects: built-in meshes in a tree ([[objects]] tables and their `children`), each
// placed relative to its parent by translate * rotate * scale, composed through the matrix stack
// in double into the terrain's model space (the lecture's renderLevel, as data).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "engine/render/Meshes.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::scene {

struct SceneObject {
    render::MeshKind mesh = render::MeshKind::Sphere;
    glm::dvec3 translate{0.0};
    glm::dvec3 axis{0.0, 1.0, 0.0};
    double degrees = 0.0;  // about axis, plus spin per second of the frame's time
    double spinDegreesPerSecond = 0.0;
    glm::dvec3 scale{1.0};
    glm::vec3 colour{0.8f};
    /// Top level only: standing with the unit mesh's base (y = -1, scaled) on the terrain's
    /// bilinear height under translate's x and z; translate's y is then the height above it.
    bool onGround = false;
    std::vector<SceneObject> children;
};

/// Every object at `seconds`, parents before children.
std::vector<render::PlacedObject> placeObjects(const std::vector<SceneObject>& objects, double seconds,
                                               const terrain::Heightmap& ground);

}  // namespace tessera::scene
