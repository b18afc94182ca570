// A heightfield in metres on a regular grid: loaded from PNG/TIFF/EXR through OpenImageIO, checked.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/core/Result.h"

namespace tessera::terrain {

struct HeightmapOptions {
    double heightScale = 1.0;   // metres per stored unit
    double heightOffset = 0.0;  // metres added after scaling
    double texelSize = 1.0;     // horizontal spacing in metres
    int maxSize = 16384;        // largest width or height accepted (GL_MAX_TEXTURE_SIZE)
};

class Heightmap {
public:
    /// Reads the first channel (warning when there are more), metres = offset + scale * stored.
    /// Refuses missing, unreadable or truncated files, sizes below 2 or above maxSize (before
    /// reading any pixel), unsupported sample types and NaN or infinite samples.
    static core::Result<Heightmap> load(const std::filesystem::path& path, const HeightmapOptions& options);
    /// The same from an encoded image already in memory (no file is touched); `name` names it in
    /// errors, and its extension picks the reader tried first.
    static core::Result<Heightmap> decode(std::string_view bytes, const std::string& name, const HeightmapOptions& options);
    /// Builds from samples already in stored units, with the same checks.
    static core::Result<Heightmap> fromSamples(int width, int height, std::vector<float> samples,
                                               const HeightmapOptions& options, const std::string& name);

    /// The window [x, x + width) x [z, z + height) as its own map, named "<name>[x,z wxh]";
    /// InvalidValue when the window leaves the map or is smaller than 2x2.
    core::Result<Heightmap> crop(int x, int z, int width, int height) const;

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    float texelSize() const { return mTexelSize; }
    /// Metres at texel (x, z); row z = 0 is the north edge.
    float at(int x, int z) const { return mMetres[static_cast<std::size_t>(z) * mWidth + x]; }
    /// Bilinear height in metres at a texel-space position, clamped to the map.
    float sample(float x, float z) const;
    /// Unit surface normal at texel (x, z) in model space: central differences inside, one-sided
    /// at the border (over the one texel there is, not half the gradient). The evaluation shader
    /// computes the same at every vertex.
    glm::vec3 normalAt(int x, int z) const;
    const std::vector<float>& metres() const { return mMetres; }
    float minHeight() const { return mMin; }
    float maxHeight() const { return mMax; }
    const std::string& name() const { return mName; }
    const std::vector<std::string>& warnings() const { return mWarnings; }
    void setWarnings(std::vector<std::string> warnings) { mWarnings = std::move(warnings); }

private:
    int mWidth = 0;
    int mHeight = 0;
    float mTexelSize = 1.0f;
    float mMin = 0.0f;
    float mMax = 0.0f;
    std::vector<float> mMetres;
    std::string mName;
    std::vector<std::string> mWarnings;
};

}  // namespace tessera::terrain
