// Image files through OpenImageIO: PNG for frames and goldens, OpenEXR for float frames.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/core/Result.h"

namespace tessera::render {

struct Rgba8Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // rows top to bottom
};

/// PNG, or any format OpenImageIO picks from the extension.
core::Status writeRgba8(const std::filesystem::path& path, const Rgba8Image& image);
/// Float RGBA, e.g. OpenEXR.
core::Status writeRgbaFloat(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgba);
/// Reads an image as RGBA8, for golden comparisons: grey (and grey + alpha) spread over RGB, alpha
/// kept where the image has it and 255 where it has none.
core::Result<Rgba8Image> readRgba8(const std::filesystem::path& path);

}  // namespace tessera::render
