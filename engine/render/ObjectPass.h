// Scene objects' draw: the meshes a frame's objects use, in one buffer (vertices, then indices),
// and a draw call per object through shaders/objects/object.glsl.
#pragma once

#include <array>
#include <vector>

#include <glm/mat4x4.hpp>

#include "engine/gl/GlObject.h"
#include "engine/gl/Program.h"
#include "engine/render/Meshes.h"

namespace tessera::render {

class ObjectPass {
public:
    /// Uploads `meshes` (each once).
    static ObjectPass create(const std::vector<MeshKind>& meshes);
    /// Whether it holds every mesh of `objects`.
    bool holds(const std::vector<PlacedObject>& objects) const;
    /// Draws each object with `p` (bound, its frame uniforms set): its modelToWorld is
    /// `modelToWorld` (the terrain's, to the shaders' world, in double) times the object's.
    void draw(const gl::Program& p, const std::vector<PlacedObject>& objects, const glm::dmat4& modelToWorld) const;

private:
    struct Range {
        GLint baseVertex = -1;  // -1: not uploaded
        GLsizei count = 0;
        std::size_t indexOffset = 0;  // bytes into the buffer
    };
    gl::Buffer mData;
    gl::VertexArray mVao;
    std::array<Range, kMeshCount> mRanges{};
};

}  // namespace tessera::render
