// Errors and size limits shared by the raster readers.
#include "engine/raster/Raster.h"

namespace tessera::raster {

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
