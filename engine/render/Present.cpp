// The present pass (shaders/render/present.glsl).
#include "engine/render/Present.h"

namespace tessera::render {

PresentPass PresentPass::create() {
    PresentPass p;
    p.mEmpty = gl::VertexArray::create("present: no attributes");
    return p;
}

core::Status PresentPass::draw(ProgramCache& programs, const gl::OffscreenTarget& frame, int factor) const {
    auto p = programs.fixed({"present", "render/present.glsl", {}, {gl::Stage::Vertex, gl::Stage::Fragment}, {}});
    if (!p) return p.error();
    const GLuint image = frame.colourTexture();
    GLboolean depthTest = GL_FALSE;
    glGetBooleanv(GL_DEPTH_TEST, &depthTest);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(p.value()->id());
    glBindVertexArray(mEmpty.id());
    glBindTextureUnit(0, image);
    p.value()->set("u_image", 0);
    p.value()->set("u_factor", factor);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindTextureUnit(0, 0);
    glBindVertexArray(0);
    glUseProgram(0);
    if (depthTest) glEnable(GL_DEPTH_TEST);
    return core::Ok{};
}

}  // namespace tessera::render
