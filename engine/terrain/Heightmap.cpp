// Heightmap loading and validation.
#include "engine/terrain/Heightmap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <span>

#include <glm/geometric.hpp>

#include "engine/core/Check.h"
#include "engine/core/ScratchMapping.h"
#include "engine/raster/ExrRaster.h"
#include "engine/raster/GdalRaster.h"
#include "engine/raster/VoidFill.h"
#include "engine/terrain/ContainerCheck.h"

namespace tessera::terrain {
namespace {

using core::ErrorCode;
using raster::rasterError;

// The container's declared sizes, before any decoder allocates for them: chunks and attributes
// inside the file, and the image within the texture limit (a declared 0 is the decoder's to judge).
core::Result<DeclaredSize> checkDeclared(const ReadAt& read, std::uint64_t size, const std::string& name,
                                         const HeightmapOptions& options) {
    const auto declared = checkDeclaredSizes(read, size, name);
    if (!declared) return declared.error();
    const DeclaredSize d = declared.value();
    if (d.width > options.maxSize || d.height > options.maxSize)
        if (auto s = raster::checkSize(d.width, d.height, options.maxSize, name); !s) return s.error();
    return d;
}

std::string position(std::size_t index, int width) {
    return "column " + std::to_string(index % width) + ", row " + std::to_string(index / width);
}

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", v);
    return text;
}

std::string spacingText(glm::dvec2 s) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6g x %.6g m", s.x, s.y);
    return text;
}

std::string bytesText(std::int64_t n) { return std::to_string(n) + " bytes"; }

// Heights scaled to metres in place, a run of samples at a time, and what was wrong with them.
class SampleScan {
public:
    explicit SampleScan(const HeightmapOptions& o) : mScale(o.heightScale), mOffset(o.heightOffset) {}
    /// `first`: the run's index in the map.
    void scale(std::span<float> samples, std::size_t first) {
        for (std::size_t i = 0; i < samples.size(); ++i) {
            if (std::isnan(samples[i]) && mVoids++ == 0) mFirstVoid = first + i;
            const float value = static_cast<float>(mOffset + mScale * samples[i]);
            if (!std::isfinite(value)) {
                if (mBad++ == 0) mFirstBad = first + i;
            } else {
                mMin = std::min(mMin, value);
                mMax = std::max(mMax, value);
            }
            samples[i] = value;
        }
    }
    /// Declared no-data is refused unless filling was asked for; voids left to fill (out of core,
    /// where nothing fills them) and whatever scales to NaN or infinity are refused.
    core::Status verdict(const raster::Raster& r, const HeightmapOptions& options, const std::string& name) const {
        if (r.noData > 0 && !options.fillVoids)
            return rasterError(ErrorCode::NoDataSample, name,
                               std::to_string(r.noData) + " no-data sample" + (r.noData > 1 ? "s" : "") + " (value " +
                                   number(r.noDataValue) + "), the first at " + position(mFirstVoid, r.width) +
                                   "; --fill-voids (scene: fill_voids = true) fills them");
        if (mVoids > 0 && options.fillVoids)
            return rasterError(ErrorCode::NoDataSample, name,
                               std::to_string(mVoids) + " void" + (mVoids > 1 ? "s" : "") + ", the first at " +
                                   position(mFirstVoid, r.width) + ": filling needs the whole map in memory, " +
                                   bytesText(std::int64_t(r.width) * r.height * 4) + " past the memory budget of " +
                                   bytesText(options.memoryBudget) +
                                   "; raise the budget or fill the file first (gdal_fillnodata.py)");
        if (mBad > 0)
            return rasterError(ErrorCode::NonFiniteSample, name,
                               std::to_string(mBad) + " NaN or infinite sample" + (mBad > 1 ? "s" : "") + ", the first at " +
                                   position(mFirstBad, r.width));
        return core::Ok{};
    }
    float min() const { return mMin; }
    float max() const { return mMax; }

private:
    double mScale, mOffset;
    std::size_t mVoids = 0, mFirstVoid = 0, mBad = 0, mFirstBad = 0;
    float mMin = std::numeric_limits<float>::infinity(), mMax = -std::numeric_limits<float>::infinity();
};

raster::ReadRequest request(const HeightmapOptions& options) { return {options.maxSize, options.encoding}; }

bool pastBudget(std::int64_t width, std::int64_t height, const HeightmapOptions& options) {
    return options.memoryBudget > 0 && width * height * std::int64_t(sizeof(float)) > options.memoryBudget;
}

struct LocalFile {
    DeclaredSize declared;
    bool exr = false;  // OpenEXR, which OpenImageIO reads whole
};

// A file on this machine before any decoder sees it: there, not a folder, not empty, and its
// container's declared sizes within the file and the size limit.
core::Result<LocalFile> checkLocalFile(const std::filesystem::path& path, const HeightmapOptions& options, const std::string& name) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return rasterError(ErrorCode::FileUnreadable, name, "no such file");
    if (std::filesystem::is_directory(path, ec)) return rasterError(ErrorCode::FileUnreadable, name, "is a directory");
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (size == 0) return rasterError(ErrorCode::FileCorrupt, name, "file is empty");
    std::ifstream file(path, std::ios::binary);
    const ReadAt read = [&](std::uint64_t offset, void* out, std::size_t n) {
        file.clear();
        return bool(file.seekg(static_cast<std::streamoff>(offset)).read(static_cast<char*>(out), static_cast<std::streamsize>(n)));
    };
    const auto declared = checkDeclared(read, size, name, options);
    if (!declared) return declared.error();
    char magic[4] = {};
    return LocalFile{declared.value(), read(0, magic, sizeof magic) && raster::isExr(std::string_view(magic, sizeof magic))};
}

}  // namespace

// What every way of loading shares once the samples are in metres: the checks that need all of
// them, and the map's description.
class HeightmapBuilder {
public:
    static core::Result<glm::dvec2> spacing(const raster::Raster& r, const HeightmapOptions& options, const std::string& name) {
        if (!std::isfinite(options.heightScale) || !std::isfinite(options.heightOffset))
            return rasterError(ErrorCode::InvalidValue, name, "height scale and offset must be finite");
        const glm::dvec2 spacing = options.texelSize ? *options.texelSize : r.geo ? r.geo->spacing : glm::dvec2(1.0);
        for (double s : {spacing.x, spacing.y})
            if (!(s > 0.0) || !std::isfinite(s) || !std::isfinite(float(s)) || float(s) == 0.0f)
                return rasterError(ErrorCode::InvalidValue, name, "texel size " + number(s) + " must be positive and finite");
        return spacing;
    }

    /// `spacing` as spacing() gave it.
    static core::Result<Heightmap> build(raster::Raster& r, const HeightmapOptions& options, const std::string& name,
                                         glm::dvec2 spacing, std::uint64_t filled, const SampleScan& scan,
                                         std::shared_ptr<const void> store, const float* data, bool outOfCore) {
        if (auto s = scan.verdict(r, options, name); !s) return s.error();
        Heightmap map;
        map.mWidth = r.width;
        map.mHeight = r.height;
        map.mSpacing = glm::vec2(spacing);
        map.mSpacingSource = spacingSource(r, options);
        map.mGeo = r.geo;
        if (!r.sampleType.empty()) map.mSampleType = r.sampleType;
        map.mFilledVoids = filled;
        map.mMin = scan.min();
        map.mMax = scan.max();
        map.mStore = std::move(store);
        map.mData = data;
        map.mOutOfCore = outOfCore;
        map.mName = name;
        map.mWarnings = std::move(r.warnings);
        return map;
    }

private:
    static std::string spacingSource(const raster::Raster& r, const HeightmapOptions& options) {
        if (options.texelSize) return "the texel size option";
        if (!r.geo) return "the default (the file is not georeferenced)";
        char where[160];
        if (r.geo->geographic)
            std::snprintf(where, sizeof where, "the file's georeferencing (%s, geographic, converted at %.3f%c)",
                          r.geo->crs.c_str(), std::abs(r.geo->latitude), r.geo->latitude < 0 ? 'S' : 'N');
        else
            std::snprintf(where, sizeof where, "the file's georeferencing (%s)", r.geo->crs.c_str());
        return where;
    }
};

namespace {

// A GDAL read that keeps the map in memory, or past the memory budget writes it band by band,
// scaled and checked, to a scratch file that is then mapped.
class LoadSink final : public raster::RowSink {
public:
    LoadSink(const HeightmapOptions& options, const std::string& name) : mOptions(options), mName(name), mScan(options) {}

    core::Status begin(const raster::Raster& header) override {
        mWidth = std::size_t(header.width);
        if (!pastBudget(header.width, header.height, mOptions)) return mWhole.begin(header);
        auto spacing = HeightmapBuilder::spacing(header, mOptions, mName);  // before any pixel
        if (!spacing) return spacing.error();
        mSpacing = spacing.value();
        const std::string past = "past the memory budget of " + bytesText(mOptions.memoryBudget) + ": ";
        std::error_code ec;
        const std::filesystem::path folder =
            mOptions.scratchFolder.empty() ? std::filesystem::temp_directory_path(ec) : mOptions.scratchFolder;
        if (ec) {
            const char* tmp = std::getenv("TMPDIR");
            return rasterError(ErrorCode::OutputFailed, mName,
                               past + "no temporary folder for the scratch file (TMPDIR '" + (tmp ? tmp : "") + "'): " + ec.message());
        }
        auto mapping = core::ScratchMapping::create(folder, mWidth * std::size_t(header.height) * sizeof(float));
        if (!mapping) return rasterError(ErrorCode::OutputFailed, mName, past + mapping.error().message);
        mMapping = std::make_shared<core::ScratchMapping>(std::move(mapping).value());
        return core::Ok{};
    }

    core::Status rows(int row, int count, std::span<float> samples) override {
        if (!mMapping) return mWhole.rows(row, count, samples);
        const std::size_t first = std::size_t(row) * mWidth;
        mScan.scale(samples, first);
        if (auto s = mMapping->write(first * sizeof(float), samples.data(), samples.size_bytes()); !s)
            return rasterError(ErrorCode::OutputFailed, mName, s.error().message);
        return core::Ok{};
    }

    core::Result<Heightmap> finish(core::Result<raster::Raster> read) {
        if (!mMapping) {
            auto whole = mWhole.take(std::move(read));
            if (!whole) return whole.error();
            return Heightmap::fromRaster(std::move(whole).value(), mOptions, mName);
        }
        if (!read) return read.error();
        if (auto s = mMapping->map(); !s) return rasterError(ErrorCode::OutputFailed, mName, s.error().message);
        if (mMapping->inMemory())
            read.value().warnings.push_back("heightmap '" + mName + "': its scratch file lies in memory (tmpfs), which "
                                            "it was to spare; set TMPDIR to a folder on disk");
        const auto* data = static_cast<const float*>(mMapping->data());
        return HeightmapBuilder::build(read.value(), mOptions, mName, mSpacing, 0, mScan, std::move(mMapping), data, true);
    }

private:
    const HeightmapOptions& mOptions;
    const std::string& mName;
    std::size_t mWidth = 0;
    glm::dvec2 mSpacing{1.0};
    SampleScan mScan;
    raster::WholeRaster mWhole;
    std::shared_ptr<core::ScratchMapping> mMapping;
};

}  // namespace

core::Result<Heightmap> Heightmap::load(const std::filesystem::path& path, const HeightmapOptions& options) {
    const std::string name = path.string();
    raster::registerGdal();
    const auto start = std::chrono::steady_clock::now();
    const raster::Traffic before = raster::networkTraffic();
    auto source = raster::resolveSource(name, raster::accessPolicy());
    if (!source) return source.error();
    if (source.value().local) {
        auto file = checkLocalFile(path, options, name);
        if (!file) return file.error();
        if (file.value().exr) {
            const DeclaredSize d = file.value().declared;
            if (pastBudget(d.width, d.height, options))
                return rasterError(ErrorCode::UnsupportedFormat, name,
                                   "OpenEXR is read whole, and its " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                                       " heights are past the memory budget of " + bytesText(options.memoryBudget) +
                                       "; convert it to GeoTIFF (gdal_translate) or raise the budget");
            auto r = raster::readExr(name, request(options));
            if (!r) return r.error();
            return fromRaster(std::move(r).value(), options, name);
        }
    }
    LoadSink sink(options, name);
    auto read = raster::streamGdal(source.value(), request(options), sink);
    const auto cache = read ? read.value().cache : std::nullopt;
    auto map = sink.finish(std::move(read));
    if (map && source.value().network)
        map.value().mFetched = raster::Fetched{source.value().service ? std::nullopt : std::optional(raster::networkTraffic() - before),
                                               std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(),
                                               cache};
    return map;
}

core::Result<Heightmap> Heightmap::decode(std::string_view bytes, const std::string& name, const HeightmapOptions& options) {
    if (bytes.empty()) return rasterError(ErrorCode::FileCorrupt, name, "file is empty");
    const ReadAt read = [&](std::uint64_t offset, void* out, std::size_t n) {
        if (offset > bytes.size() || n > bytes.size() - offset) return false;
        std::memcpy(out, bytes.data() + offset, n);
        return true;
    };
    if (auto s = checkDeclared(read, bytes.size(), name, options); !s) return s.error();
    auto r = raster::isExr(bytes) ? raster::decodeExr(bytes, name, request(options))
                                  : raster::decodeGdal(bytes, name, request(options));
    if (!r) return r.error();
    return fromRaster(std::move(r).value(), options, name);
}

core::Result<Heightmap> Heightmap::fromSamples(int width, int height, std::vector<float> samples,
                                               const HeightmapOptions& options, const std::string& name) {
    raster::Raster r;
    r.width = width;
    r.height = height;
    r.samples = std::move(samples);
    return fromRaster(std::move(r), options, name);
}

core::Result<Heightmap> Heightmap::fromRaster(raster::Raster r, const HeightmapOptions& options, const std::string& name) {
    if (auto size = raster::checkSize(r.width, r.height, options.maxSize, name); !size) return size.error();
    if (r.samples.size() != static_cast<std::size_t>(r.width) * r.height)
        return rasterError(ErrorCode::InvalidValue, name, "sample count does not match the size");
    const auto spacing = HeightmapBuilder::spacing(r, options, name);
    if (!spacing) return spacing.error();
    std::uint64_t filled = 0;
    if (options.fillVoids) {
        auto count = raster::fillVoids(r.samples, r.width, r.height, name);
        if (!count) return count.error();
        filled = count.value();
    }
    SampleScan scan(options);
    scan.scale(r.samples, 0);
    auto store = std::make_shared<std::vector<float>>(std::move(r.samples));
    const float* data = store->data();
    return HeightmapBuilder::build(r, options, name, spacing.value(), filled, scan, std::move(store), data, false);
}

glm::dvec3 Heightmap::placement() const {
    if (!mGeo || mGeo->geographic) return glm::dvec3(0.0);
    return {mGeo->origin.x * mGeo->metresPerUnit, 0.0, -mGeo->origin.y * mGeo->metresPerUnit};
}

std::string Heightmap::describe() const {
    char text[512];
    std::snprintf(text, sizeof text, "heightmap '%s': %dx%d %s samples, %.6g..%.6g m, texel %s from %s", mName.c_str(),
                  mWidth, mHeight, mSampleType.c_str(), mMin, mMax, spacingText(glm::dvec2(mSpacing)).c_str(),
                  mSpacingSource.c_str());
    std::string line = text;
    if (mGeo) {
        if (mGeo->geographic)
            std::snprintf(text, sizeof text, "; texel (0, 0) at %.6f%c %.6f%c", std::abs(mGeo->origin.y),
                          mGeo->origin.y < 0 ? 'S' : 'N', std::abs(mGeo->origin.x), mGeo->origin.x < 0 ? 'W' : 'E');
        else
            std::snprintf(text, sizeof text, "; texel (0, 0) at E %.3f N %.3f (world offset %.3f,0,%.3f)", mGeo->origin.x,
                          mGeo->origin.y, placement().x, placement().z);
        line += text;
    }
    if (mFilledVoids > 0)
        line += "; " + std::to_string(mFilledVoids) + " voids filled by inverse-distance interpolation from their rims";
    if (mOutOfCore) line += "; out of core: read by blocks into a mapped scratch file";
    if (mFetched)
        line += "; from a server: " +
                (mFetched->traffic ? std::to_string(mFetched->traffic->requests) + " requests, " + bytesText(mFetched->traffic->bytes)
                                   : std::string(raster::Fetched::kNotCounted)) +
                ", " + number(std::round(mFetched->waitMs)) + " ms" +
                (mFetched->cache ? "; " + raster::describe(*mFetched->cache) : "");
    return line;
}

core::Result<Heightmap> Heightmap::crop(int x, int z, int width, int height) const {
    char window[96];
    std::snprintf(window, sizeof window, "[%d,%d %dx%d]", x, z, width, height);
    if (x < 0 || z < 0 || width < 2 || height < 2 || x + width > mWidth || z + height > mHeight)
        return rasterError(ErrorCode::InvalidValue, mName, std::string("crop ") + window + " does not fit in the map");
    std::vector<float> samples;
    samples.reserve(static_cast<std::size_t>(width) * height);
    for (int row = z; row < z + height; ++row)
        samples.insert(samples.end(), mData + static_cast<std::ptrdiff_t>(row) * mWidth + x,
                       mData + static_cast<std::ptrdiff_t>(row) * mWidth + x + width);
    HeightmapOptions options;
    options.texelSize = glm::dvec2(mSpacing);
    options.maxSize = std::max(width, height);
    auto cropped = fromSamples(width, height, std::move(samples), options, mName + window);
    if (cropped) {
        cropped.value().mSpacingSource = mSpacingSource;
        cropped.value().mSampleType = mSampleType;
    }
    return cropped;
}

void Heightmap::write(const TexelRect& rect, std::span<const float> rows) {
    TESSERA_CHECK(!mOutOfCore && rect.x0 >= 0 && rect.z0 >= 0 && rect.x1 < mWidth && rect.z1 < mHeight &&
                      rows.size() == std::size_t(rect.width()) * std::size_t(rect.height()),
                  "heightmap '%s': write of %dx%d texels at %d,%d outside the map or of the wrong size", mName.c_str(), rect.width(),
                  rect.height(), rect.x0, rect.z0);
    float* data = const_cast<float*>(mData);  // built from samples into a vector this map's copies share
    for (int z = rect.z0; z <= rect.z1; ++z) {
        const auto row = rows.subspan(std::size_t(z - rect.z0) * std::size_t(rect.width()), std::size_t(rect.width()));
        std::copy(row.begin(), row.end(), data + std::size_t(z) * mWidth + rect.x0);
        const auto [lo, hi] = std::minmax_element(row.begin(), row.end());
        mMin = std::min(mMin, *lo);
        mMax = std::max(mMax, *hi);
    }
}

void Heightmap::releasePages() const {
    if (mOutOfCore) static_cast<const core::ScratchMapping*>(mStore.get())->release();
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
    const float dx = (at(xr, z) - at(xl, z)) / (float(xr - xl) * mSpacing.x);
    const float dz = (at(x, zd) - at(x, zu)) / (float(zd - zu) * mSpacing.y);
    return glm::normalize(glm::vec3(-dx, 1.0f, -dz));
}

}  // namespace tessera::terrain
