// Soak: 5,000 small headless frames with the settings changing every frame and the renderer and
// its target rebuilt every 500; resident memory and the live GL object count must stay flat, and a
// probe frame drawn after every cycle must equal the one drawn before the first, bit for bit (state
// one frame leaves behind, such as a depth mode or polygon mode, shows up there).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <vector>

#include <malloc.h>

#include <gtest/gtest.h>

#include "engine/core/ResidentMemory.h"
#include "engine/gl/GlObject.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;

namespace {

// After handing the allocator's free pages back (glibc's malloc_trim), so that what it merely
// keeps cached does not count.
double residentMiB() {
    malloc_trim(0);
    return double(core::residentBytes()) / (1024.0 * 1024.0);
}

class SoakGLTest : public test::GlTest {};

// One fixed frame from a fresh renderer, program cache and target: Gooch with the wireframe overlay, so both
// passes and the GL state they set are in it; triangles several pixels wide, so that a pass drawn
// in a leaked polygon mode or depth state shows.
std::vector<std::uint8_t> probeFrame(const terrain::Heightmap& map, const math::CameraDesc& camera) {
    render::ProgramCache programs;
    auto renderer = test::terrainRig(map, 16, 1, &programs);
    auto target = gl::OffscreenTarget::create(96, 96, 0);
    EXPECT_TRUE(renderer && target);
    if (!renderer || !target) return {};
    target.value().bind();
    target.value().clear(0.5f, 0.6f, 0.7f);
    render::TerrainSettings s;
    s.key = {render::Shading::Gooch, terrain::Spacing::FractionalOdd, terrain::LodPolicy::Distance, render::kEffectCulling};
    s.knob = 20.0f;
    s.viewportHeight = 96;
    s.wireframeOverlay = true;
    EXPECT_TRUE(renderer.value()->renderer.draw(math::Camera::create(camera).value(), s));
    return target.value().readRgba8();
}

TEST_F(SoakGLTest, FiveThousandFramesKeepMemoryAndGlObjectsFlat) {
    const auto map = test::shippedHills().crop(96, 96, 33, 33).value();
    const auto baseCamera = terrain::overviewCamera(map, 1.0, 50.0);
    const terrain::Spacing spacings[] = {terrain::Spacing::Equal, terrain::Spacing::FractionalEven, terrain::Spacing::FractionalOdd};
    const terrain::LodPolicy policies[] = {terrain::LodPolicy::Uniform, terrain::LodPolicy::Distance,
                                           terrain::LodPolicy::EdgePixels, terrain::LodPolicy::ErrorBounded};
    const int before = gl::liveObjectCount();
    const std::vector<std::uint8_t> probe = probeFrame(map, baseCamera);
    ASSERT_EQ(gl::liveObjectCount(), before) << "the probe frame leaves GL objects behind";
    // Resident memory after each cycle, the allocator's free pages handed back first: without that
    // it moved 20 MiB up and down from cycle to cycle (one sample after the second cycle read
    // anything from 292 to 316 MiB); with it, within 1 MiB. The highest of cycles 1-4 (after 1,000
    // to 2,500 frames, the driver's caches made) against the highest of cycles 5-9.
    double warmMiB = 0.0, endMiB = 0.0;
    for (int cycle = 0; cycle < 10; ++cycle) {
        {
            render::ProgramCache programs;  // its own, so that the programs must go with the cycle too
            auto renderer = test::terrainRig(map, 16, 1, &programs);
            ASSERT_TRUE(renderer);
            auto target = gl::OffscreenTarget::create(32, 32, 0, cycle % 2 == 1, cycle % 3 == 1);
            ASSERT_TRUE(target);
            target.value().bind();
            for (int i = 0; i < 500; ++i) {
                const int frame = cycle * 500 + i;
                math::CameraDesc d = baseCamera;
                d.eye.x += 40.0 * std::sin(frame * 0.01);
                d.depth = frame % 5 == 0 ? math::DepthMode::ReversedZ : math::DepthMode::Classic;
                const auto camera = math::Camera::create(d).value();
                render::TerrainSettings s;
                s.key = {static_cast<render::Shading>(frame % 3), spacings[frame % 3], policies[(frame / 3) % 4],
                         (frame % 2 ? render::kEffectCulling : 0u) | (frame % 7 == 0 ? render::kEffectLevelCapture : 0u)};
                s.knob = s.key.policy == terrain::LodPolicy::Uniform ? 1.0f + float(frame % 17) : 2.0f + float(frame % 5);
                s.viewportHeight = 32;
                s.wireframeOverlay = frame % 11 == 0;
                target.value().clear(0.5f, 0.6f, 0.7f, math::farDepth(d.depth));
                const auto stats = renderer.value()->renderer.draw(camera, s);
                ASSERT_TRUE(stats) << "frame " << frame << ": " << stats.error().message;
                if (frame % 7 == 0) {
                    ASSERT_EQ(stats.value().predictedFromLevels, stats.value().counts.primitivesGenerated) << "frame " << frame;
                }
            }
        }
        // Everything the cycle made is gone with it, and it left no state behind.
        EXPECT_EQ(gl::liveObjectCount(), before) << "cycle " << cycle;
        EXPECT_TRUE(probeFrame(map, baseCamera) == probe) << "cycle " << cycle << " changed the probe frame";
        if (cycle >= 1) (cycle <= 4 ? warmMiB : endMiB) = std::max(cycle <= 4 ? warmMiB : endMiB, residentMiB());
    }
    std::printf("resident memory: at most %.1f MiB after 1,000 to 2,500 frames, %.1f MiB after 3,000 to 5,000\n", warmMiB, endMiB);
    // 4 MiB: over five times the largest rise of 12 runs without a leak (0.0-0.7 MiB); a leak of
    // 2 KiB a frame read 7.5 MiB between the two (2,500 frames apart), and the GL object count
    // above catches any leaked GL object exactly. Under
    // AddressSanitizer freed memory waits in its quarantine (256 MiB by default), so resident memory
    // grows by up to that much without a leak; there LeakSanitizer at exit is the leak check.
#if defined(__SANITIZE_ADDRESS__)
    constexpr double kAllowanceMiB = 4.0 + 256.0;
#else
    constexpr double kAllowanceMiB = 4.0;
#endif
    EXPECT_LT(endMiB - warmMiB, kAllowanceMiB);
}

}  // namespace
