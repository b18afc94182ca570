// The near plane that follows the eye's clearance, on a map 102 km across (where a thousandth of
// the map, the old default, is a 102 m near plane): a camera 1 m above the ground sees the ground
// to the frame's bottom edge, and particles in an 80 m cube around a camera high above it are
// drawn. Each against the old default, which fails both.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/scene/FrameSetup.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"

using namespace tessera;

namespace {

constexpr int kWidth = 160, kHeight = 120, kSide = 513;
constexpr double kTexel = 200.0;  // 102.4 km across

// Rolling hills a few hundred metres high, smooth at the scale of a texel.
terrain::Heightmap wideHills() {
    std::vector<float> h(std::size_t(kSide) * kSide);
    for (int z = 0; z < kSide; ++z)
        for (int x = 0; x < kSide; ++x)
            h[std::size_t(z) * kSide + x] = float(1000.0 + 400.0 * std::sin(x * 0.05) * std::cos(z * 0.04) + 60.0 * std::sin(x * 0.31 + z * 0.17));
    return terrain::Heightmap::fromSamples(kSide, kSide, h, terrain::squareTexels(1.0, 0.0, kTexel), "wide hills").value();
}

class NearPlaneGLTest : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        mMap.emplace(wideHills());
        auto rig = test::terrainRig(*mMap, 16);
        ASSERT_TRUE(rig) << rig.error().message;
        mRig = std::move(rig).value();
    }

    // The scene's frame at `eye`, looking at `target`; oldNear: the near plane of the old default instead.
    std::vector<std::uint8_t> frame(const scene::Scene& sc, const glm::dvec3& eye, const glm::dvec3& target, bool oldNear = false) {
        math::CameraDesc d = scene::frameCamera(sc, *mMap, double(kWidth) / kHeight, eye, target, glm::dvec3(0.0));
        if (oldNear) d.near = terrain::overviewCamera(*mMap, double(kWidth) / kHeight, 50.0).near;
        auto fb = gl::OffscreenTarget::create(kWidth, kHeight, 0, false, d.depth == math::DepthMode::ReversedZ);
        EXPECT_TRUE(fb) << fb.error().message;
        fb.value().bind();
        fb.value().clear(0.62f, 0.74f, 0.86f, math::farDepth(d.depth));
        render::TerrainSettings s = scene::frameSettings(sc, *mMap, glm::dvec3(0.0), kHeight, 0.0);
        const auto drawn = mRig->renderer.draw(math::Camera::create(d).value(), s);
        EXPECT_TRUE(drawn) << drawn.error().message;
        return fb.value().readRgba8();
    }

    std::optional<terrain::Heightmap> mMap;
    std::unique_ptr<test::TerrainRig> mRig;
};

// Sky-coloured pixels (the clear colour 0.62, 0.74, 0.86 is 158, 189, 219) in rows y0..y1.
int skyPixels(const std::vector<std::uint8_t>& im, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const auto* p = &im[(std::size_t(y) * kWidth + x) * 4];
            n += p[0] == 158 && p[1] == 189 && p[2] == 219;
        }
    return n;
}

}  // namespace

TEST_F(NearPlaneGLTest, ACameraAMetreAboveTheGroundSeesTheGroundToTheFramesBottomEdge) {
    const double x = 51000.0, z = 50000.0;
    const glm::dvec3 eye(x, mMap->heightAt(x, z) + 1.0, z), target(x + 1000.0, mMap->heightAt(x + 1000.0, z) - 30.0, z + 200.0);
    scene::Scene sc;
    const math::CameraDesc d = scene::frameCamera(sc, *mMap, double(kWidth) / kHeight, eye, target, glm::dvec3(0.0));
    EXPECT_LT(d.near, 1.0);
    EXPECT_EQ(d.depth, math::DepthMode::ReversedZ);  // no near/far in the scene: reversed-Z for that near
    // The bottom quarter of the frame looks 13-27 degrees below the horizon onto the ground.
    const int bottom = kHeight * 3 / 4;
    EXPECT_EQ(skyPixels(frame(sc, eye, target), bottom, kHeight), 0);
    // The old default, a thousandth of the map, clips the ground within 102 m: sky shows there.
    EXPECT_GT(skyPixels(frame(sc, eye, target, true), bottom, kHeight), kWidth * (kHeight - bottom) / 2);
}

TEST_F(NearPlaneGLTest, ParticlesInAnEightyMetreCubeAreDrawnHighAboveTheGround) {
    const double x = 51000.0, z = 50000.0;
    const glm::dvec3 eye(x, mMap->heightAt(x, z) + 3000.0, z), target(x + 4000.0, mMap->heightAt(x, z), z + 1000.0);
    scene::Scene snow;
    snow.key.effects |= render::kEffectParticles;
    snow.params.particles.count = 100000;
    snow.params.particles.volume = 80.0f;
    snow.params.particles.steps = 20;
    scene::Scene plain = snow;
    plain.key.effects &= ~std::uint32_t(render::kEffectParticles);
    const auto differing = [&](bool oldNear) {
        const auto a = frame(snow, eye, target, oldNear), b = frame(plain, eye, target, oldNear);
        int n = 0;
        for (std::size_t i = 0; i < a.size(); i += 4) n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
        return n;
    };
    EXPECT_LE(scene::frameCamera(snow, *mMap, double(kWidth) / kHeight, eye, target, glm::dvec3(0.0)).near, 0.8);
    EXPECT_GT(differing(false), kWidth * kHeight / 100) << "no snow drawn";  // flakes on at least 1% of the frame
    EXPECT_EQ(differing(true), 0) << "the old 102 m near plane lies past the whole cube";
}
