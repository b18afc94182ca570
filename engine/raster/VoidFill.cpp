// Void filling through GDAL's GDALFillNodata, on in-memory (MEM) bands over our own buffers.
#include "engine/raster/VoidFill.h"

#include <cmath>
#include <cstdio>

#include <cpl_string.h>
#include <gdal_alg.h>
#include <gdal_priv.h>

#include "engine/raster/GdalRaster.h"
#include "engine/raster/SourceAccess.h"
#include "engine/raster/Raster.h"

namespace tessera::raster {
namespace {

// A one-band MEM dataset whose pixels are `data` (no copy).
GDALDatasetUniquePtr wrap(void* data, int width, int height, GDALDataType type) {
    registerGdal();
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDatasetUniquePtr ds(mem->Create("", width, height, 0, type, nullptr));
    char pointer[64];
    std::snprintf(pointer, sizeof pointer, "DATAPOINTER=%p", data);
    const char* options[] = {pointer, nullptr};
    ds->AddBand(type, const_cast<char**>(options));
    return ds;
}

}  // namespace

core::Result<std::uint64_t> fillVoids(std::vector<float>& samples, int width, int height, const std::string& name) {
    std::vector<std::uint8_t> valid(samples.size());
    std::uint64_t voids = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        valid[i] = !std::isnan(samples[i]);
        voids += !valid[i];
    }
    if (voids == 0) return voids;
    if (voids == samples.size())
        return rasterError(core::ErrorCode::NonFiniteSample, name, "every sample is a void: nothing to fill from");
    auto target = wrap(samples.data(), width, height, GDT_Float32);
    auto mask = wrap(valid.data(), width, height, GDT_Byte);
    // Scratch rasters in memory, never temporary files on disk.
    const char* options[] = {"TEMP_FILE_DRIVER=MEM", nullptr};
    const double reach = std::hypot(double(width), double(height));
    if (GDALFillNodata(target->GetRasterBand(1), mask->GetRasterBand(1), reach, 0, 0, const_cast<char**>(options),
                       nullptr, nullptr) != CE_None)
        return rasterError(core::ErrorCode::NonFiniteSample, name, std::string("filling voids failed: ") + CPLGetLastErrorMsg());
    target.reset();
    std::uint64_t left = 0;
    for (float v : samples) left += std::isnan(v);
    if (left > 0)
        return rasterError(core::ErrorCode::NonFiniteSample, name,
                           std::to_string(left) + " of " + std::to_string(voids) + " voids are out of reach of any valid sample");
    return voids;
}

}  // namespace tessera::raster
