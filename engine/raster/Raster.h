// Samples as a raster file holds them, before they become a heightmap: the first band (or the
// decoded colour elevation) in the file's own height units converted to metres, voids as NaN, and
// where the file is georeferenced, its spacing and placement.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/Result.h"
#include "engine/raster/BlockCache.h"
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
    std::string wkt;             // the CRS as WKT, and the file's geotransform in its units:
    std::array<double, 6> transform{};  // what imagery is warped onto (Imagery.h)
};

struct Raster {
    int width = 0, height = 0;
    std::vector<float> samples;          // row 0 north, column 0 west; voids are NaN
    std::string sampleType;              // as the file stores it, e.g. "Int16"
    std::uint64_t noData = 0;            // declared no-data samples (now NaN)
    double noDataValue = 0.0;
    std::optional<GeoReference> geo;
    std::vector<std::string> warnings;
    std::optional<CacheCounts> cache;  // a server's source read through the block cache
};

/// What the caller wants read: limits to check before any pixel is, and how to decode colour.
struct ReadRequest {
    int maxSize = 16384;
    Encoding encoding = Encoding::None;
};

/// Where a streamed read puts its samples: told what the file is before any pixel is read, then
/// handed bands of rows in the map's orientation (row 0 north, column 0 west), in metres, voids
/// as NaN, in the file's order (north first, or south first in a south-up file).
class RowSink {
public:
    virtual ~RowSink() = default;
    /// Everything but the samples (and the no-data count, which the read is still making).
    virtual core::Status begin(const Raster& header) = 0;
    /// Rows [row, row + count) of the map, `samples` count x width of them.
    virtual core::Status rows(int row, int count, std::span<float> samples) = 0;
};

/// A sink that keeps the whole map in memory.
class WholeRaster final : public RowSink {
public:
    core::Status begin(const Raster& header) override;
    core::Status rows(int row, int count, std::span<float> samples) override;
    /// What the read returned, with the samples kept.
    core::Result<Raster> take(core::Result<Raster> read);

private:
    std::size_t mWidth = 0;
    std::vector<float> mSamples;
};

/// "heightmap 'name': reason" with `code`.
core::Error rasterError(core::ErrorCode code, const std::string& name, const std::string& reason);
/// ImageTooSmall below 2x2, ImageTooLarge above maxSize on either side.
core::Status checkSize(std::int64_t width, std::int64_t height, int maxSize, const std::string& name);

}  // namespace tessera::raster
