// Tables as texture buffers.
#include "engine/render/TableTexture.h"

#include <string>

namespace tessera::render {

TableTexture makeTable(FrameBuffer id, std::initializer_list<std::span<const float>> parts) {
    std::size_t floats = 0;
    for (const auto& part : parts) floats += part.size();
    TableTexture t{gl::Buffer::create(frameBufferName(id)), gl::Texture::create(frameBufferName(id), GL_TEXTURE_BUFFER)};
    const auto bytes = static_cast<std::size_t>(tableBytes(std::int64_t(floats)));
    glNamedBufferStorage(t.buffer.id(), static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
    std::size_t at = 0;
    for (const auto& part : parts) {
        glNamedBufferSubData(t.buffer.id(), static_cast<GLintptr>(at), static_cast<GLsizeiptr>(part.size_bytes()), part.data());
        at += part.size_bytes();
    }
    const float zeros[4] = {};
    if (bytes > at) glNamedBufferSubData(t.buffer.id(), static_cast<GLintptr>(at), static_cast<GLsizeiptr>(bytes - at), zeros);
    glTextureBuffer(t.texture.id(), GL_RGBA32F, t.buffer.id());
    return t;
}

const TableParts* tableOf(const terrain::TableSpan& span, const terrain::ErrorBounds& bounds, std::size_t& firstFloat) {
    for (const TableParts& t : kTableParts) {
        std::size_t before = 0;
        for (const auto part : t.parts) {
            if (!part) break;
            if (part == span.table) {
                firstFloat = before + span.first;
                return &t;
            }
            before += (bounds.*part).size();
        }
    }
    return nullptr;
}

void setTableSamplers(const gl::Program& program, bool errorTables) {
    for (std::size_t i = 0; i < std::size(kTables); ++i)
        if (errorTables || kTables[i].id == FrameBuffer::PatchBounds) program.set(kTables[i].sampler, int(kFirstTableUnit + i));
}

core::Status tablesFit(const FramePlan& plan, const gl::ContextInfo& info) {
    for (const PlannedBuffer& b : plan.buffers) {
        if (tableIndex(b.id) == std::size(kTables) || b.bytes / 16 <= info.maxTextureBufferTexels) continue;
        return core::makeError(core::ErrorCode::InvalidValue,
                               "the " + std::string(frameBufferName(b.id)) + " would take " + std::to_string(b.bytes) +
                                   " bytes, past this driver's GL_MAX_TEXTURE_BUFFER_SIZE of " +
                                   std::to_string(info.maxTextureBufferTexels) +
                                   " texels of 16 bytes: draw the map in larger patches (--patch-texels)");
    }
    return core::Ok{};
}

}  // namespace tessera::render
