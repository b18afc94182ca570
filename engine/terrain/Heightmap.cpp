// Heightmap loading and validation.
#include "engine/terrain/Heightmap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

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
core::Status checkDeclared(const ReadAt& read, std::uint64_t size, const std::string& name, const HeightmapOptions& options) {
    const auto declared = checkDeclaredSizes(read, size, name);
    if (!declared) return declared.error();
    const DeclaredSize d = declared.value();
    if (d.width > options.maxSize || d.height > options.maxSize)
        return raster::checkSize(d.width, d.height, options.maxSize, name);
    return core::Ok{};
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

// Declared no-data is refused unless filling was asked for; filling takes NaN samples too.
core::Status resolveVoids(raster::Raster& r, const HeightmapOptions& options, const std::string& name, std::uint64_t& filled) {
    if (r.noData > 0 && !options.fillVoids) {
        const auto first = std::find_if(r.samples.begin(), r.samples.end(), [](float v) { return std::isnan(v); });
        return rasterError(ErrorCode::NoDataSample, name,
                           std::to_string(r.noData) + " no-data sample" + (r.noData > 1 ? "s" : "") + " (value " +
                               number(r.noDataValue) + "), the first at " +
                               position(static_cast<std::size_t>(first - r.samples.begin()), r.width) +
                               "; --fill-voids (scene: fill_voids = true) fills them");
    }
    if (!options.fillVoids) return core::Ok{};
    auto count = raster::fillVoids(r.samples, r.width, r.height, name);
    if (!count) return count.error();
    filled = count.value();
    return core::Ok{};
}

raster::ReadRequest request(const HeightmapOptions& options) { return {options.maxSize, options.encoding}; }

}  // namespace

core::Result<Heightmap> Heightmap::load(const std::filesystem::path& path, const HeightmapOptions& options) {
    const std::string name = path.string();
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
    if (auto s = checkDeclared(read, size, name, options); !s) return s.error();
    char magic[4] = {};
    const bool exr = read(0, magic, sizeof magic) && raster::isExr(std::string_view(magic, sizeof magic));
    auto r = exr ? raster::readExr(name, request(options)) : raster::readGdal(name, request(options));
    if (!r) return r.error();
    return fromRaster(std::move(r).value(), options, name);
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
    if (!std::isfinite(options.heightScale) || !std::isfinite(options.heightOffset))
        return rasterError(ErrorCode::InvalidValue, name, "height scale and offset must be finite");
    const glm::dvec2 spacing = options.texelSize ? *options.texelSize : r.geo ? r.geo->spacing : glm::dvec2(1.0);
    for (double s : {spacing.x, spacing.y})
        if (!(s > 0.0) || !std::isfinite(s) || !std::isfinite(float(s)) || float(s) == 0.0f)
            return rasterError(ErrorCode::InvalidValue, name, "texel size " + number(s) + " must be positive and finite");
    std::uint64_t filled = 0;
    if (auto s = resolveVoids(r, options, name, filled); !s) return s.error();

    std::size_t bad = 0, firstBad = 0;
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
        const double metres = options.heightOffset + options.heightScale * r.samples[i];
        const float value = static_cast<float>(metres);
        if (!std::isfinite(value)) {
            if (bad++ == 0) firstBad = i;
        }
        r.samples[i] = value;
    }
    if (bad > 0)
        return rasterError(ErrorCode::NonFiniteSample, name,
                           std::to_string(bad) + " NaN or infinite sample" + (bad > 1 ? "s" : "") + ", the first at " +
                               position(firstBad, r.width));

    Heightmap map;
    map.mWidth = r.width;
    map.mHeight = r.height;
    map.mSpacing = glm::vec2(spacing);
    if (options.texelSize) {
        map.mSpacingSource = "the texel size option";
    } else if (r.geo) {
        char where[160];
        if (r.geo->geographic)
            std::snprintf(where, sizeof where, "the file's georeferencing (%s, geographic, converted at %.3f%c)",
                          r.geo->crs.c_str(), std::abs(r.geo->latitude), r.geo->latitude < 0 ? 'S' : 'N');
        else
            std::snprintf(where, sizeof where, "the file's georeferencing (%s)", r.geo->crs.c_str());
        map.mSpacingSource = where;
    } else {
        map.mSpacingSource = "the default (the file is not georeferenced)";
    }
    map.mGeo = r.geo;
    if (!r.sampleType.empty()) map.mSampleType = r.sampleType;
    map.mFilledVoids = filled;
    const auto [lo, hi] = std::minmax_element(r.samples.begin(), r.samples.end());
    map.mMin = *lo;
    map.mMax = *hi;
    map.mMetres = std::move(r.samples);
    map.mName = name;
    map.mWarnings = std::move(r.warnings);
    return map;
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
        samples.insert(samples.end(), mMetres.begin() + static_cast<std::ptrdiff_t>(row) * mWidth + x,
                       mMetres.begin() + static_cast<std::ptrdiff_t>(row) * mWidth + x + width);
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
