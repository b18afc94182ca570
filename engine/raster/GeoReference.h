// A raster's spacing and placement from its geotransform and CRS (GDAL's data model: the
// geotransform maps pixel corners to CRS coordinates). Projected CRSs give metres through their
// linear unit; geographic ones are converted at the map's central latitude on the CRS's
// ellipsoid (meridional and prime-vertical radii of curvature), so x and z spacing differ.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/Result.h"
#include "engine/raster/Raster.h"

class GDALDataset;

namespace tessera::raster {

struct GeoGrid {
    std::optional<GeoReference> geo;  // none: the file is not georeferenced
    bool flipX = false, flipZ = false;  // columns run west, or rows north (south-up files)
};

/// Metres per (dLon, dLat) degrees at `latitude` degrees on an ellipsoid of semi-major axis `a`
/// metres and inverse flattening `invF` (0 for a sphere).
glm::dvec2 geographicSpacing(double dLon, double dLat, double latitude, double a, double invF);

/// UnsupportedFormat naming `name` for a rotated or sheared grid; a geotransform without a CRS
/// is ignored with a warning (its units are unknown).
core::Result<GeoGrid> readGeoGrid(GDALDataset& dataset, const std::string& name, std::vector<std::string>& warnings);

}  // namespace tessera::raster
