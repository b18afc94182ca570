// Raster files through GDAL: every raster format its drivers read (GeoTIFF, SRTM .hgt, VRT, PNG,
// USGS DEM, ...), read by blocks of rows straight into the samples.
#pragma once

#include <string>
#include <string_view>

#include "engine/core/Result.h"
#include "engine/raster/Raster.h"

namespace tessera::raster {

/// Registers GDAL's drivers once per process (safe from any thread), with .aux.xml writing off.
void registerGdal();
/// Reads the file at `path` a band of whole blocks of rows at a time into `sink`, holding one
/// band; returns everything but the samples. Refuses (naming the file) what GDAL cannot open or
/// read, sizes past the request's limit before any pixel is read, complex sample types, rotated
/// grids, more than two bands unless an encoding is asked for, an encoding on anything but 8-bit
/// RGB, and what the sink refuses.
core::Result<Raster> streamGdal(const std::string& path, const ReadRequest& request, RowSink& sink);
/// The whole map from bytes in memory, through GDAL's /vsimem/ (nothing is written to disk); `name`
/// names them in errors, and its file name is what drivers that go by name (SRTM .hgt) see.
core::Result<Raster> decodeGdal(std::string_view bytes, const std::string& name, const ReadRequest& request);

}  // namespace tessera::raster
