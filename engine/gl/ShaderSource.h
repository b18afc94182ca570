// GLSL source assembled from files in shaders/: #version, the #define preamble, #include resolved
// and #line directives, so that a compile error names the right file and line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/Result.h"

namespace tessera::gl {

struct ShaderSource {
    std::string text;
    /// files[i] is the file behind source-string number i in #line directives and driver logs.
    std::vector<std::string> files;

    /// Replaces "N:line(col)" / "N(line)" references in a driver log with the file names.
    std::string annotateLog(const std::string& log) const;
    /// The text with line numbers, for error reports.
    std::string numbered() const;
};

/// The folder holding the shaders: $TESSERA_SHADER_DIR, else the source tree's shaders/.
std::filesystem::path shaderRoot();

/// Loads file (relative to the shader root) with each define as "#define <define>" after
/// "#version 450 core". An include is pasted wherever it stands (so it works inside a STAGE_*
/// block); a file that includes itself, directly or not, is refused.
core::Result<ShaderSource> loadShaderSource(const std::string& file, const std::vector<std::string>& defines);

}  // namespace tessera::gl
