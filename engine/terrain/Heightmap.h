// A heightfield in metres on a regular grid, its spacing possibly different east and south: loaded
// through GDAL (OpenEXR through OpenImageIO), checked, voids refused or filled.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/raster/Raster.h"
#include "engine/raster/SourceAccess.h"

namespace tessera::terrain {

struct HeightmapOptions {
    double heightScale = 1.0;   // metres per stored unit
    double heightOffset = 0.0;  // metres added after scaling
    std::optional<glm::dvec2> texelSize;  // metres east and south; unset: the file's georeferencing, else 1
    int maxSize = 16384;        // largest width or height accepted (the CLI: render::loadableSide())
    raster::Encoding encoding = raster::Encoding::None;  // colour-encoded elevation to decode
    bool fillVoids = false;     // fill no-data and NaN samples instead of refusing the file
    // Bytes of heights a loaded map may hold in memory (0: any). A GDAL map past it is read by
    // blocks into a scratch file in scratchFolder (empty: the system's temporary folder, TMPDIR)
    // and mapped, so that the kernel pages it; see Heightmap::outOfCore().
    std::int64_t memoryBudget = 0;
    std::filesystem::path scratchFolder;
};

/// Options for square texels `texel` metres on a side, the common case in tests and tools.
inline HeightmapOptions squareTexels(double heightScale, double heightOffset, double texel, int maxSize = 16384) {
    HeightmapOptions o;
    o.heightScale = heightScale;
    o.heightOffset = heightOffset;
    o.texelSize = glm::dvec2(texel);
    o.maxSize = maxSize;
    return o;
}

/// Texels [x0, x1] x [z0, z1] of a map, inclusive.
struct TexelRect {
    int x0 = 0, z0 = 0, x1 = -1, z1 = -1;
    int width() const { return x1 - x0 + 1; }
    int height() const { return z1 - z0 + 1; }
};

class Heightmap {
public:
    /// Reads the first band (warning when there are two) in the file's height unit as metres,
    /// then metres = offset + scale * that. Refuses missing, unreadable or truncated files, sizes
    /// below 2 or above maxSize (before reading any pixel), unsupported sample types, declared
    /// no-data (NoDataSample) and NaN (NonFiniteSample) samples unless fillVoids, and infinities.
    /// Past the memory budget the same checks run band by band; refused there too: voids to fill
    /// (filling needs the whole map) and OpenEXR files (read whole).
    static core::Result<Heightmap> load(const std::filesystem::path& path, const HeightmapOptions& options);
    /// The same from an encoded image already in memory (no file is touched); `name` names it in
    /// errors, and its extension picks the reader tried first.
    static core::Result<Heightmap> decode(std::string_view bytes, const std::string& name, const HeightmapOptions& options);
    /// Builds from samples already in stored units, with the same checks.
    static core::Result<Heightmap> fromSamples(int width, int height, std::vector<float> samples,
                                               const HeightmapOptions& options, const std::string& name);
    /// Builds from what a reader returned (samples in metres, voids as NaN), with the same checks.
    static core::Result<Heightmap> fromRaster(raster::Raster raster, const HeightmapOptions& options, const std::string& name);

    /// A map whose heights arrive as it is drawn (HeightStream): replaces texels `rect` with
    /// `rows` (its rows, metres, finite), widening the height range to hold them. The store is
    /// shared by copies, so they see it too: a streamed map's owner alone writes it, between frames.
    /// In memory only (not outOfCore()).
    void write(const TexelRect& rect, std::span<const float> rows);

    /// The window [x, x + width) x [z, z + height) as its own map, named "<name>[x,z wxh]";
    /// InvalidValue when the window leaves the map or is smaller than 2x2.
    core::Result<Heightmap> crop(int x, int z, int width, int height) const;

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    /// Metres between texel centres: x east, y south (the model's z).
    glm::vec2 spacing() const { return mSpacing; }
    /// Where the spacing came from, e.g. "the file's georeferencing (WGS 84, geographic, at 27.500 N)".
    const std::string& spacingSource() const { return mSpacingSource; }
    const std::optional<raster::GeoReference>& geo() const { return mGeo; }
    /// Where a projected CRS puts texel (0, 0) in a world of x east, z south: (easting, 0,
    /// -northing) in metres; the origin for geographic or unreferenced maps (no flat placement).
    glm::dvec3 placement() const;
    const std::string& sampleType() const { return mSampleType; }
    std::uint64_t filledVoids() const { return mFilledVoids; }
    /// For a map read from a server: the requests, bytes and wait its read took.
    const std::optional<raster::Fetched>& fetched() const { return mFetched; }
    /// One line for the log: size, sample type, height range, spacing and its source, voids filled.
    std::string describe() const;
    /// Metres at texel (x, z); row z = 0 is the north edge.
    float at(int x, int z) const { return mData[static_cast<std::size_t>(z) * mWidth + x]; }
    /// Bilinear height in metres at a texel-space position, clamped to the map.
    float sample(float x, float z) const;
    /// The same at a model-space position in metres (x east, z south).
    float heightAt(double x, double z) const {
        return sample(static_cast<float>(x / mSpacing.x), static_cast<float>(z / mSpacing.y));
    }
    /// Texel (x, z) in model space: metres east, height, metres south.
    glm::dvec3 modelPoint(int x, int z) const { return {x * double(mSpacing.x), at(x, z), z * double(mSpacing.y)}; }
    /// Unit surface normal at texel (x, z) in model space: central differences inside, one-sided
    /// at the border (over the one texel there is, not half the gradient). The evaluation shader
    /// computes the same at every vertex.
    glm::vec3 normalAt(int x, int z) const;
    std::span<const float> metres() const { return {mData, static_cast<std::size_t>(mWidth) * mHeight}; }
    /// What the heights take, in memory or mapped.
    std::int64_t bytes() const { return std::int64_t(mWidth) * mHeight * std::int64_t(sizeof(float)); }
    /// Whether the heights lie in a mapped scratch file (past HeightmapOptions::memoryBudget)
    /// rather than in memory.
    bool outOfCore() const { return mOutOfCore; }
    /// Out of core, hands the pages read so far back to the kernel (reads fault them in again);
    /// in memory, nothing.
    void releasePages() const;
    float minHeight() const { return mMin; }
    float maxHeight() const { return mMax; }
    const std::string& name() const { return mName; }
    const std::vector<std::string>& warnings() const { return mWarnings; }

private:
    friend class HeightmapBuilder;
    int mWidth = 0;
    int mHeight = 0;
    glm::vec2 mSpacing{1.0f};
    std::string mSpacingSource;
    std::optional<raster::GeoReference> mGeo;
    std::string mSampleType = "Float32";
    std::uint64_t mFilledVoids = 0;
    std::optional<raster::Fetched> mFetched;
    float mMin = 0.0f;
    float mMax = 0.0f;
    // Immutable once built, so copies share it: a vector or a mapping, which mData points into.
    std::shared_ptr<const void> mStore;
    const float* mData = nullptr;
    bool mOutOfCore = false;
    std::string mName;
    std::vector<std::string> mWarnings;
};

}  // namespace tessera::terrain
