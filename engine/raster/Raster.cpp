// Errors and size limits shared by the raster readers.
#include "engine/raster/Raster.h"

#include <algorithm>

namespace tessera::raster {

core::Status WholeRaster::begin(const Raster& header) {
    mWidth = std::size_t(header.width);
    mSamples.resize(mWidth * std::size_t(header.height));
    return core::Ok{};
}

core::Status WholeRaster::rows(int row, int, std::span<float> samples) {
    std::copy(samples.begin(), samples.end(), mSamples.begin() + std::ptrdiff_t(std::size_t(row) * mWidth));
    return core::Ok{};
}

core::Result<Raster> WholeRaster::take(core::Result<Raster> read) {
    if (read) read.value().samples = std::move(mSamples);
    return read;
}

core::Error rasterError(core::ErrorCode code, const std::string& name, const std::string& reason) {
    return core::makeError(code, "heightmap '" + name + "': " + reason);
}

core::Status checkSize(std::int64_t width, std::int64_t height, int maxSize, const std::string& name) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 2 || height < 2)
        return rasterError(core::ErrorCode::ImageTooSmall, name, "size " + size + " is too small (at least 2x2 texels)");
    if (width > maxSize || height > maxSize)
        return rasterError(core::ErrorCode::ImageTooLarge, name,
                           "size " + size + " exceeds the largest map side, " + std::to_string(maxSize));
    return core::Ok{};
}

}  // namespace tessera::raster
