// The block cache of a server's source (BlockCache.h): its identity is what was read, the source's
// name and the version of every file GDAL says the dataset reads (a server's ETag, else its
// Last-Modified and length: one HEAD a file; a local service description's bytes).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/raster/BlockCache.h"
#include "engine/raster/SourceAccess.h"

class GDALDataset;

namespace tessera::raster {

/// The cache for reading `what` (the size, type and encoding read, or the grid imagery is warped
/// onto) of `source`, opened as `dataset`. Its entries never expire where every file is on a server
/// that validates it; the tiles behind a service description cannot be, and last the cache's age.
/// None for a local source or with the cache off; none, with a warning, where its folder cannot
/// be made.
std::optional<BlockCache> openSourceCache(const Source& source, GDALDataset& dataset, const std::string& what,
                                          std::vector<std::string>& warnings);

}  // namespace tessera::raster
