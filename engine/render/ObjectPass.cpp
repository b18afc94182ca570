// Scene objects: upload and draw calls.
#include "engine/render/ObjectPass.h"

#include <algorithm>
#include <cstdint>

#include "engine/math/Perspective.h"

namespace tessera::render {

ObjectPass ObjectPass::create(const std::vector<MeshKind>& meshes) {
    ObjectPass pass;
    std::vector<MeshVertex> vertices;
    std::vector<std::uint32_t> indices;
    for (MeshKind kind : meshes) {
        const Mesh m = makeMesh(kind);
        Range& r = pass.mRanges[std::size_t(kind)];
        r.baseVertex = GLint(vertices.size());
        r.count = GLsizei(m.indices.size());
        r.indexOffset = indices.size() * sizeof(std::uint32_t);
        vertices.insert(vertices.end(), m.vertices.begin(), m.vertices.end());
        indices.insert(indices.end(), m.indices.begin(), m.indices.end());
    }
    const std::size_t vertexBytes = vertices.size() * sizeof(MeshVertex);
    for (Range& r : pass.mRanges) r.indexOffset += vertexBytes;
    std::vector<std::uint8_t> data(vertexBytes + indices.size() * sizeof(std::uint32_t));
    std::copy_n(reinterpret_cast<const std::uint8_t*>(vertices.data()), vertexBytes, data.begin());
    std::copy_n(reinterpret_cast<const std::uint8_t*>(indices.data()), data.size() - vertexBytes, data.begin() + std::ptrdiff_t(vertexBytes));
    pass.mData = gl::Buffer::create("object meshes");
    glNamedBufferStorage(pass.mData.id(), GLsizeiptr(data.size()), data.data(), 0);
    pass.mVao = gl::VertexArray::create("object meshes");
    glVertexArrayVertexBuffer(pass.mVao.id(), 0, pass.mData.id(), 0, sizeof(MeshVertex));
    for (GLuint a = 0; a < 2; ++a) {
        glEnableVertexArrayAttrib(pass.mVao.id(), a);
        glVertexArrayAttribFormat(pass.mVao.id(), a, 3, GL_FLOAT, GL_FALSE, a * sizeof(glm::vec3));
        glVertexArrayAttribBinding(pass.mVao.id(), a, 0);
    }
    glVertexArrayElementBuffer(pass.mVao.id(), pass.mData.id());
    return pass;
}

bool ObjectPass::holds(const std::vector<PlacedObject>& objects) const {
    return std::all_of(objects.begin(), objects.end(),
                       [this](const PlacedObject& o) { return mRanges[std::size_t(o.mesh)].baseVertex >= 0; });
}

void ObjectPass::draw(const gl::Program& p, const std::vector<PlacedObject>& objects, const glm::dmat4& modelToWorld) const {
    glBindVertexArray(mVao.id());
    for (const PlacedObject& o : objects) {
        const Range& r = mRanges[std::size_t(o.mesh)];
        // Composed in double and rounded last: camera-relative, so small wherever the object is.
        const glm::dmat4 m = modelToWorld * o.model;
        p.set("u_modelToWorld", glm::mat4(m));
        p.set("u_normalMatrix", math::normalMatrix(glm::mat4(m)));
        p.set("u_colour", o.colour);
        glDrawElementsBaseVertex(GL_TRIANGLES, r.count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(r.indexOffset),
                                 r.baseVertex);
    }
}

}  // namespace tessera::render
