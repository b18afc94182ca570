// Colour-encoded elevation (Terrarium, Mapbox Terrain-RGB).
#include "engine/raster/ElevationEncoding.h"

#include <array>

namespace tessera::raster {
namespace {

constexpr std::array kNames = {
#define TESSERA_ENCODING_NAME(e, name) std::string_view(name),
    TESSERA_ENCODINGS(TESSERA_ENCODING_NAME)
#undef TESSERA_ENCODING_NAME
};

}  // namespace

std::string_view encodingName(Encoding e) { return kNames[static_cast<std::size_t>(e)]; }

std::optional<Encoding> parseEncoding(std::string_view name) {
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name) return static_cast<Encoding>(i);
    return std::nullopt;
}

std::string encodingNames() {
    std::string s;
    for (std::size_t i = 0; i < kNames.size(); ++i)
        s += (i == 0 ? "" : i + 1 == kNames.size() ? " or " : ", ") + std::string(kNames[i]);
    return s;
}

double decodeElevation(Encoding e, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    if (e == Encoding::Terrarium) return r * 256.0 + g + b / 256.0 - 32768.0;
    return -10000.0 + (r * 65536.0 + g * 256.0 + b) * 0.1;
}

}  // namespace tessera::raster
