// OpenEXR heightmaps through OpenImageIO, which reads half and float EXR where GDAL's build may not.
#pragma once

#include <string>
#include <string_view>

#include "engine/core/Result.h"
#include "engine/raster/Raster.h"

namespace tessera::raster {

/// OpenEXR's magic number opens the bytes.
bool isExr(std::string_view firstBytes);
/// Reads the first channel of an OpenEXR file (warning when there are two, refusing more).
core::Result<Raster> readExr(const std::string& path, const ReadRequest& request);
/// The same from bytes in memory; `name` names them in errors.
core::Result<Raster> decodeExr(std::string_view bytes, const std::string& name, const ReadRequest& request);

}  // namespace tessera::raster
