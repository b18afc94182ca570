// GDAL reading: the dataset model (bands, no-data, scale and offset, unit type, geotransform) as
// GDAL's raster data model documents it.
#include "engine/raster/GdalRaster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <mutex>
#include <span>

#include <cpl_error.h>
#include <cpl_multiproc.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>

#include "engine/raster/GdalErrors.h"
#include "engine/raster/GdalOpen.h"
#include "engine/raster/GeoReference.h"
#include "engine/raster/SourceCache.h"

namespace tessera::raster {
namespace {

using core::ErrorCode;

// Metres per unit of a band's declared unit type; empty means metres (most DEMs declare none).
std::optional<double> unitMetres(std::string unit) {
    for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (unit.empty() || unit == "m" || unit == "metre" || unit == "meter" || unit == "metres" || unit == "meters")
        return 1.0;
    if (unit == "ft" || unit == "foot" || unit == "feet" || unit == "international foot") return 0.3048;
    if (unit == "us-ft" || unit == "ftus" || unit == "us survey foot") return 1200.0 / 3937.0;
    return std::nullopt;
}

bool realType(GDALDataType t) {
    switch (t) {
        case GDT_Byte: case GDT_UInt16: case GDT_Int16: case GDT_UInt32: case GDT_Int32:
        case GDT_Int64: case GDT_UInt64: case GDT_Float32: case GDT_Float64:
            return true;
        default:
            return false;
    }
}

// Rows per RasterIO call: whole blocks, about 4 M samples, so a large map is never staged whole.
int rowsPerRead(GDALRasterBand& band, int width, int height) {
    int blockX = 0, blockY = 0;
    band.GetBlockSize(&blockX, &blockY);
    const int rows = std::max(1, (1 << 22) / width);
    return std::min(height, std::max(blockY, rows - rows % std::max(blockY, 1)));
}

}  // namespace

// The band's signed bytes, scale, offset and unit, and no-data to NaN, for any run of samples
// (outside the unnamed namespace: WindowReader's source holds one).
class Conversion {
public:
    static core::Result<Conversion> of(GDALRasterBand& band, const ReadRequest& request, const std::string& name) {
        Conversion c;
        if (request.encoding != Encoding::None) return c;
        const char* pixelType = band.GetMetadataItem("PIXELTYPE", "IMAGE_STRUCTURE");
        c.mSignedByte = band.GetRasterDataType() == GDT_Byte && pixelType && std::string(pixelType) == "SIGNEDBYTE";
        int hasNoData = 0, hasScale = 0, hasOffset = 0;
        c.mNoData = band.GetNoDataValue(&hasNoData);
        c.mHasNoData = hasNoData != 0;
        const double scale = band.GetScale(&hasScale), offset = band.GetOffset(&hasOffset);
        const auto unit = unitMetres(band.GetUnitType() ? band.GetUnitType() : "");
        if (!unit)
            return rasterError(ErrorCode::UnsupportedFormat, name,
                               "height unit '" + std::string(band.GetUnitType()) + "' is not metres or feet");
        c.mK = (hasScale ? scale : 1.0) * *unit;
        c.mB = (hasOffset ? offset : 0.0) * *unit;
        return c;
    }
    double noData() const { return mNoData; }
    /// Converts `samples` in place; returns how many were declared no-data.
    std::uint64_t apply(std::span<float> samples) const {
        const float noDataAsRead = static_cast<float>(mNoData);
        const bool convert = mSignedByte || mK != 1.0 || mB != 0.0;
        std::uint64_t voids = 0;
        for (float& v : samples) {
            if (mHasNoData && (v == noDataAsRead || (std::isnan(mNoData) && std::isnan(v)))) {
                ++voids;
                v = std::numeric_limits<float>::quiet_NaN();
            } else if (convert) {
                const double stored = mSignedByte && v > 127.0f ? v - 256.0 : v;
                v = static_cast<float>(mB + mK * stored);
            }
        }
        return voids;
    }

private:
    bool mSignedByte = false, mHasNoData = false;
    double mNoData = 0.0, mK = 1.0, mB = 0.0;
};

namespace {

// One band of rows as the file holds them: the first band as float, or 8-bit RGB decoded.
CPLErr readRows(GDALDataset& ds, const ReadRequest& request, int row, int rows, int width, float* out,
                std::vector<std::uint8_t>& rgb) {
    const std::size_t n = std::size_t(width) * std::size_t(rows);
    if (request.encoding == Encoding::None)
        return ds.GetRasterBand(1)->RasterIO(GF_Read, 0, row, width, rows, out, width, rows, GDT_Float32, 0, 0, nullptr);
    rgb.resize(n * 3);
    int bands[3] = {1, 2, 3};
    const CPLErr err = ds.RasterIO(GF_Read, 0, row, width, rows, rgb.data(), width, rows, GDT_Byte, 3, bands, 3, 3 * width,
                                   1, nullptr);
    for (std::size_t i = 0; i < n && err == CE_None; ++i)
        out[i] = static_cast<float>(decodeElevation(request.encoding, rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2]));
    return err;
}

// Reads band after band, turned to the map's orientation (row 0 north, column 0 west); through
// `cache` where there is one, each band of rows one entry.
core::Status readBands(GDALDataset& ds, const ReadRequest& request, const GeoGrid& grid, const Conversion& conversion,
                       Raster& r, RowSink& sink, ErrorCapture& errors, const Source& source, BlockCache* cache) {
    const std::size_t w = static_cast<std::size_t>(r.width);
    const int step = rowsPerRead(*ds.GetRasterBand(1), r.width, r.height);
    std::vector<float> band(w * std::size_t(step));
    std::vector<std::uint8_t> rgb;
    for (int row = 0; row < r.height; row += step) {
        const int rows = std::min(step, r.height - row);
        const std::span<float> samples(band.data(), w * std::size_t(rows));
        const std::string block = "rows " + std::to_string(row) + "+" + std::to_string(rows);
        const bool hit = cache && cache->get(block, std::as_writable_bytes(samples));
        if (!hit && (readRows(ds, request, row, rows, r.width, samples.data(), rgb) != CE_None || !errors.failure.empty()))
            return source.network ? rasterError(ErrorCode::SourceUnreachable, source.name,
                                                "rows " + std::to_string(row) + ".." + std::to_string(row + rows - 1) +
                                                    " could not be read: " + errors.all())
                                  : rasterError(ErrorCode::FileCorrupt, source.name, "truncated or corrupt pixel data: " + errors.failure);
        if (cache && !hit) cache->put(block, std::as_bytes(samples));  // as read, before conversion
        r.noData += conversion.apply(samples);
        if (grid.flipX)
            for (int z = 0; z < rows; ++z) std::reverse(samples.begin() + z * w, samples.begin() + (z + 1) * w);
        if (grid.flipZ)
            for (int z = 0; z < rows / 2; ++z)
                std::swap_ranges(samples.begin() + z * w, samples.begin() + (z + 1) * w, samples.begin() + (rows - 1 - z) * w);
        if (auto s = sink.rows(grid.flipZ ? r.height - row - rows : row, rows, samples); !s) return s;
    }
    return core::Ok{};
}

}  // namespace

// A source opened and checked, everything but its samples read (stream()'s and WindowReader's).
struct OpenedSource {
    GDALDatasetUniquePtr ds;
    Raster header;
    GeoGrid grid;
    Conversion conversion;
    std::optional<BlockCache> cache;
};

namespace {

core::Result<OpenedSource> openChecked(const Source& source, const ReadRequest& request, ErrorCapture& errors) {
    const std::string& name = source.name;
    auto opened = openSource(source, "heightmap", errors);
    if (!opened) return opened.error();
    GDALDatasetUniquePtr ds = std::move(opened).value();
    Raster r;
    r.width = ds->GetRasterXSize();
    r.height = ds->GetRasterYSize();
    if (auto s = checkSize(r.width, r.height, request.maxSize, name); !s) return s.error();
    const int bands = ds->GetRasterCount();
    if (bands < 1) return rasterError(ErrorCode::UnsupportedFormat, name, "has no raster band");
    const GDALDataType type = ds->GetRasterBand(1)->GetRasterDataType();
    r.sampleType = GDALGetDataTypeName(type);
    if (!realType(type))
        return rasterError(ErrorCode::UnsupportedFormat, name, "sample type " + r.sampleType + " is not supported");
    const std::string channels = std::to_string(bands) + (bands == 1 ? " channel" : " channels");
    if (request.encoding == Encoding::None) {
        // Three or more bands are colour, often elevation encoded across them, which one band
        // alone would turn to garbage; grey and alpha is a greyscale heightmap.
        if (bands > 2)
            return rasterError(ErrorCode::UnsupportedFormat, name,
                               "has " + channels + ": a heightmap has one (or grey and alpha); colour-encoded elevation "
                               "is decoded only when --encoding names it (terrarium or mapbox)");
        if (bands == 2)
            r.warnings.push_back("heightmap '" + name + "': has 2 channels; using the first as height");
    } else {
        for (int b = 1; b <= std::min(bands, 3); ++b)
            if (ds->GetRasterBand(b)->GetRasterDataType() != GDT_Byte || bands < 3)
                return rasterError(ErrorCode::UnsupportedFormat, name,
                                   std::string(encodingName(request.encoding)) + " encoding needs 8-bit RGB; this has " +
                                       channels + " of " + r.sampleType);
    }
    auto grid = readGeoGrid(*ds, name, r.warnings);
    if (!grid) return grid.error();
    r.geo = grid.value().geo;
    auto conversion = Conversion::of(*ds->GetRasterBand(1), request, name);
    if (!conversion) return conversion.error();
    r.noDataValue = conversion.value().noData();
    std::optional<BlockCache> cache = openSourceCache(source, *ds,
                                                      std::to_string(r.width) + "x" + std::to_string(r.height) + " " + r.sampleType +
                                                          " encoding " + std::string(encodingName(request.encoding)),
                                                      r.warnings);
    return OpenedSource{std::move(ds), std::move(r), grid.value(), conversion.value(), std::move(cache)};
}

core::Result<Raster> stream(const Source& source, const ReadRequest& request, RowSink& sink) {
    ErrorCapture errors;
    auto opened = openChecked(source, request, errors);
    if (!opened) return opened.error();
    OpenedSource& o = opened.value();
    Raster& r = o.header;
    std::optional<BlockCache>& cache = o.cache;
    if (auto s = sink.begin(r); !s) return s.error();
    const core::Status read = readBands(*o.ds, request, o.grid, o.conversion, r, sink, errors, source, cache ? &*cache : nullptr);
    if (cache) {
        cache->trim();
        r.cache = cache->counts();
    }
    if (!read) return read.error();
    for (const std::string& w : errors.warnings) r.warnings.push_back("heightmap '" + source.name + "': " + w);
    return std::move(r);
}

core::Result<Raster> read(const Source& source, const ReadRequest& request) {
    WholeRaster whole;
    return whole.take(stream(source, request, whole));
}

}  // namespace

core::Result<Raster> streamGdal(const Source& source, const ReadRequest& request, RowSink& sink) {
    return stream(source, request, sink);
}

WindowReader::WindowReader() = default;
WindowReader::~WindowReader() = default;
WindowReader::WindowReader(WindowReader&&) noexcept = default;
WindowReader& WindowReader::operator=(WindowReader&&) noexcept = default;

core::Result<WindowReader> WindowReader::open(const Source& source, const ReadRequest& request) {
    ErrorCapture errors;
    auto opened = openChecked(source, request, errors);
    if (!opened) return opened.error();
    WindowReader w;
    w.mSource = source;
    w.mRequest = request;
    w.mOpened = std::make_unique<OpenedSource>(std::move(opened).value());
    return w;
}

const Raster& WindowReader::header() const { return mOpened->header; }

int WindowReader::overviews() const { return mOpened->ds->GetRasterBand(1)->GetOverviewCount(); }

std::optional<CacheCounts> WindowReader::cacheCounts() const {
    return mOpened->cache ? std::optional(mOpened->cache->counts()) : std::nullopt;
}

core::Result<std::vector<float>> WindowReader::read(int x, int z, int width, int height, int outWidth, int outHeight) {
    OpenedSource& o = *mOpened;
    const Raster& r = o.header;
    // The file's window: the map's turned back where the file runs east to west or south up.
    const int fx = o.grid.flipX ? r.width - x - width : x, fz = o.grid.flipZ ? r.height - z - height : z;
    const std::size_t n = std::size_t(outWidth) * std::size_t(outHeight);
    std::vector<float> out(n);
    const std::string block = "window " + std::to_string(fx) + "," + std::to_string(fz) + " " + std::to_string(width) + "x" +
                              std::to_string(height) + " as " + std::to_string(outWidth) + "x" + std::to_string(outHeight);
    const bool hit = o.cache && o.cache->get(block, std::as_writable_bytes(std::span(out)));
    if (!hit) {
        ErrorCapture errors;
        CPLErr err = CE_None;
        if (mRequest.encoding == Encoding::None) {
            err = o.ds->GetRasterBand(1)->RasterIO(GF_Read, fx, fz, width, height, out.data(), outWidth, outHeight, GDT_Float32, 0, 0, nullptr);
        } else {
            std::vector<std::uint8_t> rgb(n * 3);
            int bands[3] = {1, 2, 3};
            err = o.ds->RasterIO(GF_Read, fx, fz, width, height, rgb.data(), outWidth, outHeight, GDT_Byte, 3, bands, 3, 3 * outWidth, 1,
                                 nullptr);
            for (std::size_t i = 0; i < n && err == CE_None; ++i)
                out[i] = static_cast<float>(decodeElevation(mRequest.encoding, rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2]));
        }
        if (err != CE_None || !errors.failure.empty())
            return rasterError(mSource.network ? ErrorCode::SourceUnreachable : ErrorCode::FileCorrupt, mSource.name,
                               "texels " + std::to_string(x) + "," + std::to_string(z) + " (" + std::to_string(width) + "x" +
                                   std::to_string(height) + ") could not be read: " + errors.all());
        if (o.cache) o.cache->put(block, std::as_bytes(std::span(out)));  // as read, before conversion
    }
    o.conversion.apply(out);
    const auto w = std::size_t(outWidth);
    if (o.grid.flipX)
        for (int row = 0; row < outHeight; ++row) std::reverse(out.begin() + std::ptrdiff_t(row * w), out.begin() + std::ptrdiff_t((row + 1) * w));
    if (o.grid.flipZ)
        for (int row = 0; row < outHeight / 2; ++row)
            std::swap_ranges(out.begin() + std::ptrdiff_t(row * w), out.begin() + std::ptrdiff_t((row + 1) * w),
                             out.begin() + std::ptrdiff_t((outHeight - 1 - row) * w));
    return out;
}

void WindowReader::trimCache() {
    if (mOpened->cache) mOpened->cache->trim();
}

core::Result<Raster> decodeGdal(std::string_view bytes, const std::string& name, const ReadRequest& request) {
    registerGdal();
    static std::atomic<unsigned> counter{0};
    // A folder per call, so concurrent decodes never share a name; the file name is the caller's.
    const std::string file = std::filesystem::path(name).filename().string();
    const std::string path = "/vsimem/tessera/" + std::to_string(counter++) + "/" + (file.empty() ? "input" : file);
    VSILFILE* f = VSIFileFromMemBuffer(path.c_str(), reinterpret_cast<GByte*>(const_cast<char*>(bytes.data())),
                                       static_cast<vsi_l_offset>(bytes.size()), FALSE);
    if (!f) return rasterError(ErrorCode::FileCorrupt, name, "cannot be staged in memory");
    VSIFCloseL(f);
    Source staged;  // bytes the caller holds: nothing past them to check
    staged.name = name;
    staged.gdalName = path;
    auto result = read(staged, request);
    VSIUnlink(path.c_str());
    return result;
}

}  // namespace tessera::raster
