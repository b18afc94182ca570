// An offscreen framebuffer: half-float colour and 24-bit depth, optionally multisampled with a
// resolve target, read back bottom row last (image order).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/Result.h"
#include "engine/gl/GlObject.h"

namespace tessera::gl {

class OffscreenTarget {
public:
    /// samples 0 renders single-sampled; InvalidValue when the size or sample count is out of range.
    static core::Result<OffscreenTarget> create(int width, int height, int samples);

    /// Binds for drawing and sets the viewport.
    void bind() const;
    /// RGBA8, rows top to bottom.
    std::vector<std::uint8_t> readRgba8() const;
    /// RGBA32F, rows top to bottom.
    std::vector<float> readRgbaFloat() const;

    int width() const { return mWidth; }
    int height() const { return mHeight; }

private:
    void resolve() const;
    template <class T>
    std::vector<T> read(GLenum type) const;

    int mWidth = 0, mHeight = 0, mSamples = 0;
    Framebuffer mDraw;
    Renderbuffer mColorMs, mDepth;
    Framebuffer mResolve;
    Texture mColor;
};

}  // namespace tessera::gl
