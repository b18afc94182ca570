// Colour-encoded elevation (Terrarium, Mapbox Terrain-RGB).
#include "engine/raster/ElevationEncoding.h"


namespace tessera::raster {
namespace {

constexpr std::string_view kNames[] = {TESSERA_ENCODINGS(TESSERA_REGISTRY_NAME)};

}  // namespace

std::string_view encodingName(Encoding e) { return kNames[static_cast<std::size_t>(e)]; }
std::optional<Encoding> parseEncoding(std::string_view name) { return core::parseNamed<Encoding>(kNames, name); }
std::string encodingNames() { return core::nameList(kNames); }

double decodeElevation(Encoding e, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    if (e == Encoding::Terrarium) return r * 256.0 + g + b / 256.0 - 32768.0;
    return -10000.0 + (r * 65536.0 + g * 256.0 + b) * 0.1;
}

}  // namespace tessera::raster
