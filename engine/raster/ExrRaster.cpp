// OpenEXR through OpenImageIO.
#include "engine/raster/ExrRaster.h"

#include <algorithm>
#include <cstring>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace tessera::raster {
namespace {

using core::ErrorCode;

// Library error text on one line: trailing newlines dropped, inner ones joined with "; ".
std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    for (std::size_t at; (at = s.find('\n')) != std::string::npos;) s.replace(at, 1, "; ");
    return s;
}

// Every channel is read in the file's own types, so OpenImageIO reads straight into this buffer:
// asking for one channel, or for a conversion, stages each read through a 64 MB buffer of its own.
bool readFirstChannel(OIIO::ImageInput& in, std::vector<float>& out) {
    const OIIO::ImageSpec& spec = in.spec();
    const std::size_t count = static_cast<std::size_t>(spec.width) * spec.height, stride = spec.pixel_bytes(true);
    std::vector<unsigned char> raw(spec.image_bytes(true));
    if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeUnknown, raw.data())) return false;
    out.resize(count);
    // The first channel of every pixel, `stride` bytes apart, converted in one pass.
    return OIIO::convert_image(1, spec.width, spec.height, 1, raw.data(), spec.channelformat(0), OIIO::stride_t(stride),
                               OIIO::AutoStride, OIIO::AutoStride, out.data(), OIIO::TypeFloat, OIIO::AutoStride,
                               OIIO::AutoStride, OIIO::AutoStride);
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

core::Result<Raster> read(const std::string& name, const ReadRequest& request, OIIO::Filesystem::IOProxy* proxy) {
    if (request.encoding != Encoding::None)
        return rasterError(ErrorCode::UnsupportedFormat, name,
                           std::string(encodingName(request.encoding)) + " encoding needs 8-bit RGB, not OpenEXR");
    auto in = OIIO::ImageInput::create("openexr");
    OIIO::ImageSpec config, spec;
    if (proxy) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    if (!in || !in->open(name, spec, config)) {
        const std::string why = in ? trimmed(in->geterror()) : trimmed(OIIO::geterror());
        return rasterError(ErrorCode::FileCorrupt, name, "not a readable image: " + why);
    }
    if (auto size = checkSize(spec.width, spec.height, request.maxSize, name); !size) return size.error();
    if (spec.depth > 1) return rasterError(ErrorCode::UnsupportedFormat, name, "volume images are not heightmaps");
    const OIIO::TypeDesc type = spec.channelformat(0);
    if (type.basetype != OIIO::TypeDesc::HALF && type.basetype != OIIO::TypeDesc::FLOAT &&
        type.basetype != OIIO::TypeDesc::UINT)
        return rasterError(ErrorCode::UnsupportedFormat, name, "sample type " + std::string(type.c_str()) + " is not supported");
    if (spec.nchannels > 2)
        return rasterError(ErrorCode::UnsupportedFormat, name,
                           "has " + std::to_string(spec.nchannels) + " channels: a heightmap has one (or grey and alpha)");
    Raster r;
    r.width = spec.width;
    r.height = spec.height;
    r.sampleType = type.c_str();
    if (spec.nchannels == 2)
        r.warnings.push_back("heightmap '" + name + "': has 2 channels; using the first ('" +
                             (spec.channelnames.empty() ? std::string("0") : spec.channelnames[0]) + "') as height");
    const bool ok = readFirstChannel(*in, r.samples);
    const std::string readError = trimmed(in->geterror());
    if (!ok || !readError.empty())
        return rasterError(ErrorCode::FileCorrupt, name, "truncated or corrupt pixel data: " + readError);
    if (!in->close()) return rasterError(ErrorCode::FileCorrupt, name, "truncated or corrupt: " + trimmed(in->geterror()));
    return r;
}

}  // namespace

bool isExr(std::string_view firstBytes) { return firstBytes.starts_with("\x76\x2f\x31\x01"); }

core::Result<Raster> readExr(const std::string& path, const ReadRequest& request) { return read(path, request, nullptr); }

core::Result<Raster> decodeExr(std::string_view bytes, const std::string& name, const ReadRequest& request) {
    MemoryReader memory(bytes);
    return read(name, request, &memory);
}

}  // namespace tessera::raster
