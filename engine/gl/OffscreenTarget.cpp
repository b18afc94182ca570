// Offscreen framebuffer set-up and read-back.
#include "engine/gl/OffscreenTarget.h"

#include <algorithm>
#include <string>

#include "engine/core/Check.h"
#include "engine/gl/TopDownRows.h"

namespace tessera::gl {

core::Result<OffscreenTarget> OffscreenTarget::create(int width, int height, int samples, bool worldPosition,
                                                        bool floatDepth, bool edgeData) {
    GLint maxSize = 0, maxSamples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 1 || height < 1 || width > maxSize || height > maxSize)
        return core::makeError(core::ErrorCode::InvalidValue,
                               "frame size " + size + " is outside 1.." + std::to_string(maxSize));
    if (samples < 0 || samples > maxSamples)
        return core::makeError(core::ErrorCode::InvalidValue, "MSAA samples " + std::to_string(samples) +
                                                                  " is outside 0.." + std::to_string(maxSamples));
    if (worldPosition && samples > 0)
        return core::makeError(core::ErrorCode::InvalidValue, "a world-position target must be single-sampled");
    OffscreenTarget t;
    t.mWidth = width;
    t.mHeight = height;
    t.mSamples = samples;
    t.mColor = Texture::create("offscreen colour", GL_TEXTURE_2D);
    glTextureStorage2D(t.mColor.id(), 1, GL_RGBA16F, width, height);
    t.mResolve = Framebuffer::create("offscreen resolve");
    glNamedFramebufferTexture(t.mResolve.id(), GL_COLOR_ATTACHMENT0, t.mColor.id(), 0);

    t.mDepth = Renderbuffer::create("offscreen depth");
    const GLenum depthFormat = floatDepth ? GL_DEPTH_COMPONENT32F : GL_DEPTH_COMPONENT24;
    if (samples > 0) {
        t.mColorMs = Renderbuffer::create("offscreen colour MSAA");
        glNamedRenderbufferStorageMultisample(t.mColorMs.id(), samples, GL_RGBA16F, width, height);
        glNamedRenderbufferStorageMultisample(t.mDepth.id(), samples, depthFormat, width, height);
        t.mDraw = Framebuffer::create("offscreen MSAA");
        glNamedFramebufferRenderbuffer(t.mDraw.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.mColorMs.id());
    } else {
        glNamedRenderbufferStorage(t.mDepth.id(), depthFormat, width, height);
        t.mDraw = Framebuffer::create("offscreen");
        glNamedFramebufferTexture(t.mDraw.id(), GL_COLOR_ATTACHMENT0, t.mColor.id(), 0);
    }
    glNamedFramebufferRenderbuffer(t.mDraw.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.mDepth.id());
    if (worldPosition) {
        t.mWorld = Texture::create("offscreen world position", GL_TEXTURE_2D);
        glTextureStorage2D(t.mWorld.id(), 1, GL_RGBA32F, width, height);
        glNamedFramebufferTexture(t.mDraw.id(), GL_COLOR_ATTACHMENT1, t.mWorld.id(), 0);
    }
    if (edgeData) {
        // With the colour's samples (a framebuffer's attachments share them); the edges pass reads
        // one sample of each pixel, so normals and depths are never averaged across a silhouette.
        t.mEdgeData = Texture::create("offscreen edge data", samples > 0 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D);
        if (samples > 0) glTextureStorage2DMultisample(t.mEdgeData.id(), samples, GL_RGBA32F, width, height, GL_TRUE);
        else glTextureStorage2D(t.mEdgeData.id(), 1, GL_RGBA32F, width, height);
        glNamedFramebufferTexture(t.mDraw.id(), GL_COLOR_ATTACHMENT2, t.mEdgeData.id(), 0);
    }
    if (worldPosition || edgeData) {
        const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, worldPosition ? GLenum(GL_COLOR_ATTACHMENT1) : GLenum(GL_NONE),
                                  edgeData ? GLenum(GL_COLOR_ATTACHMENT2) : GLenum(GL_NONE)};
        glNamedFramebufferDrawBuffers(t.mDraw.id(), edgeData ? 3 : 2, buffers);
    }
    if (glCheckNamedFramebufferStatus(t.mDraw.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return core::makeError(core::ErrorCode::InvalidValue, "offscreen framebuffer " + size + " is incomplete");
    return t;
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, mDraw.id());
    glViewport(0, 0, mWidth, mHeight);
}

void OffscreenTarget::resolve() const {
    if (mSamples > 0)
        glBlitNamedFramebuffer(mDraw.id(), mResolve.id(), 0, 0, mWidth, mHeight, 0, 0, mWidth, mHeight,
                               GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

GLuint OffscreenTarget::colourTexture() const {
    resolve();
    return mColor.id();
}

void OffscreenTarget::clear(float r, float g, float b, float depth) const {
    const float colour[] = {r, g, b, 1.0f}, zero[] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearNamedFramebufferfv(mDraw.id(), GL_COLOR, 0, colour);
    if (mWorld) glClearNamedFramebufferfv(mDraw.id(), GL_COLOR, 1, zero);
    if (mEdgeData) glClearNamedFramebufferfv(mDraw.id(), GL_COLOR, 2, zero);
    glClearNamedFramebufferfv(mDraw.id(), GL_DEPTH, 0, &depth);
}

template <class T>
std::vector<T> OffscreenTarget::read(const Texture& texture, GLenum type) const {
    if (&texture == &mColor) resolve();
    std::vector<T> bottomUp(static_cast<std::size_t>(mWidth) * mHeight * 4);
    glGetTextureImage(texture.id(), 0, GL_RGBA, type, static_cast<GLsizei>(bottomUp.size() * sizeof(T)),
                      bottomUp.data());
    return topDownRows(bottomUp, mWidth, mHeight);
}

std::vector<std::uint8_t> OffscreenTarget::readRgba8() const { return read<std::uint8_t>(mColor, GL_UNSIGNED_BYTE); }
std::vector<float> OffscreenTarget::readRgbaFloat() const { return read<float>(mColor, GL_FLOAT); }

std::vector<float> OffscreenTarget::readDepth() const {
    TESSERA_CHECK(mSamples == 0, "readDepth(): the target is multisampled");
    std::vector<float> bottomUp(std::size_t(mWidth) * mHeight), topDown(bottomUp.size());
    GLint previous = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, mDraw.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, mWidth, mHeight, GL_DEPTH_COMPONENT, GL_FLOAT, bottomUp.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
    for (int y = 0; y < mHeight; ++y)
        std::copy_n(bottomUp.begin() + std::ptrdiff_t(y) * mWidth, mWidth,
                    topDown.begin() + std::ptrdiff_t(mHeight - 1 - y) * mWidth);
    return topDown;
}
std::vector<float> OffscreenTarget::readWorldPosition() const {
    return mWorld ? read<float>(mWorld, GL_FLOAT) : std::vector<float>{};
}

}  // namespace tessera::gl
