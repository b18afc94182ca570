// libFuzzer target: the scene parser on arbitrary text.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/scene/Scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto scene = tessera::scene::parseScene(text, "fuzz.toml", "/nonexistent");
    // An accepted scene holds only values the renderer can take.
    if (scene) {
        const auto& s = scene.value();
        if (!(s.knob > 0.0f) || s.width < 1 || s.height < 1 || (s.heightmapOptions.texelSize && !(s.heightmapOptions.texelSize->x > 0.0 && s.heightmapOptions.texelSize->y > 0.0)) ||
            !(s.camera.fovYDegrees > 0.0 && s.camera.fovYDegrees < 180.0))
            __builtin_trap();
    }
    return 0;
}
