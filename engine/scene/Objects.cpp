// Object placement through the matrix stack.
#include "engine/scene/Objects.h"

#include <glm/trigonometric.hpp>

#include "engine/math/MatrixStack.h"

namespace tessera::scene {
namespace {

void place(const SceneObject& o, double seconds, const terrain::Heightmap& ground, math::MatrixStack& stack,
           std::vector<render::PlacedObject>& out) {
    stack.push();
    glm::dvec3 t = o.translate;
    if (o.onGround) t.y += ground.heightAt(t.x, t.z) + o.scale.y;
    stack.translate(t);
    const double degrees = o.degrees + o.spinDegreesPerSecond * seconds;
    if (degrees != 0.0) stack.rotate(glm::radians(degrees), o.axis);
    stack.scale(o.scale);
    out.push_back({o.mesh, stack.top(), o.colour});
    for (const SceneObject& child : o.children) place(child, seconds, ground, stack, out);
    stack.pop();
}

}  // namespace

std::vector<render::PlacedObject> placeObjects(const std::vector<SceneObject>& objects, double seconds,
                                               const terrain::Heightmap& ground) {
    std::vector<render::PlacedObject> out;
    math::MatrixStack stack;
    for (const SceneObject& o : objects) place(o, seconds, ground, stack, out);
    return out;
}

}  // namespace tessera::scene
