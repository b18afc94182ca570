// Raster files through GDAL: every raster format its drivers read (GeoTIFF, SRTM .hgt, VRT, PNG,
// USGS DEM, ...), read by blocks of rows straight into the samples.
#pragma once

#include <string>
#include <string_view>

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

}  // namespace tessera::raster
