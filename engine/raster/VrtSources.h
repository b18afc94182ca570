// A VRT read before GDAL opens it: what its bands and sources would read (GDAL's VRT format
// document: VRTRawRasterBand, the sources' SourceFilename and relativeToVRT, a warped VRT's
// SourceDataset, derived bands' PixelFunctionLanguage), nested VRTs included.
#pragma once

#include <string>

#include "engine/core/Result.h"
#include "engine/raster/SourceAccess.h"

namespace tessera::raster {

/// What a file's first bytes say it describes: a VRT, a GDAL service description (GDAL_WMS,
/// GDAL_WMTS, WCS_GDAL: tiles from a server), or neither.
enum class Description { None, Vrt, Service };
Description describedBy(const std::string& gdalName);

/// AccessRefused naming the VRT `name` and the band or source: a raw band's file (any file's bytes
/// as samples) or a source outside the VRT's folder, unless policy.outsideFiles; a source that
/// reaches the network unless policy.network; a Python pixel function always. Nested VRTs (8 deep
/// at most) are read alike.
core::Status checkVrt(const std::string& gdalName, const std::string& name, const AccessPolicy& policy);

}  // namespace tessera::raster
