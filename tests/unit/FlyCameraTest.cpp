// The fly camera: time-based motion, ground clearance, pitch limits; the keys of FlySettings.
#include <cmath>

#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/fly/FlightRecorder.h"
#include "engine/fly/FlyCamera.h"
#include "engine/fly/FlySettings.h"

using namespace tessera;

namespace {

terrain::Heightmap hill() {
    std::vector<float> h(33 * 33);
    for (int z = 0; z < 33; ++z)
        for (int x = 0; x < 33; ++x) h[static_cast<std::size_t>(z) * 33 + x] = 500.0f - float((x - 16) * (x - 16) + (z - 16) * (z - 16));
    return terrain::Heightmap::fromSamples(33, 33, h, tessera::terrain::squareTexels(1.0, 0.0, 10.0, 4096), "hill").value();
}

}  // namespace

TEST(FlyCameraTest, MotionDependsOnTimeNotOnFrames) {
    const auto map = hill();
    fly::FlyCamera a({0, 2000, 160}, {100, 2000, 160}, 50.0), b = a;
    fly::FlyInput forward;
    forward.forward = true;
    a.update(1.0, forward, map);
    for (int i = 0; i < 10; ++i) b.update(0.1, forward, map);
    EXPECT_NEAR(glm::length(a.eye() - b.eye()), 0.0, 1e-9);
    EXPECT_NEAR(a.eye().x, 50.0, 1e-9);
    forward.fast = true;
    a.update(1.0, forward, map);
    EXPECT_NEAR(a.eye().x, 250.0, 1e-9);  // Shift: four times the speed
}

TEST(FlyCameraTest, NeverGoesBelowTheGroundPlusTheClearance) {
    const auto map = hill();
    fly::FlyCamera c({160, 600, 160}, {200, 600, 160}, 100.0);
    fly::FlyInput down;
    down.down = true;
    for (int i = 0; i < 100; ++i) c.update(0.1, down, map);
    EXPECT_NEAR(c.altitude(map), c.clearance(), 1e-6);
    EXPECT_GT(c.clearance(), 0.0);
    c.setPose({160, -50, 160}, {170, -50, 160}, map);  // a played pose under the ground is lifted
    EXPECT_NEAR(c.altitude(map), c.clearance(), 1e-6);
}

TEST(FlyCameraTest, LookingIsLimitedShortOfStraightUpOrDown) {
    const auto map = hill();
    fly::FlyCamera c({0, 2000, 0}, {1, 2000, 0}, 10.0);
    fly::FlyInput look;
    look.look = {0.0, -1e6};
    c.update(0.016, look, map);
    EXPECT_LT(c.forward().y, 0.999);
    EXPECT_GT(c.forward().y, 0.99);
    const double scroll = c.speed();
    fly::FlyInput wheel;
    wheel.scroll = 2.0;
    c.update(0.016, wheel, map);
    EXPECT_NEAR(c.speed(), scroll * 1.25 * 1.25, 1e-9);
}

TEST(FlySettingsTest, KeysToggleAndCycleEverySetting) {
    fly::FlySettings s;
    EXPECT_TRUE(fly::applyKey(s, GLFW_KEY_F4));
    EXPECT_TRUE(s.wireframe);
    EXPECT_TRUE(fly::applyKey(s, GLFW_KEY_F5));
    EXPECT_TRUE(s.effects & render::kEffectLodColour);
    for (int key : {GLFW_KEY_F7, GLFW_KEY_F8, GLFW_KEY_F9, GLFW_KEY_F10}) EXPECT_TRUE(fly::applyKey(s, key));
    EXPECT_EQ(s.effects, render::kEffectLodColour | render::kEffectMaterials | render::kEffectContours | render::kEffectFog);
    const auto shading = s.shading;
    for (int i = 0; i < 3; ++i) fly::applyKey(s, GLFW_KEY_F2);
    EXPECT_EQ(s.shading, shading);
    fly::applyKey(s, GLFW_KEY_F6);
    EXPECT_EQ(s.policy, terrain::LodPolicy::Uniform);
    const float knob = s.knob();
    fly::applyKey(s, GLFW_KEY_EQUAL);
    EXPECT_FLOAT_EQ(s.knob(), knob * 1.25f);
    EXPECT_FALSE(fly::applyKey(s, GLFW_KEY_W));
    const auto r = s.applyTo({});
    EXPECT_TRUE(r.wireframeOverlay);
    EXPECT_EQ(r.key.effects, s.effects | render::kEffectLevelCapture);
    // A scene's imagery stays whatever the toggles are; the frame's other effects are the toggles'.
    render::TerrainSettings draped;
    draped.key.effects = render::kEffectImagery | render::kEffectEdges;
    EXPECT_EQ(s.applyTo(draped).key.effects, s.effects | render::kEffectLevelCapture | render::kEffectImagery);
    EXPECT_EQ(fly::keyCode("F12"), GLFW_KEY_F12);
    EXPECT_EQ(fly::keyCode("W"), GLFW_KEY_W);
    EXPECT_FALSE(fly::keyCode("F13"));
}

TEST(FlightRecorderTest, KeepsAKeyframeEveryIntervalAndMakesAPlayablePath) {
    fly::FlightRecorder r(0.5);
    for (int i = 0; i <= 40; ++i) r.add(i * 0.1, {i * 10.0, 100, 0}, {i * 10.0 + 5, 90, 0});
    const auto path = r.path("rec");
    ASSERT_TRUE(path) << path.error().message;
    EXPECT_EQ(path.value().keyframes().size(), 9u);
    EXPECT_FALSE(fly::FlightRecorder().path("empty"));
}
