// Heights resident by view past a budget (render::HeightResidency): a budget that holds what a
// frame reads draws that frame bit for bit; a smaller one keeps the farthest tiles out and draws
// level-1 patches over them, still watertight with the predicted primitives; budgets that cannot
// work are refused by name.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/support/Scratch.h"
#include "tests/stability/Watertight.h"

using namespace tessera;
using terrain::LodPolicy;
using terrain::Spacing;

namespace {

// 1,025 texels a side in tiles of 257: 4 x 4 tiles, each two level-1 patches (128 texels) across,
// so that the level-1 patches inside a tile read that tile alone (a base patch also reads the
// texel beyond its sides, for the normals).
constexpr int kSide = 1025, kLimit = 257;
constexpr std::int64_t kTileBytes = std::int64_t(kLimit) * kLimit * 4;

terrain::Heightmap hills(int side = kSide) {
    std::vector<float> s(std::size_t(side) * side);
    for (int z = 0; z < side; ++z)
        for (int x = 0; x < side; ++x)
            s[std::size_t(z) * side + x] = float(600.0 * std::sin(x * 0.013) * std::cos(z * 0.011) + 40.0 * std::sin(x * 0.21 + z * 0.17));
    return terrain::Heightmap::fromSamples(side, side, std::move(s), terrain::squareTexels(1.0, 0.0, 30.0, 16384), "hills").value();
}

// The map as raw floats behind a GDAL VRT, to be read back through Heightmap::load().
std::filesystem::path writeRaw(const terrain::Heightmap& map) {
    const std::filesystem::path dir = test::scratchDir();
    std::ofstream(dir / "hills.f32", std::ios::binary)
        .write(reinterpret_cast<const char*>(map.metres().data()), std::streamsize(map.bytes()));
    std::ofstream(dir / "hills.vrt") << "<VRTDataset rasterXSize=\"" << map.width() << "\" rasterYSize=\"" << map.height()
                                     << "\"><VRTRasterBand dataType=\"Float32\" band=\"1\" subClass=\"VRTRawRasterBand\">"
                                     << "<SourceFilename relativeToVRT=\"1\">hills.f32</SourceFilename><PixelOffset>4</PixelOffset>"
                                     << "<LineOffset>" << 4 * map.width() << "</LineOffset><ByteOrder>LSB</ByteOrder>"
                                     << "</VRTRasterBand></VRTDataset>";
    return dir / "hills.vrt";
}

class ResidencyGLTest : public test::GlTest {};

render::TerrainSettings settings(LodPolicy policy, float knob, Spacing spacing = Spacing::Equal) {
    render::TerrainSettings s;
    s.key = {render::Shading::Phong, spacing, policy, render::kEffectCulling};
    s.knob = knob;
    s.viewportHeight = 120;
    return s;
}

// Low over one corner, looking across the map.
math::Camera lowCamera(const terrain::Heightmap& map) {
    math::CameraDesc d = terrain::overviewCamera(map, 4.0 / 3.0, 50.0);
    d.eye = {0.1 * kSide * 30.0, 1500.0, 0.1 * kSide * 30.0};
    d.target = {0.5 * kSide * 30.0, 0.0, 0.6 * kSide * 30.0};
    return math::Camera::create(d).value();
}

std::vector<unsigned char> pixels(int w, int h) {
    std::vector<unsigned char> p(std::size_t(w) * h * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
}

int baseDrawn(const render::TerrainRenderer& r) {
    int n = 0;
    for (const terrain::PatchNode& node : r.drawnPatches()) n += node.level == 0;
    return n;
}

}  // namespace

TEST_F(ResidencyGLTest, ABudgetHoldingTheFramesTilesDrawsItBitForBit) {
    const terrain::Heightmap map = hills();
    auto target = gl::OffscreenTarget::create(160, 120, 0);
    ASSERT_TRUE(target);
    target.value().bind();
    auto whole = test::terrainRig(map, 64, 0, nullptr, kLimit);
    ASSERT_TRUE(whole) << whole.error().message;
    const math::Camera camera = lowCamera(map);
    const auto s = settings(LodPolicy::Distance, 60.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ASSERT_TRUE(whole.value()->renderer.draw(camera, s));
    const auto expected = pixels(160, 120);
    const auto drawn = whole.value()->renderer.drawnPatches();
    // Fifteen of the sixteen tiles (under the map's bytes), at least what the frame reads.
    auto half = test::terrainRig(map, 64, 0, nullptr, kLimit, 15 * kTileBytes);
    ASSERT_TRUE(half) << half.error().message;
    const render::HeightResidency* resident = half.value()->renderer.residency();
    ASSERT_NE(resident, nullptr);
    EXPECT_EQ(resident->slots(), 15);
    EXPECT_EQ(resident->tiles().layers(), 16);
    std::vector<int> read;
    for (const terrain::PatchNode& n : drawn)
        if (n.level == 0)
            for (int t : resident->tilesOf(n.px, n.pz)) read.push_back(t);
    std::sort(read.begin(), read.end());
    read.erase(std::unique(read.begin(), read.end()), read.end());
    ASSERT_GT(read.size(), 1u);
    ASSERT_LE(read.size(), 15u);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ASSERT_TRUE(half.value()->renderer.draw(camera, s));
    EXPECT_EQ(half.value()->renderer.drawnPatches(), drawn);
    EXPECT_EQ(pixels(160, 120), expected);
    EXPECT_EQ(resident->resident(), int(read.size()));
    // The same frame again reads what is resident: nothing more is uploaded.
    const std::int64_t uploads = resident->uploads();
    ASSERT_TRUE(half.value()->renderer.draw(camera, s));
    EXPECT_EQ(resident->uploads(), uploads);
    // The map out of core, mapped from a scratch file that the tables, the pyramid and the
    // resident tiles read: the same frame.
    terrain::HeightmapOptions options = terrain::squareTexels(1.0, 0.0, 30.0, 16384);
    options.memoryBudget = 15 * kTileBytes;
    options.scratchFolder = test::scratchDir();
    const auto mapped = terrain::Heightmap::load(writeRaw(map), options);
    ASSERT_TRUE(mapped) << mapped.error().message;
    ASSERT_TRUE(mapped.value().outOfCore());
    auto outOfCore = test::terrainRig(mapped.value(), 64, 0, nullptr, kLimit, 15 * kTileBytes);
    ASSERT_TRUE(outOfCore) << outOfCore.error().message;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ASSERT_TRUE(outOfCore.value()->renderer.draw(camera, s));
    EXPECT_EQ(outOfCore.value()->renderer.drawnPatches(), drawn);
    EXPECT_EQ(pixels(160, 120), expected);
}

TEST_F(ResidencyGLTest, ASmallBudgetDrawsLevelOnePatchesOverTheFarTilesWatertight) {
    const terrain::Heightmap map = hills();
    auto target = gl::OffscreenTarget::create(96, 72, 0);
    ASSERT_TRUE(target);
    target.value().bind();
    auto whole = test::terrainRig(map, 64, 0, nullptr, kLimit);
    auto small = test::terrainRig(map, 64, 0, nullptr, kLimit, 3 * kTileBytes);
    ASSERT_TRUE(whole && small);
    const math::Camera camera = lowCamera(map);
    for (Spacing spacing : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd})
        for (auto [policy, knob] : {std::pair{LodPolicy::Distance, 60.0f}, {LodPolicy::EdgePixels, 3.0f}, {LodPolicy::ErrorBounded, 1.0f}}) {
            const std::string what = std::string(terrain::lodPolicyName(policy)) + " " + std::string(terrain::spacingName(spacing));
            const auto s = settings(policy, knob, spacing);
            ASSERT_TRUE(whole.value()->renderer.draw(camera, s)) << what;
            const int unbounded = baseDrawn(whole.value()->renderer);
            // Level and vertex capture: every shared edge bit for bit, generated = predicted.
            test::expectWatertight(small.value()->renderer, camera, s, what);
            const render::HeightResidency* resident = small.value()->renderer.residency();
            EXPECT_LE(resident->resident(), 3) << what;
            EXPECT_LT(baseDrawn(small.value()->renderer), unbounded) << what << ": the budget kept no base patch out";
            EXPECT_GT(baseDrawn(small.value()->renderer), 0) << what << ": the budget kept every base patch out";
        }
}

TEST_F(ResidencyGLTest, BudgetsThatCannotWorkAreRefusedByName) {
    // 1,065 texels: a last row and column of base patches 40 texels wide, under no level-1 patch,
    // whose tiles (the last two rows and columns of 5 x 5) must stay resident.
    const terrain::Heightmap cut = hills(1065);
    auto tiny = test::terrainRig(cut, 64, 0, nullptr, kLimit, 16 * kTileBytes);
    ASSERT_FALSE(tiny);
    EXPECT_NE(tiny.error().message.find("holds 16 tiles of 257^2 texels; the base patches along the map's far borders"), std::string::npos)
        << tiny.error().message;
    EXPECT_TRUE(test::terrainRig(cut, 64, 0, nullptr, kLimit, 17 * kTileBytes));
    const terrain::Heightmap map = hills();
    // Particles read heights anywhere: a frame with them is refused, not drawn over missing tiles.
    auto resident = test::terrainRig(map, 64, 0, nullptr, kLimit, 8 * kTileBytes);
    ASSERT_TRUE(resident);
    auto particles = settings(LodPolicy::Distance, 60.0f);
    particles.key.effects |= render::kEffectParticles;
    const auto refused = resident.value()->renderer.draw(lowCamera(map), particles);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("particles read the map's heights anywhere"), std::string::npos) << refused.error().message;
    // Without a tree whose second level samples the pyramid nothing can be kept out.
    auto grid = test::terrainRig(map, 64, 1, nullptr, kLimit, 8 * kTileBytes);
    ASSERT_FALSE(grid);
    EXPECT_NE(grid.error().message.find("samples the height pyramid"), std::string::npos) << grid.error().message;
}
