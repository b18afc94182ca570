// GPU particles: determinism (a seed and a step count give bit-identical state and frames; another
// seed another frame), one dispatch of N steps equal to N dispatches of one, and landing on the
// terrain where the CPU's bilinear heightmap says the ground is.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;

namespace {

constexpr int kWidth = 160, kHeight = 120;

class ParticlesGLTest : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        mMap.emplace(test::shippedHills());
    }

    // Low over the hills' middle, looking across them: the particle volume reaches the ground.
    math::Camera camera() const {
        const double x = 3800.0, z = 3800.0, ground = mMap->heightAt(x, z);
        math::CameraDesc d;
        d.eye = {x, ground + 25.0, z};
        d.target = {x + 400.0, ground - 60.0, z - 300.0};
        d.aspect = double(kWidth) / kHeight;
        d.near = 0.1;
        d.far = 20000.0;
        return math::Camera::create(d).value();
    }

    render::TerrainSettings settings(const render::ParticleParams& p) const {
        render::TerrainSettings s;
        s.key = {render::Shading::Phong, terrain::Spacing::FractionalOdd, terrain::LodPolicy::Distance,
                 render::kEffectParticles};
        s.knob = 64.0f;
        s.viewportHeight = kHeight;
        s.params.particles = p;
        return s;
    }

    // One frame of a fresh renderer: its image, and the renderer for its particles.
    std::vector<std::uint8_t> frame(const render::ParticleParams& p, std::unique_ptr<test::TerrainRig>* keep = nullptr,
                                    bool particles = true, int textureLimit = 0) {
        auto rig = test::terrainRig(*mMap, 16, 1, nullptr, textureLimit);
        EXPECT_TRUE(rig) << rig.error().message;
        auto target = gl::OffscreenTarget::create(kWidth, kHeight, 0);
        EXPECT_TRUE(target);
        target.value().bind();
        target.value().clear(0.62f, 0.74f, 0.86f);
        render::TerrainSettings s = settings(p);
        if (!particles) s.key.effects = 0;
        EXPECT_TRUE(rig.value()->renderer.draw(camera(), s));
        auto image = target.value().readRgba8();
        if (keep) *keep = std::move(rig).value();
        return image;
    }

    std::optional<terrain::Heightmap> mMap;
};

render::ParticleParams snow(int steps) {
    render::ParticleParams p;
    p.count = 20000;
    p.seed = 7;
    p.steps = steps;
    p.volume = 60.0f;
    return p;
}

}  // namespace

TEST_F(ParticlesGLTest, OneDispatchOfNStepsEqualsNDispatchesOfOne) {
    constexpr int kSteps = 60;
    std::unique_ptr<test::TerrainRig> batched, single;
    frame(snow(kSteps), &batched);
    // Made by its first frame without warm-up, then a step per frame.
    auto rig = test::terrainRig(*mMap, 16);
    ASSERT_TRUE(rig);
    single = std::move(rig).value();
    auto target = gl::OffscreenTarget::create(kWidth, kHeight, 0);
    ASSERT_TRUE(target);
    target.value().bind();
    render::TerrainSettings s = settings(snow(0));
    s.particleDt = render::kParticleStep;
    s.knob = 1.0f;  // the terrain barely tessellated: these frames are for their simulation step
    for (int i = 0; i <= kSteps; ++i) ASSERT_TRUE(single->renderer.draw(camera(), s));
    ASSERT_TRUE(batched->renderer.particles() && single->renderer.particles());
    EXPECT_EQ(batched->renderer.particles()->stepsRun(), std::uint32_t(kSteps));
    EXPECT_EQ(single->renderer.particles()->stepsRun(), std::uint32_t(kSteps));
    const std::vector<float> a = batched->renderer.particles()->readState(), b = single->renderer.particles()->readState();
    ASSERT_EQ(a.size(), b.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differing += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
    EXPECT_EQ(differing, 0u) << "of " << a.size() << " floats";
    // And the steps did something: the state is not the seeded one.
    std::unique_ptr<test::TerrainRig> seeded;
    frame(snow(0), &seeded);
    EXPECT_NE(std::memcmp(seeded->renderer.particles()->readState().data(), a.data(), a.size() * sizeof(float)), 0);
}

TEST_F(ParticlesGLTest, ASeedGivesTheSameFrameEveryRunAndAnotherSeedAnother) {
    const auto first = frame(snow(120)), again = frame(snow(120));
    EXPECT_TRUE(first == again) << "two runs of the same seed and steps differ";
    render::ParticleParams other = snow(120);
    other.seed = 8;
    const auto different = frame(other);
    int changed = 0;
    for (std::size_t i = 0; i < first.size(); i += 4) changed += std::memcmp(&first[i], &different[i], 3) != 0;
    // Thousands of flakes a few pixels wide within the frame: a new seed moves most of them.
    EXPECT_GT(changed, 200) << "another seed hardly changed the frame";
    EXPECT_NE(first, frame(snow(120), nullptr, false)) << "the particles drew nothing";
}

// In one texture and in tiles of at most 64 texels (5 x 5 of 53: the compute shader's tiled ground).
class ParticlesTiledGLTest : public ParticlesGLTest, public ::testing::WithParamInterface<int> {};

TEST_P(ParticlesTiledGLTest, SnowSettlesOnTheGroundTheHeightmapDescribes) {
    std::unique_ptr<test::TerrainRig> rig;
    frame(snow(600), &rig, true, GetParam());  // 10 s: flakes fall 1 m/s through a 60 m volume whose floor is ground
    ASSERT_EQ(rig->renderer.heightTiles().tiled(), GetParam() > 0);
    const std::vector<float> state = rig->renderer.particles()->readState();
    const glm::dvec3 eye = camera().desc().eye;
    const double l = 60.0;
    int landed = 0, falling = 0, belowGround = 0, offGround = 0;
    for (std::size_t i = 0; i + 8 <= state.size(); i += 8) {
        // The particle's image nearest the eye (state.glsl's offsetFromEye), in double here.
        glm::dvec3 world;
        for (int k = 0; k < 3; ++k) {
            const double wrap = std::fmod(std::fmod(eye[k], l) + l, l);
            world[k] = eye[k] + (std::fmod(std::fmod(state[i + k] - wrap + 0.5 * l, l) + l, l) - 0.5 * l);
        }
        const double tx = world.x / mMap->spacing().x, tz = world.z / mMap->spacing().y;
        if (tx < 0 || tz < 0 || tx > mMap->width() - 1 || tz > mMap->height() - 1) continue;
        const double ground = mMap->heightAt(world.x, world.z);
        // GL's bilinear weights have 8 bits of fraction: the GPU's ground may differ from the CPU's
        // by 1/256 of the steepest rise between the four texels around it, plus float rounding.
        const int x0 = int(tx), z0 = int(tz), x1 = std::min(x0 + 1, mMap->width() - 1), z1 = std::min(z0 + 1, mMap->height() - 1);
        const float hs[] = {mMap->at(x0, z0), mMap->at(x1, z0), mMap->at(x0, z1), mMap->at(x1, z1)};
        const double tolerance = (*std::max_element(hs, hs + 4) - *std::min_element(hs, hs + 4)) / 256.0 + 0.01;
        if (state[i + 7] == 1.0f) {
            ++landed;
            offGround += std::abs(world.y - ground) > tolerance;
        } else {
            ++falling;
            // A flake respawned this step (age 0) may start inside a hill that rises above the
            // volume's top there: hidden by the depth test, and respawned again on the next step.
            // One that has fallen for a while never is.
            belowGround += state[i + 3] > 0.0f && world.y < ground - tolerance;
        }
    }
    EXPECT_GT(landed, 100) << "no snow settled";
    EXPECT_GT(falling, 1000);
    EXPECT_EQ(offGround, 0) << "of " << landed << " settled flakes, some lie off the ground";
    EXPECT_EQ(belowGround, 0) << "of " << falling << " falling flakes, some fell into the ground";
}

INSTANTIATE_TEST_SUITE_P(Heights, ParticlesTiledGLTest, ::testing::Values(0, 64),
                         [](const ::testing::TestParamInfo<int>& i) { return i.param ? "tiled" : "oneTexture"; });

// Every variant the plan can name compiles, links and draws: each shading model, with and without
// fog, snow and rain (the renderer sets exactly the uniforms each uses, or fails the frame).
TEST_F(ParticlesGLTest, EveryShadingModelWithAndWithoutFogDrawsSnowAndRain) {
    auto rig = test::terrainRig(*mMap, 16);
    ASSERT_TRUE(rig);
    auto target = gl::OffscreenTarget::create(kWidth, kHeight, 0);
    ASSERT_TRUE(target);
    target.value().bind();
    for (render::Shading shading : render::kShadings)
        for (std::uint32_t fog : {0u, std::uint32_t(render::kEffectFog)})
            for (render::ParticleKind kind : {render::ParticleKind::Snow, render::ParticleKind::Rain}) {
                render::ParticleParams p = snow(30);
                p.count = 2000;
                p.kind = kind;
                render::TerrainSettings s = settings(p);
                s.key.shading = shading;
                s.key.effects |= fog;
                s.particleDt = render::kParticleStep;
                const auto stats = rig.value()->renderer.draw(camera(), s);
                EXPECT_TRUE(stats) << s.key.name() << ": " << stats.error().message;
            }
}
