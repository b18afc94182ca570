// Built-in meshes: a latitude-longitude sphere, a box with a normal per face, a cone with smooth
// sides and a flat base.
#include "engine/render/Meshes.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tessera::render {
namespace {

constexpr std::string_view kMeshNames[] = {TESSERA_MESHES(TESSERA_REGISTRY_NAME)};
constexpr int kSlices = 32, kStacks = 16;
constexpr float kPi = 3.14159265358979f;

void quad(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

Mesh sphere() {
    Mesh m;
    for (int i = 0; i <= kStacks; ++i) {
        const float phi = kPi * float(i) / kStacks;  // from the north pole
        for (int j = 0; j <= kSlices; ++j) {
            const float theta = 2.0f * kPi * float(j) / kSlices;
            const bool pole = i == 0 || i == kStacks;  // exactly, not sin(pi)
            const glm::vec3 p = pole ? glm::vec3(0.0f, i == 0 ? 1.0f : -1.0f, 0.0f)
                                     : glm::vec3(std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta));
            m.vertices.push_back({p, p});
        }
    }
    const auto at = [](int i, int j) { return std::uint32_t(i * (kSlices + 1) + j); };
    for (int i = 0; i < kStacks; ++i)
        for (int j = 0; j < kSlices; ++j) {
            // At the poles a row's vertices coincide: one triangle of the quad has no area.
            if (i != 0) m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
            if (i != kStacks - 1) m.indices.insert(m.indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

Mesh box() {
    Mesh m;
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            glm::vec3 n(0.0f), u(0.0f), v(0.0f);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = 1.0f;
            if (sign < 0.0f) std::swap(u, v);  // keep the winding counter-clockwise from outside
            const auto first = std::uint32_t(m.vertices.size());
            for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
                m.vertices.push_back({n + c.x * u + c.y * v, n});
            quad(m, first, first + 1, first + 2, first + 3);
        }
    return m;
}

Mesh cone() {
    Mesh m;
    // Sides: apex (0, 1, 0) over a unit circle at y = -1; the normal of a side of rise 2 over run 1.
    for (int j = 0; j <= kSlices; ++j) {
        const float theta = 2.0f * kPi * float(j) / kSlices;
        const glm::vec3 rim(std::cos(theta), -1.0f, -std::sin(theta));
        const glm::vec3 n = glm::normalize(glm::vec3(2.0f * rim.x, 1.0f, 2.0f * rim.z));
        m.vertices.push_back({glm::vec3(0.0f, 1.0f, 0.0f), n});
        m.vertices.push_back({rim, n});
    }
    for (int j = 0; j < kSlices; ++j) {
        const auto a = std::uint32_t(2 * j);
        m.indices.insert(m.indices.end(), {a, a + 1, a + 3});
    }
    // The base, facing down.
    const auto centre = std::uint32_t(m.vertices.size());
    m.vertices.push_back({glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(0.0f, -1.0f, 0.0f)});
    for (int j = 0; j <= kSlices; ++j) {
        const float theta = 2.0f * kPi * float(j) / kSlices;
        m.vertices.push_back({glm::vec3(std::cos(theta), -1.0f, -std::sin(theta)), glm::vec3(0.0f, -1.0f, 0.0f)});
    }
    for (int j = 0; j < kSlices; ++j) m.indices.insert(m.indices.end(), {centre, centre + 2 + std::uint32_t(j), centre + 1 + std::uint32_t(j)});
    return m;
}

}  // namespace

std::string_view meshName(MeshKind mesh) { return kMeshNames[static_cast<std::size_t>(mesh)]; }
std::optional<MeshKind> parseMesh(std::string_view name) { return core::parseNamed<MeshKind>(kMeshNames, name); }
std::string meshNames() { return core::nameList(kMeshNames); }

Mesh makeMesh(MeshKind mesh) {
    switch (mesh) {
        case MeshKind::Sphere: return sphere();
        case MeshKind::Box: return box();
        case MeshKind::Cone: return cone();
    }
    return sphere();
}

std::vector<MeshKind> meshesOf(const std::vector<PlacedObject>& objects) {
    std::vector<MeshKind> kinds;
    for (int k = 0; k < kMeshCount; ++k)
        if (std::any_of(objects.begin(), objects.end(), [k](const PlacedObject& o) { return int(o.mesh) == k; }))
            kinds.push_back(MeshKind(k));
    return kinds;
}

std::int64_t meshBytes(MeshKind mesh) {
    const Mesh m = makeMesh(mesh);
    return std::int64_t(m.vertices.size() * sizeof(MeshVertex) + m.indices.size() * sizeof(std::uint32_t));
}

}  // namespace tessera::render
