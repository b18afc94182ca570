// Program compilation, linking and uniforms.
#include "engine/gl/Program.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "engine/gl/ShaderSource.h"

namespace tessera::gl {
namespace {

struct StageInfo {
    GLenum type;
    const char* define;
};

StageInfo stageInfo(Stage stage) {
    switch (stage) {
        case Stage::Vertex: return {GL_VERTEX_SHADER, "STAGE_VERTEX"};
        case Stage::TessControl: return {GL_TESS_CONTROL_SHADER, "STAGE_TESS_CONTROL"};
        case Stage::TessEvaluation: return {GL_TESS_EVALUATION_SHADER, "STAGE_TESS_EVALUATION"};
        case Stage::Geometry: return {GL_GEOMETRY_SHADER, "STAGE_GEOMETRY"};
        case Stage::Fragment: return {GL_FRAGMENT_SHADER, "STAGE_FRAGMENT"};
        case Stage::Compute: return {GL_COMPUTE_SHADER, "STAGE_COMPUTE"};
    }
    return {GL_VERTEX_SHADER, "STAGE_VERTEX"};
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& d : v) s += (s.empty() ? "" : ", ") + d;
    return s;
}

template <class Get, class GetLog>
std::string infoLog(GLuint id, Get get, GetLog getLog) {
    GLint length = 0;
    get(id, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    getLog(id, length, nullptr, log.data());
    return log.c_str();
}

}  // namespace

core::Result<Shader> Program::compileStage(const std::string& label, const std::string& file, Stage stage,
                                           const std::vector<std::string>& stageDefines) {
    const StageInfo info = stageInfo(stage);
    std::vector<std::string> defines{info.define};
    defines.insert(defines.end(), stageDefines.begin(), stageDefines.end());
    auto source = loadShaderSource(file, defines);
    if (!source) return source.error();
    Shader shader = Shader::create(label + " " + info.define, info.type);
    const char* text = source.value().text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = infoLog(shader.id(), glGetShaderiv, glGetShaderInfoLog);
        return core::makeError(core::ErrorCode::ShaderFailed, "program '" + label + "': " + info.define +
                                                                  " failed to compile\ndefines: " + joined(defines) + "\n" +
                                                                  source.value().numbered() + "driver log:\n" +
                                                                  source.value().annotateLog(log));
    }
    return shader;
}

core::Result<Program> Program::link(const std::string& label, const std::vector<const Shader*>& shaders,
                                    const std::vector<std::string>& feedbackVaryings) {
    Program program;
    program.mLabel = label;
    program.mProgram = ProgramObject::create(label);
    for (const Shader* s : shaders) glAttachShader(program.id(), s->id());
    if (!feedbackVaryings.empty()) {
        std::vector<const char*> names;
        for (const std::string& v : feedbackVaryings) names.push_back(v.c_str());
        glTransformFeedbackVaryings(program.id(), static_cast<GLsizei>(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(program.id());
    GLint linked = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
    for (const Shader* s : shaders) glDetachShader(program.id(), s->id());
    if (!linked)
        return core::makeError(core::ErrorCode::ShaderFailed, "program '" + label + "' failed to link\n" +
                                                                  infoLog(program.id(), glGetProgramiv, glGetProgramInfoLog));
    return program;
}

core::Result<Program> Program::build(const ProgramDesc& desc) {
    std::vector<Shader> shaders;
    std::vector<const Shader*> attached;
    for (Stage stage : desc.stages) {
        auto shader = compileStage(desc.label, desc.file, stage, desc.defines);
        if (!shader) return shader.error();
        shaders.push_back(std::move(shader).value());
    }
    for (const Shader& s : shaders) attached.push_back(&s);
    return link(desc.label, attached, desc.feedbackVaryings);
}

GLint Program::uniform(const std::string& name) const {
    auto it = mLocations.find(name);
    if (it == mLocations.end()) it = mLocations.emplace(name, glGetUniformLocation(id(), name.c_str())).first;
    return it->second;
}

GLint Program::settable(const std::string& name) const {
    const GLint location = uniform(name);
#ifndef NDEBUG
    TESSERA_CHECK(location != -1, "program '%s' has no active uniform '%s'", mLabel.c_str(), name.c_str());
#endif
    return location;
}

void Program::set(const std::string& name, float v) const { glProgramUniform1f(id(), settable(name), v); }
void Program::set(const std::string& name, int v) const { glProgramUniform1i(id(), settable(name), v); }
void Program::set(const std::string& name, std::uint32_t v) const { glProgramUniform1ui(id(), settable(name), v); }
void Program::set(const std::string& name, const glm::vec2& v) const {
    glProgramUniform2fv(id(), settable(name), 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, const glm::ivec2& v) const {
    glProgramUniform2iv(id(), settable(name), 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, const glm::vec3& v) const {
    glProgramUniform3fv(id(), settable(name), 1, glm::value_ptr(v));
}
void Program::set(const std::string& name, const glm::mat3& v) const {
    glProgramUniformMatrix3fv(id(), settable(name), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const std::string& name, const glm::mat4& v) const {
    glProgramUniformMatrix4fv(id(), settable(name), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const std::string& name, const std::vector<int>& v) const {
    glProgramUniform1iv(id(), settable(name + "[0]"), static_cast<GLsizei>(v.size()), v.data());
}

std::vector<std::string> Program::requestedUniforms() const {
    std::vector<std::string> names;
    for (const auto& [name, location] : mLocations) names.push_back(name);
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string> Program::activeUniforms() const {
    GLint count = 0, longest = 0;
    glGetProgramInterfaceiv(id(), GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    glGetProgramInterfaceiv(id(), GL_UNIFORM, GL_MAX_NAME_LENGTH, &longest);
    std::vector<std::string> names;
    std::string name(static_cast<std::size_t>(std::max(longest, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
        const GLenum property = GL_BLOCK_INDEX;
        GLint block = -1;
        glGetProgramResourceiv(id(), GL_UNIFORM, static_cast<GLuint>(i), 1, &property, 1, nullptr, &block);
        if (block != -1) continue;  // a member of a uniform or storage block, not set by name
        GLsizei length = 0;
        glGetProgramResourceName(id(), GL_UNIFORM, static_cast<GLuint>(i), longest, &length, name.data());
        names.emplace_back(name.data(), static_cast<std::size_t>(length));
    }
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace tessera::gl
