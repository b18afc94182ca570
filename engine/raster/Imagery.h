// Imagery draped over a heightmap (issue 33): an 8-bit RGB (or grey) raster read through GDAL on
// the map's own grid. Where both are georeferenced GDAL warps the image into the map's CRS over the
// map's extent (gdalwarp's model: a general image-to-image transformer, bilinear resampling), at
// the image's own resolution there, at most maxSide a side; else it is stretched over the map, and
// a warning says which one is not georeferenced. Row 0 is north, as the map's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/Result.h"
#include "engine/raster/BlockCache.h"
#include "engine/raster/Raster.h"

namespace tessera::raster {

/// The map the imagery is draped over: its texels and, where it has one, its georeferencing.
struct DrapeTarget {
    int mapWidth = 0, mapHeight = 0;
    std::optional<GeoReference> geo;
    int maxSide = 8192;
};

struct Imagery {
    std::string name;
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // row 0 north, 4 bytes a pixel
    std::string alignment;           // how it was placed, for the log
    std::vector<std::string> warnings;
    std::optional<CacheCounts> cache;  // from a server with the block cache on: what it found
};

/// Reads `name` (a file, a URL or a service description, under the access policy of every read)
/// onto `target`; errors name the imagery and what is wrong (not 8-bit, no bands, unreachable).
core::Result<Imagery> loadImagery(const std::string& name, const DrapeTarget& target);

}  // namespace tessera::raster
