// Elevation encoded across the channels of an 8-bit RGB image, as web map tiles publish it.
// Terrarium (Mapzen/AWS terrain tiles): h = R*256 + G + B/256 - 32768.
// Mapbox Terrain-RGB: h = -10000 + (R*65536 + G*256 + B) * 0.1.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/Names.h"

namespace tessera::raster {

// X(enumerator, name): the registry that parsing, the options' help and errors come from.
#define TESSERA_ENCODINGS(X) \
    X(None, "none")          \
    X(Terrarium, "terrarium") \
    X(Mapbox, "mapbox")

enum class Encoding { TESSERA_ENCODINGS(TESSERA_REGISTRY_ENUMERATOR) };

std::string_view encodingName(Encoding e);
std::optional<Encoding> parseEncoding(std::string_view name);
/// "none, terrarium or mapbox", for messages and help.
std::string encodingNames();
/// Metres from one pixel's red, green and blue; `e` is not None.
double decodeElevation(Encoding e, std::uint8_t r, std::uint8_t g, std::uint8_t b);

}  // namespace tessera::raster
