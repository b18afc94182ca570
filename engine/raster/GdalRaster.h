// Raster files through GDAL: every raster format its drivers read (GeoTIFF, SRTM .hgt, VRT, PNG,
// USGS DEM, ...), read by blocks of rows straight into the samples.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/Result.h"
#include "engine/raster/Raster.h"
#include "engine/raster/SourceAccess.h"

namespace tessera::raster {

/// Reads `source` (resolveSource()) a band of whole blocks of rows at a time into `sink`, holding
/// one band; returns everything but the samples. Refuses (naming the source) what GDAL cannot
/// open or read (SourceUnreachable for a network source), a local dataset that reads files
/// checkFileList() refuses, sizes past the request's limit before any pixel is read, complex
/// sample types, rotated grids, more than two bands unless an encoding is asked for, an encoding
/// on anything but 8-bit RGB, and what the sink refuses.
core::Result<Raster> streamGdal(const Source& source, const ReadRequest& request, RowSink& sink);
/// The whole map from bytes in memory, through GDAL's /vsimem/ (nothing is written to disk); `name`
/// names them in errors, and its file name is what drivers that go by name (SRTM .hgt) see.
core::Result<Raster> decodeGdal(std::string_view bytes, const std::string& name, const ReadRequest& request);

struct OpenedSource;

/// A source held open (checked as streamGdal() checks it) for reading windows as they are needed:
/// heights streamed by view (terrain/HeightStream.h). One thread at a time, as GDAL's datasets
/// allow; a server's windows go through the block cache, each one entry.
class WindowReader {
public:
    static core::Result<WindowReader> open(const Source& source, const ReadRequest& request);
    WindowReader();
    ~WindowReader();
    WindowReader(WindowReader&&) noexcept;
    WindowReader& operator=(WindowReader&&) noexcept;

    /// Everything but the samples: size, sample type, georeferencing, warnings.
    const Raster& header() const;
    /// The overview levels the source provides (a COG's, a tile service's coarser zoom levels).
    int overviews() const;
    /// Texels [x, x + width) x [z, z + height) of the map (row 0 north, column 0 west) in metres,
    /// voids NaN, as outWidth x outHeight samples: the texels themselves at the same size, else
    /// what GDAL resamples from the overview nearest that size (nearest neighbour). SourceUnreachable
    /// (FileCorrupt for a local file) names the window and GDAL's reason.
    core::Result<std::vector<float>> read(int x, int z, int width, int height, int outWidth, int outHeight);
    std::optional<CacheCounts> cacheCounts() const;
    /// Keeps the cache within its size (BlockCache::trim()).
    void trimCache();

private:
    Source mSource;
    ReadRequest mRequest;
    std::unique_ptr<OpenedSource> mOpened;
};

}  // namespace tessera::raster
