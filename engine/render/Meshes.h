// The built-in meshes scene objects draw (a registry: sphere, box, cone), each a unit mesh in
// [-1, 1]^3 whose base is at y = -1 (what an object standing on the ground stands on), and an
// object as the frame draws it: its mesh, its matrix to the terrain's model space, its colour.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/core/Names.h"

namespace tessera::render {

#define TESSERA_MESHES(X) \
    X(Sphere, "sphere")   \
    X(Box, "box")         \
    X(Cone, "cone")

enum class MeshKind { TESSERA_MESHES(TESSERA_REGISTRY_ENUMERATOR) };
inline constexpr int kMeshCount = 0 TESSERA_MESHES(TESSERA_REGISTRY_COUNT);
std::string_view meshName(MeshKind mesh);
std::optional<MeshKind> parseMesh(std::string_view name);
/// "sphere, box or cone".
std::string meshNames();

struct MeshVertex {
    glm::vec3 position, normal;
};

struct Mesh {
    std::vector<MeshVertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
};

Mesh makeMesh(MeshKind mesh);
/// Its vertices and indices in bytes, as uploaded.
std::int64_t meshBytes(MeshKind mesh);

struct PlacedObject {
    MeshKind mesh = MeshKind::Sphere;
    glm::dmat4 model{1.0};  // unit mesh to the terrain's model space (composed in double)
    glm::vec3 colour{0.8f};
};

/// The distinct meshes of `objects`, in registry order.
std::vector<MeshKind> meshesOf(const std::vector<PlacedObject>& objects);

}  // namespace tessera::render
