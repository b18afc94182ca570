// The error tables and patch bounds as GL_RGBA32F texture buffers, four floats a texel: a texture
// buffer addresses GL_MAX_TEXTURE_BUFFER_SIZE texels (2 GiB of floats on llvmpipe), where a
// storage block holds only GL_MAX_SHADER_STORAGE_BLOCK_SIZE bytes (128 MiB there, which the ring
// table of a 16,801^2 map passes). Texture units from render::kFirstTableUnit on.
#ifndef TERRAIN_TABLES_GLSL
#define TERRAIN_TABLES_GLSL
float tableAt(samplerBuffer table, int i) { return texelFetch(table, i >> 2)[i & 3]; }
#endif
