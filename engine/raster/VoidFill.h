// Voids (no-data or NaN samples) filled from what surrounds them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/Result.h"

namespace tessera::raster {

/// Fills every NaN sample of a width x height grid by GDAL's GDALFillNodata: inverse-distance
/// weighting of the nearest valid samples found along lines in every direction from the void
/// (its rim), searching as far as the map reaches, no smoothing. Returns how many were filled;
/// NonFiniteSample naming `name` when the map has no valid sample to fill from.
core::Result<std::uint64_t> fillVoids(std::vector<float>& samples, int width, int height, const std::string& name);

}  // namespace tessera::raster
