// Opening a source through GDAL for any reader (heights, imagery), with the same errors and the
// same check of the files it reads.
#pragma once

#include <string>
#include <string_view>

#include <gdal_priv.h>

#include "engine/core/Result.h"
#include "engine/raster/GdalErrors.h"
#include "engine/raster/SourceAccess.h"

namespace tessera::raster {

/// Opens `source` (resolveSource()) read-only; errors start "<kind> '<name>': ". A server that
/// answered the probe but not this (an HTTP status in GDAL's words) is SourceUnreachable; bytes
/// that no driver reads are FileCorrupt, wherever they came from; files checkFileList() refuses
/// are AccessRefused. `errors` keeps what GDAL says while it is open.
core::Result<GDALDatasetUniquePtr> openSource(const Source& source, std::string_view kind, ErrorCapture& errors);

}  // namespace tessera::raster
