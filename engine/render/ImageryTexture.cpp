#include "engine/render/ImageryTexture.h"

#include <algorithm>

#include <epoxy/gl.h>

namespace tessera::render {
namespace {

int mipLevels(glm::ivec2 size) {
    int levels = 1;
    for (int side = std::max(size.x, size.y); side > 1; side /= 2) ++levels;
    return levels;
}

}  // namespace

std::int64_t imageryBytes(glm::ivec2 size) {
    std::int64_t bytes = 0;
    for (int level = 0; level < mipLevels(size); ++level)
        bytes += std::int64_t(std::max(1, size.x >> level)) * std::max(1, size.y >> level) * 4;
    return bytes;
}

gl::Texture uploadImagery(const raster::Imagery& imagery, std::string_view label) {
    gl::Texture texture = gl::Texture::create(label, GL_TEXTURE_2D);
    glTextureStorage2D(texture.id(), mipLevels({imagery.width, imagery.height}), GL_RGBA8, imagery.width, imagery.height);
    glTextureSubImage2D(texture.id(), 0, 0, 0, imagery.width, imagery.height, GL_RGBA, GL_UNSIGNED_BYTE, imagery.rgba.data());
    glGenerateTextureMipmap(texture.id());
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    // Terrain seen at a grazing angle: without it, the trilinear footprint blurs the far imagery.
    if (epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") || epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic"))
        glTextureParameterf(texture.id(), GL_TEXTURE_MAX_ANISOTROPY_EXT, 8.0f);
    return texture;
}

}  // namespace tessera::render
