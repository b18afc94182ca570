// Samples as a raster file holds them, before they become a heightmap: the first band (or the
// decoded colour elevation) in the file's own height units converted to metres, voids as NaN, and
// where the file is georeferenced, its spacing and placement.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/Result.h"
#include "engine/raster/ElevationEncoding.h"

namespace tessera::raster {

/// What a file's geotransform and CRS say about its grid.
struct GeoReference {
    std::string crs;           // the CRS's name, e.g. "WGS 84" or "NAD27 / UTM zone 10N"
    bool geographic = false;   // degrees of latitude and longitude, converted to metres
    glm::dvec2 origin{0.0};    // CRS coordinates (x east, y north) of texel (0, 0)'s centre
    glm::dvec2 spacing{1.0};   // metres between texel centres, east and south
    double latitude = 0.0;     // geographic: the latitude (degrees) the spacing is taken at
    double metresPerUnit = 1.0;  // projected: the CRS's linear unit
};

struct Raster {
    int width = 0, height = 0;
    std::vector<float> samples;          // row 0 north, column 0 west; voids are NaN
    std::string sampleType;              // as the file stores it, e.g. "Int16"
    std::uint64_t noData = 0;            // declared no-data samples (now NaN)
    double noDataValue = 0.0;
    std::optional<GeoReference> geo;
    std::vector<std::string> warnings;
};

/// What the caller wants read: limits to check before any pixel is, and how to decode colour.
struct ReadRequest {
    int maxSize = 16384;
    Encoding encoding = Encoding::None;
};

/// "heightmap 'name': reason" with `code`.
core::Error rasterError(core::ErrorCode code, const std::string& name, const std::string& reason);
/// ImageTooSmall below 2x2, ImageTooLarge above maxSize on either side.
core::Status checkSize(std::int64_t width, std::int64_t height, int maxSize, const std::string& name);

}  // namespace tessera::raster
