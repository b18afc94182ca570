// Look-at camera: basis properties and refusal of every invalid value, never NaN.
#include <cmath>

#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "engine/math/Camera.h"
#include "engine/terrain/OverviewCamera.h"

using tessera::core::ErrorCode;
using tessera::math::Camera;
using tessera::math::CameraDesc;
using tessera::math::perspective;
using tessera::math::perspectiveReversedZ;

namespace {

CameraDesc valid() {
    CameraDesc d;
    d.eye = {10, 20, 30};
    d.target = {10, 20, 40};
    d.fovYDegrees = 60;
    d.aspect = 1.5;
    d.near = 0.1;
    d.far = 100;
    return d;
}

glm::vec3 toCamera(const Camera& c, glm::vec3 p) { return glm::vec3(c.worldToCamera() * glm::vec4(p, 1.0f)); }

}  // namespace

TEST(CameraTest, EyeMapsToOriginAndTargetToPlusZ) {
    const Camera c = Camera::create(valid()).value();
    const glm::vec3 eye = toCamera(c, {10, 20, 30});
    EXPECT_NEAR(glm::length(eye), 0.0f, 1e-5f);
    const glm::vec3 target = toCamera(c, {10, 20, 40});
    EXPECT_NEAR(target.z, 10.0f, 1e-5f);
    EXPECT_NEAR(target.x, 0.0f, 1e-5f);
    EXPECT_NEAR(target.y, 0.0f, 1e-5f);
}

TEST(CameraTest, WorldRightAndUpStayRightAndUp) {
    // Looking north (-z) in a right-handed world with y up: east (+x) is to the right on screen.
    CameraDesc d = valid();
    d.eye = {0, 0, 0};
    d.target = {0, 0, -1};
    const Camera c = Camera::create(d).value();
    EXPECT_GT(toCamera(c, {1, 0, -1}).x, 0.0f);
    EXPECT_GT(toCamera(c, {0, 1, -1}).y, 0.0f);
    EXPECT_GT(toCamera(c, {0, 0, -1}).z, 0.0f);
}

TEST(CameraTest, RefusesInvalidValuesWithAMessageNamingThem) {
    struct Case {
        const char* name;
        void (*edit)(CameraDesc&);
        const char* mentions;
    };
    const Case cases[] = {
        {"fov 0", [](CameraDesc& d) { d.fovYDegrees = 0; }, "fov"},
        {"fov 180", [](CameraDesc& d) { d.fovYDegrees = 180; }, "fov"},
        {"fov NaN", [](CameraDesc& d) { d.fovYDegrees = std::nan(""); }, "fov"},
        {"aspect 0", [](CameraDesc& d) { d.aspect = 0; }, "aspect"},
        {"aspect negative", [](CameraDesc& d) { d.aspect = -1; }, "aspect"},
        {"near 0", [](CameraDesc& d) { d.near = 0; }, "near"},
        {"far below near", [](CameraDesc& d) { d.far = 0.05; }, "far"},
        {"far equals near", [](CameraDesc& d) { d.far = d.near; }, "far"},
        {"far infinite", [](CameraDesc& d) { d.far = INFINITY; }, "far"},
        {"eye NaN", [](CameraDesc& d) { d.eye.x = std::nan(""); }, "eye"},
        {"eye at target", [](CameraDesc& d) { d.target = d.eye; }, "same point"},
        {"up zero", [](CameraDesc& d) { d.up = {0, 0, 0}; }, "up"},
    };
    for (const Case& c : cases) {
        CameraDesc d = valid();
        c.edit(d);
        const auto result = Camera::create(d);
        ASSERT_FALSE(result) << c.name;
        EXPECT_EQ(result.error().code, ErrorCode::InvalidCamera) << c.name;
        EXPECT_NE(result.error().message.find(c.mentions), std::string::npos) << c.name << ": " << result.error().message;
        EXPECT_EQ(result.error().message.rfind("Camera::create(): ", 0), 0u) << result.error().message;
    }
}

TEST(CameraTest, NearlyStraightDownStaysFinite) {
    CameraDesc d = valid();
    d.target = d.eye + glm::dvec3(1e-3, -100.0, 0.0);
    const Camera c = Camera::create(d).value();
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) {
            EXPECT_TRUE(std::isfinite(c.worldToCamera()[col][row]));
            EXPECT_TRUE(std::isfinite(c.cameraToScreen()[col][row]));
        }
}

TEST(Camera, StraightDownTakesAnAxisForUp) {
    CameraDesc d;
    d.eye = {100.0, 500.0, 100.0};
    d.target = {100.0, 0.0, 100.0};
    const auto camera = Camera::create(d);
    ASSERT_TRUE(camera) << camera.error().message;
    const glm::mat4& m = camera.value().worldToCamera();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(m[c][r])) << c << "," << r;
    // The view is -y, so world z becomes screen up and the target lies straight ahead.
    EXPECT_EQ(camera.value().desc().up, glm::dvec3(0, 0, 1));
    const glm::vec4 ahead = m * glm::vec4(100.0f, 0.0f, 100.0f, 1.0f);
    EXPECT_NEAR(ahead.x, 0.0f, 1e-4f);
    EXPECT_NEAR(ahead.y, 0.0f, 1e-4f);
    EXPECT_NEAR(ahead.z, 500.0f, 1e-3f);
}

TEST(Perspective, ReversedZMapsNearToOneAndFarToZero) {
    const float n = 0.1f, f = 20000.0f;
    const glm::mat4 m = perspectiveReversedZ(glm::radians(60.0f), 1.5f, n, f);
    const glm::mat4 classic = perspective(glm::radians(60.0f), 1.5f, n, f);
    const auto ndcZ = [&](float z) {
        const glm::vec4 c = m * glm::vec4(0.0f, 0.0f, z, 1.0f);
        return c.z / c.w;
    };
    // 1e-6: float rounding of N/(N-F) and FN/(F-N) at a 2e5 far/near ratio.
    EXPECT_NEAR(ndcZ(n), 1.0f, 1e-6f);
    EXPECT_NEAR(ndcZ(f), 0.0f, 1e-6f);
    EXPECT_GT(ndcZ(1000.0f), ndcZ(1001.0f));
    for (int c : {0, 1}) EXPECT_EQ(m[c], classic[c]);
    EXPECT_EQ(m[2][3], 1.0f);
}

TEST(OverviewCamera, FarPlaneReachesTheTerrainFromFarAway) {
    const auto map = tessera::terrain::Heightmap::fromSamples(3, 3, std::vector<float>(9, 100.0f), tessera::terrain::squareTexels(1.0, 0.0, 1000.0, 16384), "m");
    ASSERT_TRUE(map);
    CameraDesc d = tessera::terrain::overviewCamera(map.value(), 1.0, 50.0);
    const double near = d.near, far = d.far;
    tessera::terrain::reachWholeTerrain(d, map.value());
    EXPECT_EQ(d.far, far);  // the overview already sees all of it
    d.eye = {1000.0, 2e5, 1000.0};
    tessera::terrain::reachWholeTerrain(d, map.value());
    // The farthest corner: 1000 m across in x and z, 2e5 - 100 m down; half as far again.
    EXPECT_NEAR(d.far, 1.5 * std::sqrt(1000.0 * 1000.0 * 2 + (2e5 - 100.0) * (2e5 - 100.0)), 1e-6);
    EXPECT_EQ(d.near, near);
}
