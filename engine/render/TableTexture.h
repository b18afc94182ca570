// The error tables and patch bounds on the GPU: each an immutable buffer read through a GL_RGBA32F
// texture buffer, four floats a texel (shaders/terrain/tables.glsl), since a texture buffer
// addresses GL_MAX_TEXTURE_BUFFER_SIZE texels where a storage block holds only
// GL_MAX_SHADER_STORAGE_BLOCK_SIZE bytes: 2 GiB against 128 MiB on llvmpipe, whose blocks a
// 16,801^2 map's ring table (460 MB) passes, and past which its reads crashed.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <span>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/gl/GlObject.h"
#include "engine/gl/Program.h"
#include "engine/render/FramePlan.h"
#include "engine/terrain/ErrorBounds.h"

namespace tessera::render {

struct TableTexture {
    gl::Buffer buffer;
    gl::Texture texture;
};

/// The tables' first texture unit; each table's sampler takes the unit kFirstTableUnit + its
/// index in kTables.
inline constexpr unsigned kFirstTableUnit = 2;
struct TableSampler {
    FrameBuffer id;
    const char* sampler;  // its samplerBuffer in shaders/terrain/lod.glsl (patch bounds also in terrain.glsl)
};
inline constexpr TableSampler kTables[] = {
    {FrameBuffer::EdgeErrors, "u_edgeErrors"},       {FrameBuffer::EdgeRanges, "u_edgeRanges"},
    {FrameBuffer::InteriorErrors, "u_interiorErrors"}, {FrameBuffer::PatchBounds, "u_patchBounds"},
    {FrameBuffer::RingWindowErrors, "u_ringWindow"},  {FrameBuffer::RingErrors, "u_rings"},
    {FrameBuffer::Quarters, "u_quarters"}};

/// The position of table `id` in kTables (its unit less kFirstTableUnit); std::size(kTables) for a
/// buffer that is not a table.
constexpr std::size_t tableIndex(FrameBuffer id) {
    std::size_t i = 0;
    while (i < std::size(kTables) && kTables[i].id != id) ++i;
    return i;
}

/// The ErrorBounds tables each GPU table holds, one after the other.
struct TableParts {
    FrameBuffer id;
    terrain::ErrorBounds::Table terrain::ErrorBounds::* parts[2];  // the second may be null
};
inline constexpr TableParts kTableParts[] = {
    {FrameBuffer::EdgeErrors, {&terrain::ErrorBounds::edgeError, nullptr}},
    {FrameBuffer::EdgeRanges, {&terrain::ErrorBounds::edgeMinMax, &terrain::ErrorBounds::edgeShift}},
    {FrameBuffer::InteriorErrors, {&terrain::ErrorBounds::interiorError, nullptr}},
    {FrameBuffer::PatchBounds, {&terrain::ErrorBounds::patchBounds, nullptr}},
    {FrameBuffer::RingWindowErrors, {&terrain::ErrorBounds::ringWindowError, nullptr}},
    {FrameBuffer::RingErrors, {&terrain::ErrorBounds::ringError, &terrain::ErrorBounds::subTexel}},
    {FrameBuffer::Quarters, {&terrain::ErrorBounds::quarterError, &terrain::ErrorBounds::quarterMinMax}}};

/// The GPU table that holds `span`'s table and the span's first float in it; null where none does.
const TableParts* tableOf(const terrain::TableSpan& span, const terrain::ErrorBounds& bounds, std::size_t& firstFloat);

/// A table of `floats` floats in whole texels of four.
constexpr std::int64_t tableBytes(std::int64_t floats) { return (floats + 3) / 4 * 16; }

/// The parts one after the other, zero-padded to whole texels.
TableTexture makeTable(FrameBuffer id, std::initializer_list<std::span<const float>> parts);

/// Points the program's samplers at the tables' units: every table's for error-bounded LOD, else
/// the patch bounds' alone (culling, the world-position check).
void setTableSamplers(const gl::Program& program, bool errorTables);

/// Every table the plan holds within the context's GL_MAX_TEXTURE_BUFFER_SIZE; else an error
/// naming the table, its size and the limit.
core::Status tablesFit(const FramePlan& plan, const gl::ContextInfo& info);

}  // namespace tessera::render
