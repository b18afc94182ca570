// Image reading and writing.
#include "engine/render/ImageFile.h"

#include <algorithm>

#include <OpenImageIO/imageio.h>

namespace tessera::render {
namespace {

core::Status write(const std::filesystem::path& path, int width, int height, OIIO::TypeDesc type, const void* data) {
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    auto out = OIIO::ImageOutput::create(path.string());
    const auto failed = [&](const std::string& why) {
        return core::makeError(core::ErrorCode::OutputFailed, "cannot write '" + path.string() + "': " + why);
    };
    if (!out) return failed(OIIO::geterror());
    OIIO::ImageSpec spec(width, height, 4, type);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // our alpha is straight: no premultiplying on the way
    if (!out->open(path.string(), spec) || !out->write_image(type, data) || !out->close())
        return failed(out->geterror());
    return core::Ok{};
}

}  // namespace

core::Status writeRgba8(const std::filesystem::path& path, const Rgba8Image& image) {
    return write(path, image.width, image.height, OIIO::TypeDesc::UINT8, image.pixels.data());
}

core::Status writeRgbaFloat(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgba) {
    return write(path, width, height, OIIO::TypeDesc::FLOAT, rgba.data());
}

core::Result<Rgba8Image> readRgba8(const std::filesystem::path& path) {
    // Straight alpha as stored: OpenImageIO would otherwise premultiply, changing every colour
    // of a pixel that is not opaque.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in)
        return core::makeError(core::ErrorCode::FileUnreadable,
                               "cannot read '" + path.string() + "': " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int channels = spec.nchannels;
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data()))
        return core::makeError(core::ErrorCode::FileCorrupt, "cannot read '" + path.string() + "': " + in->geterror());
    // Grey and grey + alpha spread the grey over RGB; alpha is the image's own where it has one
    // (the second channel of two, the fourth of four or more), else opaque.
    const bool grey = channels <= 2;
    const int alpha = channels == 2 ? 1 : channels >= 4 ? 3 : -1;
    Rgba8Image image{spec.width, spec.height, std::vector<std::uint8_t>(raw.size() / channels * 4)};
    for (std::size_t i = 0; i < raw.size() / channels; ++i) {
        const std::uint8_t* in = &raw[i * channels];
        std::uint8_t* out = &image.pixels[i * 4];
        for (int c = 0; c < 3; ++c) out[c] = in[grey ? 0 : std::min(c, channels - 1)];
        out[3] = alpha >= 0 ? in[alpha] : 255;
    }
    return image;
}

}  // namespace tessera::render
