// A linked GL program built from one GLSL file per program, all stages in it behind STAGE_* defines
// (as in Dupuy's demos); uniforms found by name.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/gl/GlObject.h"

namespace tessera::gl {

enum class Stage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute };

struct ProgramDesc {
    std::string label;                 // shown in debuggers and error reports (the permutation key)
    std::string file;                  // relative to the shader root
    std::vector<std::string> defines;  // the permutation's preamble
    std::vector<Stage> stages;
    /// Outputs of the last vertex-processing stage captured by transform feedback, interleaved.
    std::vector<std::string> feedbackVaryings;
};

class Program {
public:
    /// Compiles and links. On failure, ShaderFailed carries the label, defines, numbered source and
    /// the driver's log with file names.
    static core::Result<Program> build(const ProgramDesc& desc);
    /// One stage of `file` under STAGE_* and `defines`, for programs that share stages (a cache
    /// compiles a stage once per distinct preamble).
    static core::Result<Shader> compileStage(const std::string& label, const std::string& file, Stage stage,
                                             const std::vector<std::string>& defines);
    /// Links compiled stages; they stay the caller's.
    static core::Result<Program> link(const std::string& label, const std::vector<const Shader*>& shaders,
                                      const std::vector<std::string>& feedbackVaryings);

    GLuint id() const { return mProgram.id(); }
    /// Location of a uniform, -1 when the program does not use it.
    GLint uniform(const std::string& name) const;
    /// Setting a uniform the program does not use is a programming error (a renamed or misspelt
    /// name): debug builds abort naming it; elsewhere the GL ignores it and tests compare
    /// requestedUniforms() with activeUniforms().
    void set(const std::string& name, float v) const;
    void set(const std::string& name, int v) const;
    void set(const std::string& name, std::uint32_t v) const;
    void set(const std::string& name, const glm::vec2& v) const;
    void set(const std::string& name, const glm::ivec2& v) const;
    void set(const std::string& name, const glm::vec3& v) const;
    void set(const std::string& name, const glm::mat3& v) const;
    void set(const std::string& name, const glm::mat4& v) const;
    /// An int array from its first element on (requested as GL lists it: `name[0]`).
    void set(const std::string& name, const std::vector<int>& v) const;
    /// Every name asked for through uniform() or set() so far, sorted.
    std::vector<std::string> requestedUniforms() const;
    /// The program's active uniforms in the default block, sorted, by GL introspection.
    std::vector<std::string> activeUniforms() const;

private:
    GLint settable(const std::string& name) const;

    std::string mLabel;
    ProgramObject mProgram;
    mutable std::unordered_map<std::string, GLint> mLocations;
};

}  // namespace tessera::gl
