// One headless debug context for the whole GL test binary, and a fixture that fails a test on any
// GL error the KHR_debug callback reports.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/render/ProgramCache.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/Terrain.h"
#include "engine/terrain/TessLevels.h"

namespace tessera::test {

const gl::ContextInfo& contextInfo();
/// The context's program cache, shared by every test (as by every renderer on one context).
render::ProgramCache& programs();

/// A terrain and its renderer on the shared cache, kept in place (the renderer refers to the terrain).
struct TerrainRig {
    terrain::Terrain terrain;
    render::TerrainRenderer renderer;
};
/// A rig over `map` (which must outlive it) with `levels` patch sizes from patchTexels up, on
/// `cache` (programs() unless given: a test that counts GL objects brings its own), its heights
/// tiled past `textureLimit` texels a side (0: the context's limit), at most heightBudget bytes
/// of them on the GPU (0: all; TerrainRenderer::create()), its error tables against `reference`.
core::Result<std::unique_ptr<TerrainRig>> terrainRig(const terrain::Heightmap& map, int patchTexels, int levels = 1,
                                                     render::ProgramCache* cache = nullptr, int textureLimit = 0,
                                                     std::int64_t heightBudget = 0,
                                                     terrain::ErrorReference reference = terrain::ErrorReference::Data);

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
};

}  // namespace tessera::test

namespace tessera::terrain {
/// Test names show the spacing, not its bytes.
void PrintTo(Spacing spacing, std::ostream* os);
}  // namespace tessera::terrain
