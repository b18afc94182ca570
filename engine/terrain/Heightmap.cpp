// Heightmap loading and validation.
#include "engine/terrain/Heightmap.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <glm/geometric.hpp>

#include "engine/terrain/ContainerCheck.h"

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

core::Status checkSize(std::int64_t width, std::int64_t height, const HeightmapOptions& options, const std::string& name) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 2 || height < 2)
        return fail(ErrorCode::ImageTooSmall, name, "size " + size + " is too small (at least 2x2 texels)");
    if (width > options.maxSize || height > options.maxSize)
        return fail(ErrorCode::ImageTooLarge, name,
                    "size " + size + " exceeds the texture limit of " + std::to_string(options.maxSize));
    return core::Ok{};
}

// Stored integer values are taken in their own type: OpenImageIO would normalise them to [0,1].
// Every channel is read in the file's own types, so OpenImageIO reads straight into this buffer:
// asking for one channel, or for a conversion, stages each read through a 64 MB buffer of its own.
bool readFirstChannel(OIIO::ImageInput& in, std::vector<float>& out) {
    const OIIO::ImageSpec& spec = in.spec();
    const std::size_t count = static_cast<std::size_t>(spec.width) * spec.height, stride = spec.pixel_bytes(true);
    std::vector<unsigned char> raw(spec.image_bytes(true));
    if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeUnknown, raw.data())) return false;
    out.resize(count);
    const OIIO::TypeDesc type = spec.channelformat(0);
    const auto take = [&](auto tag) {
        using T = decltype(tag);
        for (std::size_t i = 0; i < count; ++i) {
            T v;
            std::memcpy(&v, &raw[i * stride], sizeof v);
            out[i] = static_cast<float>(v);
        }
        return true;
    };
    switch (type.basetype) {
        case OIIO::TypeDesc::UINT8: return take(std::uint8_t{});
        case OIIO::TypeDesc::INT8: return take(std::int8_t{});
        case OIIO::TypeDesc::UINT16: return take(std::uint16_t{});
        case OIIO::TypeDesc::INT16: return take(std::int16_t{});
        case OIIO::TypeDesc::UINT32: return take(std::uint32_t{});
        case OIIO::TypeDesc::INT32: return take(std::int32_t{});
        case OIIO::TypeDesc::FLOAT: return take(float{});
        case OIIO::TypeDesc::DOUBLE: return take(double{});
        default:  // half
            for (std::size_t i = 0; i < count; ++i)
                if (!OIIO::convert_pixel_values(type, &raw[i * stride], OIIO::TypeFloat, &out[i])) return false;
            return true;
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

// The container's declared sizes, before any decoder allocates for them: chunks and attributes
// inside the file, and the image within the texture limit (a declared 0 is the decoder's to judge).
core::Status checkDeclared(const ReadAt& read, std::uint64_t size, const std::string& name, const HeightmapOptions& options) {
    const auto declared = checkDeclaredSizes(read, size, name);
    if (!declared) return declared.error();
    const DeclaredSize d = declared.value();
    if (d.width > options.maxSize || d.height > options.maxSize) return checkSize(d.width, d.height, options, name);
    return core::Ok{};
}

// Bytes in memory as OpenImageIO's input. Not its IOMemReader: in 2.4 that one's pread copies past
// the end of its buffer when asked for more than is left (found by the heightmap fuzz target, on an
// OpenEXR whose scanline offsets point near the end).
class MemoryReader final : public OIIO::Filesystem::IOProxy {
public:
    explicit MemoryReader(std::string_view bytes) : IOProxy("", Read), mBytes(bytes) {}
    const char* proxytype() const override { return "tessera-memory"; }
    std::size_t read(void* out, std::size_t n) override {
        const std::size_t got = pread(out, n, m_pos);
        m_pos += static_cast<std::int64_t>(got);
        return got;
    }
    std::size_t pread(void* out, std::size_t n, std::int64_t offset) override {
        if (offset < 0 || static_cast<std::uint64_t>(offset) >= mBytes.size()) return 0;
        const std::size_t got = std::min(n, mBytes.size() - static_cast<std::size_t>(offset));
        std::memcpy(out, mBytes.data() + offset, got);
        return got;
    }
    std::size_t size() const override { return mBytes.size(); }

private:
    std::string_view mBytes;
};

// The readers a heightmap comes through (README: PNG, TIFF, OpenEXR), the extension's first, so a
// misnamed file still loads while no other OpenImageIO plugin (camera raw, video, ...) is tried
// on bytes that are none of these. `why` gets the first reader's complaint.
std::unique_ptr<OIIO::ImageInput> openReader(const std::string& name, OIIO::Filesystem::IOProxy* proxy, std::string& why) {
    std::string extension = std::filesystem::path(name).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::vector<std::string> formats{"png", "tiff", "openexr"};
    const std::string own = extension == ".tif" || extension == ".tiff" ? "tiff" : extension == ".exr" ? "openexr" : "png";
    std::stable_partition(formats.begin(), formats.end(), [&](const std::string& f) { return f == own; });
    // Heights as stored: with alpha, OpenImageIO would otherwise premultiply them by it.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    if (proxy) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);  // each reader takes it from here
    for (const std::string& format : formats) {
        auto in = OIIO::ImageInput::create(format);
        if (!in) continue;
        if (proxy) proxy->seek(0);
        OIIO::ImageSpec spec;
        if (in->open(name, spec, config)) return in;
        if (why.empty()) why = trimmed(in->geterror());
    }
    (void)OIIO::geterror();  // what create() left behind
    return nullptr;
}

// Everything after the file is found: the reader (through `proxy` when given), the header's
// checks before any pixel is read, then the samples.
core::Result<Heightmap> readImage(const std::string& name, const HeightmapOptions& options,
                                  OIIO::Filesystem::IOProxy* proxy) {
    std::string why;
    auto in = openReader(name, proxy, why);
    if (!in) return fail(ErrorCode::FileCorrupt, name, "not a readable image: " + why);
    const OIIO::ImageSpec spec = in->spec();
    if (auto size = checkSize(spec.width, spec.height, options, name); !size) return size.error();
    if (spec.depth > 1) return fail(ErrorCode::UnsupportedFormat, name, "volume images are not heightmaps");
    if (!supportedType(spec.channelformat(0)))
        return fail(ErrorCode::UnsupportedFormat, name, "sample type " + std::string(spec.channelformat(0).c_str()) +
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

    auto result = Heightmap::fromSamples(spec.width, spec.height, std::move(samples), options, name);
    if (result) result.value().setWarnings(std::move(warnings));
    return result;
}

}  // namespace

core::Result<Heightmap> Heightmap::load(const std::filesystem::path& path, const HeightmapOptions& options) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return fail(ErrorCode::FileUnreadable, name, "no such file");
    if (std::filesystem::is_directory(path, ec)) return fail(ErrorCode::FileUnreadable, name, "is a directory");
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (size == 0) return fail(ErrorCode::FileCorrupt, name, "file is empty");
    std::ifstream file(path, std::ios::binary);
    const ReadAt read = [&](std::uint64_t offset, void* out, std::size_t n) {
        file.clear();
        return bool(file.seekg(static_cast<std::streamoff>(offset)).read(static_cast<char*>(out), static_cast<std::streamsize>(n)));
    };
    if (auto s = checkDeclared(read, size, name, options); !s) return s.error();
    return readImage(name, options, nullptr);
}

core::Result<Heightmap> Heightmap::decode(std::string_view bytes, const std::string& name, const HeightmapOptions& options) {
    if (bytes.empty()) return fail(ErrorCode::FileCorrupt, name, "file is empty");
    const ReadAt read = [&](std::uint64_t offset, void* out, std::size_t n) {
        if (offset > bytes.size() || n > bytes.size() - offset) return false;
        std::memcpy(out, bytes.data() + offset, n);
        return true;
    };
    if (auto s = checkDeclared(read, bytes.size(), name, options); !s) return s.error();
    MemoryReader memory(bytes);
    return readImage(name, options, &memory);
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

glm::vec3 Heightmap::normalAt(int x, int z) const {
    const int xl = std::max(x - 1, 0), xr = std::min(x + 1, mWidth - 1);
    const int zu = std::max(z - 1, 0), zd = std::min(z + 1, mHeight - 1);
    const float dx = (at(xr, z) - at(xl, z)) / (float(xr - xl) * mTexelSize);
    const float dz = (at(x, zd) - at(x, zu)) / (float(zd - zu) * mTexelSize);
    return glm::normalize(glm::vec3(-dx, 1.0f, -dz));
}

}  // namespace tessera::terrain
