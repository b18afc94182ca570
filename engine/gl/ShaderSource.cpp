// Shader file loading with #include and #line.
#include "engine/gl/ShaderSource.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace tessera::gl {
namespace {

struct Assembler {
    std::filesystem::path root;
    ShaderSource source;
    std::vector<std::string> stack;  // files being included, to refuse cycles

    core::Status append(const std::string& file, const std::string& from) {
        if (std::find(stack.begin(), stack.end(), file) != stack.end())
            return core::makeError(core::ErrorCode::ShaderFailed, "shader file '" + file + "' includes itself" + from);
        std::ifstream in(root / file);
        if (!in)
            return core::makeError(core::ErrorCode::ShaderFailed,
                                   "shader file '" + (root / file).string() + "' not found" + from);
        stack.push_back(file);
        const int index = static_cast<int>(source.files.size());
        source.files.push_back(file);
        source.text += "#line 1 " + std::to_string(index) + "\n";
        static const std::regex includeLine(R"(^\s*#\s*include\s+\"([^\"]+)\"\s*$)");
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            std::smatch m;
            if (std::regex_match(line, m, includeLine)) {
                const std::string where = " (included from " + file + ":" + std::to_string(number) + ")";
                if (auto s = append(m[1].str(), where); !s) return s;
                source.text += "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
            } else {
                source.text += line + "\n";
            }
        }
        stack.pop_back();
        return core::Ok{};
    }
};

}  // namespace

std::filesystem::path shaderRoot() {
    if (const char* dir = std::getenv("TESSERA_SHADER_DIR")) return dir;
    return TESSERA_SOURCE_SHADER_DIR;
}

core::Result<ShaderSource> loadShaderSource(const std::string& file, const std::vector<std::string>& defines) {
    Assembler a{shaderRoot(), {}, {}};
    a.source.text = "#version 450 core\n";
    for (const std::string& d : defines) a.source.text += "#define " + d + "\n";
    if (auto s = a.append(file, ""); !s) return s.error();
    return std::move(a.source);
}

std::string ShaderSource::annotateLog(const std::string& log) const {
    // Mesa writes "0:12(3): error", NVIDIA "0(12) : error".
    static const std::regex ref(R"((\d+)(:(\d+)\((\d+)\)|\((\d+)\)))");
    std::string out;
    auto begin = std::sregex_iterator(log.begin(), log.end(), ref);
    std::size_t last = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        const auto index = static_cast<std::size_t>(std::stoul(m[1].str()));
        if (index >= files.size()) continue;
        out += log.substr(last, static_cast<std::size_t>(m.position(0)) - last);
        out += files[index] + ":" + (m[3].matched ? m[3].str() + "(" + m[4].str() + ")" : m[5].str());
        last = static_cast<std::size_t>(m.position(0) + m.length(0));
    }
    return out + log.substr(last);
}

std::string ShaderSource::numbered() const {
    std::istringstream in(text);
    std::ostringstream out;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) out << n << ": " << line << "\n";
    return out.str();
}

}  // namespace tessera::gl
