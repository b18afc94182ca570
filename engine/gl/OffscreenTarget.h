// An offscreen framebuffer: half-float colour and 24-bit or float depth, optionally multisampled with a
// resolve target, optionally a float world-position target; read back top row first.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/Result.h"
#include "engine/gl/GlObject.h"

namespace tessera::gl {

class OffscreenTarget {
public:
    /// samples 0 renders single-sampled; InvalidValue when the size or sample count is out of range.
    /// worldPosition adds a RGBA32F target at colour attachment 1 (single-sampled only: resolving
    /// would average positions).
    /// floatDepth: a 32-bit float depth buffer (reversed-Z) instead of 24-bit fixed point.
    /// edgeData adds a RGBA32F target at colour attachment 2 for the edges pass, multisampled with
    /// the colour (the pass reads one sample a pixel: shaders/render/edges.glsl).
    static core::Result<OffscreenTarget> create(int width, int height, int samples, bool worldPosition = false,
                                                bool floatDepth = false, bool edgeData = false);

    /// Binds for drawing and sets the viewport.
    void bind() const;
    /// Clears colour to `rgb`, world position and edge data to zero (uncovered) and depth to
    /// `depth` (the far plane's: math::farDepth()).
    void clear(float r, float g, float b, float depth = 1.0f) const;
    /// World positions, alpha 1 or more where the surface covers the pixel (the terrain shader's
    /// EFFECT_WORLD_POSITION says what 2 means); rows top to bottom.
    std::vector<float> readWorldPosition() const;
    /// RGBA8, rows top to bottom.
    std::vector<std::uint8_t> readRgba8() const;
    /// RGBA32F, rows top to bottom.
    std::vector<float> readRgbaFloat() const;
    /// Window depth, one value a pixel, rows top to bottom (single-sampled targets only).
    std::vector<float> readDepth() const;

    /// The colour as a single-sampled texture (resolved first when multisampled), for a pass
    /// that reads the frame (render::present()).
    GLuint colourTexture() const;

    int width() const { return mWidth; }
    int height() const { return mHeight; }

private:
    void resolve() const;
    template <class T>
    std::vector<T> read(const Texture& texture, GLenum type) const;

    int mWidth = 0, mHeight = 0, mSamples = 0;
    Framebuffer mDraw;
    Renderbuffer mColorMs, mDepth;
    Framebuffer mResolve;
    Texture mColor;
    Texture mWorld;  // only with worldPosition
    Texture mEdgeData;  // only with edgeData
};

}  // namespace tessera::gl
