// Heightmap loading and validation.
#include "engine/terrain/Heightmap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <OpenImageIO/imageio.h>

namespace tessera::terrain {
namespace {

using core::ErrorCode;
using core::makeError;

core::Error fail(ErrorCode code, const std::string& name, const std::string& reason) {
    return makeError(code, "heightmap '" + name + "': " + reason);
}

// Library error text on one line: trailing newlines dropped, inner ones joined with "; ".
std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    for (std::size_t at; (at = s.find('\n')) != std::string::npos;) s.replace(at, 1, "; ");
    return s;
}

core::Status checkSize(int width, int height, const HeightmapOptions& options, const std::string& name) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 2 || height < 2)
        return fail(ErrorCode::ImageTooSmall, name, "size " + size + " is too small (at least 2x2 texels)");
    if (width > options.maxSize || height > options.maxSize)
        return fail(ErrorCode::ImageTooLarge, name,
                    "size " + size + " exceeds the texture limit of " + std::to_string(options.maxSize));
    return core::Ok{};
}

// Stored integer values are read in their own type: OpenImageIO would normalise them to [0,1].
bool readFirstChannel(OIIO::ImageInput& in, std::vector<float>& out) {
    const OIIO::ImageSpec& spec = in.spec();
    const std::size_t count = static_cast<std::size_t>(spec.width) * spec.height;
    out.resize(count);
    const auto readAs = [&](auto tag, OIIO::TypeDesc type) {
        using T = decltype(tag);
        std::vector<T> raw(count);
        if (!in.read_image(0, 0, 0, 1, type, raw.data())) return false;
        std::transform(raw.begin(), raw.end(), out.begin(), [](T v) { return static_cast<float>(v); });
        return true;
    };
    switch (spec.format.basetype) {
        case OIIO::TypeDesc::UINT8: return readAs(std::uint8_t{}, OIIO::TypeDesc::UINT8);
        case OIIO::TypeDesc::INT8: return readAs(std::int8_t{}, OIIO::TypeDesc::INT8);
        case OIIO::TypeDesc::UINT16: return readAs(std::uint16_t{}, OIIO::TypeDesc::UINT16);
        case OIIO::TypeDesc::INT16: return readAs(std::int16_t{}, OIIO::TypeDesc::INT16);
        case OIIO::TypeDesc::UINT32: return readAs(std::uint32_t{}, OIIO::TypeDesc::UINT32);
        case OIIO::TypeDesc::INT32: return readAs(std::int32_t{}, OIIO::TypeDesc::INT32);
        default: return in.read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, out.data());
    }
}

bool supportedType(OIIO::TypeDesc format) {
    switch (format.basetype) {
        case OIIO::TypeDesc::UINT8: case OIIO::TypeDesc::INT8: case OIIO::TypeDesc::UINT16:
        case OIIO::TypeDesc::INT16: case OIIO::TypeDesc::UINT32: case OIIO::TypeDesc::INT32:
        case OIIO::TypeDesc::HALF: case OIIO::TypeDesc::FLOAT: case OIIO::TypeDesc::DOUBLE:
            return true;
        default:
            return false;
    }
}

}  // namespace

core::Result<Heightmap> Heightmap::load(const std::filesystem::path& path, const HeightmapOptions& options) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return fail(ErrorCode::FileUnreadable, name, "no such file");
    if (std::filesystem::is_directory(path, ec)) return fail(ErrorCode::FileUnreadable, name, "is a directory");
    if (std::filesystem::file_size(path, ec) == 0) return fail(ErrorCode::FileCorrupt, name, "file is empty");

    auto in = OIIO::ImageInput::open(name);
    if (!in) return fail(ErrorCode::FileCorrupt, name, "not a readable image: " + trimmed(OIIO::geterror()));
    const OIIO::ImageSpec spec = in->spec();
    if (auto size = checkSize(spec.width, spec.height, options, name); !size) return size.error();
    if (spec.depth > 1) return fail(ErrorCode::UnsupportedFormat, name, "volume images are not heightmaps");
    if (!supportedType(spec.format))
        return fail(ErrorCode::UnsupportedFormat, name, "sample type " + std::string(spec.format.c_str()) +
                                                            " is not supported");
    // Grey and alpha is a greyscale heightmap; three or more channels are colour, often elevation
    // encoded across the channels (Terrarium, Mapbox), which one channel alone would turn to garbage.
    if (spec.nchannels > 2)
        return fail(ErrorCode::UnsupportedFormat, name,
                    "has " + std::to_string(spec.nchannels) +
                        " channels: a heightmap has one (or grey and alpha); colour-encoded elevation is not decoded");
    std::vector<std::string> warnings;
    if (spec.nchannels == 2)
        warnings.push_back("heightmap '" + name + "': has 2 channels; using the first ('" +
                           (spec.channelnames.empty() ? std::string("0") : spec.channelnames[0]) + "') as height");

    // The TIFF reader reports a truncated strip only in its error text, still returning success.
    std::vector<float> samples;
    const bool read = readFirstChannel(*in, samples);
    const std::string readError = trimmed(in->geterror());
    if (!read || !readError.empty())
        return fail(ErrorCode::FileCorrupt, name, "truncated or corrupt pixel data: " + readError);
    if (!in->close()) return fail(ErrorCode::FileCorrupt, name, "truncated or corrupt: " + trimmed(in->geterror()));

    auto result = fromSamples(spec.width, spec.height, std::move(samples), options, name);
    if (result) result.value().mWarnings = std::move(warnings);
    return result;
}

core::Result<Heightmap> Heightmap::fromSamples(int width, int height, std::vector<float> samples,
                                               const HeightmapOptions& options, const std::string& name) {
    if (auto size = checkSize(width, height, options, name); !size) return size.error();
    if (samples.size() != static_cast<std::size_t>(width) * height)
        return fail(ErrorCode::InvalidValue, name, "sample count does not match the size");
    if (!std::isfinite(options.heightScale) || !std::isfinite(options.heightOffset))
        return fail(ErrorCode::InvalidValue, name, "height scale and offset must be finite");
    if (!(options.texelSize > 0.0) || !std::isfinite(options.texelSize))
        return fail(ErrorCode::InvalidValue, name,
                    "texel size " + std::to_string(options.texelSize) + " must be positive and finite");

    std::size_t bad = 0, firstBad = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double metres = options.heightOffset + options.heightScale * samples[i];
        const float value = static_cast<float>(metres);
        if (!std::isfinite(value)) {
            if (bad++ == 0) firstBad = i;
        }
        samples[i] = value;
    }
    if (bad > 0)
        return fail(ErrorCode::NonFiniteSample, name,
                    std::to_string(bad) + " NaN or infinite sample" + (bad > 1 ? "s" : "") + ", the first at column " +
                        std::to_string(firstBad % width) + ", row " + std::to_string(firstBad / width));

    Heightmap map;
    map.mWidth = width;
    map.mHeight = height;
    map.mTexelSize = static_cast<float>(options.texelSize);
    const auto [lo, hi] = std::minmax_element(samples.begin(), samples.end());
    map.mMin = *lo;
    map.mMax = *hi;
    map.mMetres = std::move(samples);
    map.mName = name;
    return map;
}

core::Result<Heightmap> Heightmap::crop(int x, int z, int width, int height) const {
    char window[96];
    std::snprintf(window, sizeof window, "[%d,%d %dx%d]", x, z, width, height);
    if (x < 0 || z < 0 || width < 2 || height < 2 || x + width > mWidth || z + height > mHeight)
        return fail(ErrorCode::InvalidValue, mName, std::string("crop ") + window + " does not fit in the map");
    std::vector<float> samples;
    samples.reserve(static_cast<std::size_t>(width) * height);
    for (int row = z; row < z + height; ++row)
        samples.insert(samples.end(), mMetres.begin() + static_cast<std::ptrdiff_t>(row) * mWidth + x,
                       mMetres.begin() + static_cast<std::ptrdiff_t>(row) * mWidth + x + width);
    return fromSamples(width, height, std::move(samples), {1.0, 0.0, mTexelSize, std::max(width, height)},
                       mName + window);
}

float Heightmap::sample(float x, float z) const {
    x = std::clamp(x, 0.0f, static_cast<float>(mWidth - 1));
    z = std::clamp(z, 0.0f, static_cast<float>(mHeight - 1));
    const int x0 = std::min(static_cast<int>(x), mWidth - 2);
    const int z0 = std::min(static_cast<int>(z), mHeight - 2);
    const float fx = x - x0, fz = z - z0;
    const float top = at(x0, z0) + (at(x0 + 1, z0) - at(x0, z0)) * fx;
    const float bottom = at(x0, z0 + 1) + (at(x0 + 1, z0 + 1) - at(x0, z0 + 1)) * fx;
    return top + (bottom - top) * fz;
}

}  // namespace tessera::terrain
