// Cameras and coordinates: the same terrain far from the world origin renders the same frame
// (camera-relative transforms) where the naive float path breaks; reversed-Z resolves surfaces
// 1 m apart at 20 km where the classic matrix cannot; degenerate and extreme cameras give finite
// matrices, levels and pixels, and culling hides nothing that is seen.
#include <cmath>
#include <cstdio>
#include <optional>

#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/scene/Objects.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/ImageCompare.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;
using terrain::LodPolicy;

namespace {

constexpr int kWidth = 128, kHeight = 96;
constexpr LodPolicy kPolicies[] = {LodPolicy::Uniform, LodPolicy::Distance, LodPolicy::EdgePixels, LodPolicy::ErrorBounded};

float knobFor(LodPolicy p) {
    switch (p) {
        case LodPolicy::Uniform: return 13.7f;
        case LodPolicy::Distance: return 256.0f;
        case LodPolicy::EdgePixels: return 4.0f;
        case LodPolicy::ErrorBounded: return 1.0f;
    }
    return 1.0f;
}

class CameraGLTest : public test::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        mMap.emplace(test::shippedHills());
        auto r = test::terrainRig(*mMap, 32);
        ASSERT_TRUE(r) << r.error().message;
        mRig = std::move(r).value();
        auto t = gl::OffscreenTarget::create(kWidth, kHeight, 0, false, true);
        ASSERT_TRUE(t);
        mTarget.emplace(std::move(t.value()));
        mTarget->bind();
    }

    render::TerrainSettings settings(LodPolicy policy, std::uint32_t effects) const {
        render::TerrainSettings s;
        s.key = {render::Shading::Phong, terrain::Spacing::FractionalOdd, policy, effects};
        s.knob = knobFor(policy);
        s.viewportHeight = kHeight;
        s.shading.lightPosition = terrain::northWestLight(*mMap);
        return s;
    }

    render::Rgba8Image frame(const math::Camera& camera, const render::TerrainSettings& s) {
        mTarget->clear(0.6f, 0.7f, 0.9f, math::farDepth(camera.desc().depth));
        const auto stats = mRig->renderer.draw(camera, s);
        EXPECT_TRUE(stats) << stats.error().message;
        return {kWidth, kHeight, mTarget->readRgba8()};
    }

    std::optional<terrain::Heightmap> mMap;
    std::unique_ptr<test::TerrainRig> mRig;
    std::optional<gl::OffscreenTarget> mTarget;
};

// 25 m above the ground looking 150 m ahead: close enough that 1 m of float rounding is pixels.
math::CameraDesc closeUp(const terrain::Heightmap& map) {
    const glm::dvec3 e = terrain::worldExtent(map);
    math::CameraDesc d;
    const double x = e.x * 0.4, z = e.z * 0.6, ahead = 150.0;
    d.eye = {x, map.heightAt(x, z) + 25.0, z};
    d.target = {x + ahead, map.heightAt(x + ahead, z), z};
    d.aspect = double(kWidth) / kHeight;
    d.fovYDegrees = 50.0;
    d.near = 0.5;
    d.far = e.x * 4.0;
    return d;
}

math::CameraDesc oblique(const terrain::Heightmap& map) {
    const glm::dvec3 e = terrain::worldExtent(map);
    math::CameraDesc d;
    d.eye = {e.x * 0.3, map.maxHeight() + 400.0, e.z * 0.8};
    d.target = {e.x * 0.6, map.minHeight(), e.z * 0.4};
    d.aspect = double(kWidth) / kHeight;
    d.fovYDegrees = 50.0;
    d.near = 1.0;
    d.far = e.x * 4.0;
    return d;
}

// Objects compose in double under the terrain's matrix, camera-relative: 10,000 km from the origin
// a small hierarchy (a box on the ground, a tilted sphere and a cone on it) renders as at the origin.
TEST_F(CameraGLTest, ObjectsFarFromTheOriginRenderTheFrameTheyRenderAtTheOrigin) {
    const math::CameraDesc d = closeUp(*mMap);
    scene::SceneObject box, sphere, cone;
    box.mesh = render::MeshKind::Box;
    box.translate = {d.eye.x + 60.0, 0.0, d.eye.z - 4.0};
    box.scale = glm::dvec3(3.0);
    box.onGround = true;
    sphere.translate = {0.0, 1.8, 0.0};
    sphere.scale = glm::dvec3(0.8);
    sphere.axis = {1.0, 0.0, 1.0};
    sphere.degrees = 30.0;
    cone.mesh = render::MeshKind::Cone;
    cone.translate = {0.0, 2.0, 2.5};
    cone.scale = glm::dvec3(0.6);
    cone.colour = {0.9f, 0.3f, 0.2f};
    box.children = {sphere, cone};
    auto atOrigin = settings(LodPolicy::Distance, render::kEffectCulling);
    const render::Rgba8Image bare = frame(math::Camera::create(d).value(), atOrigin);
    atOrigin.objects = scene::placeObjects({box}, 0.0, *mMap);
    const render::Rgba8Image reference = frame(math::Camera::create(d).value(), atOrigin);
    // They cover about 190 of the 128 x 96 pixels here.
    ASSERT_GT(test::compareImages(reference, bare, 8).badPixels, 100) << "the objects are not in the frame";
    for (double offset : {1e4, 1e6, 1e7}) {
        const glm::dvec3 shift(offset, 0.0, -offset);
        math::CameraDesc far = d;
        far.eye += shift;
        far.target += shift;
        auto s = atOrigin;
        s.modelToWorld = glm::translate(glm::dmat4(1.0), shift);
        s.shading.lightPosition += shift;
        const auto diff = test::compareImages(frame(math::Camera::create(far).value(), s), reference, 1);
        // As for the terrain below: one float rounding of the composed translation, at most 1/255
        // on at most 0.5% of pixels.
        EXPECT_LE(diff.maxDelta, 1) << offset << " m: " << (diff.worst.empty() ? "" : diff.worst.front());
        EXPECT_LE(diff.badPixels, kWidth * kHeight / 200) << offset << " m";
        if (offset == 1e7) {
            // The same check fails the naive float path (true-world matrices rounded to float).
            s.cameraRelative = false;
            const auto naive = test::compareImages(frame(math::Camera::create(far).value(), s), reference, 1);
            EXPECT_GT(naive.badPixels, kWidth * kHeight / 200) << "the naive path should fail at 10,000 km";
        }
    }
}

TEST_F(CameraGLTest, TerrainFarFromTheOriginRendersTheFrameItRendersAtTheOrigin) {
    const math::CameraDesc d = closeUp(*mMap);
    const auto effects = render::kEffectLevelCapture | render::kEffectCulling;
    // The wireframe overlay: lines show a vertex's displacement where smooth shading would hide it.
    auto atOrigin = settings(LodPolicy::Distance, effects);
    atOrigin.wireframeOverlay = true;
    const render::Rgba8Image reference = frame(math::Camera::create(d).value(), atOrigin);
    const auto referenceLevels = mRig->renderer.capturedLevels();

    for (double offset : {1e4, 1e6, 1e7}) {
        const glm::dvec3 shift(offset, 0.0, -offset);
        math::CameraDesc far = d;
        far.eye += shift;
        far.target += shift;
        const math::Camera camera = math::Camera::create(far).value();
        auto s = atOrigin;
        s.modelToWorld = glm::translate(glm::dmat4(1.0), shift);
        s.shading.lightPosition += shift;
        const auto diff = test::compareImages(frame(camera, s), reference, 1);
        // Camera-relative: model to eye-centred world is translate(shift - eye) in double, the same
        // float matrix as at the origin up to one float rounding of the translation (~1e-4 m at
        // these eyes), which can move a sub-pixel edge: at most 1/255 on at most 0.5% of pixels.
        EXPECT_LE(diff.maxDelta, 1) << offset << " m: " << (diff.worst.empty() ? "" : diff.worst.front());
        EXPECT_LE(diff.badPixels, kWidth * kHeight / 200) << offset << " m";
        const auto levels = mRig->renderer.capturedLevels();
        for (std::size_t i = 0; i < levels.size(); ++i)
            for (int k = 0; k < 4; ++k)  // the same distances to 1e-5 relative: float rounding of the same inputs
                EXPECT_NEAR(levels[i].outer[k], referenceLevels[i].outer[k], 1e-5f * referenceLevels[i].outer[k])
                    << offset << " m patch " << i;

        if (offset == 1e7) {
            // The naive float path: world positions of 1e7 m have 1 m steps, several pixels at 25 m.
            s.cameraRelative = false;
            const render::Rgba8Image naiveFrame = frame(camera, s);
            const auto naive = test::compareImages(naiveFrame, reference, 8);
            std::printf("naive float path at 10,000 km: %d of %d pixels off by more than 8\n", naive.badPixels, kWidth * kHeight);
            // 2%: four times the camera-relative allowance (7% measured on hills).
            EXPECT_GT(naive.badPixels, kWidth * kHeight / 50) << "the naive path should fail at 10,000 km";
        }
    }
    // Near the origin both paths agree (the naive one is only wrong far away).
    auto naiveAtOrigin = atOrigin;
    naiveAtOrigin.cameraRelative = false;
    const auto same = test::compareImages(frame(math::Camera::create(d).value(), naiveAtOrigin), reference, 1);
    EXPECT_LE(same.badPixels, kWidth * kHeight / 200);
}

// Two flat walls facing the camera, 20,000 m and 20,001 m away, seen with a 0.1 m near plane.
TEST_F(CameraGLTest, ReversedZResolvesSurfacesOneMetreApartAtTwentyKilometres) {
    // A flat 3 x 3 map with 6 km texels, stood up as a wall 12 km square (model z becomes world y,
    // its normal -z, towards the camera).
    const auto wall = terrain::Heightmap::fromSamples(3, 3, std::vector<float>(9, 0.0f), terrain::squareTexels(1.0, 0.0, 6000.0, 16384), "wall");
    ASSERT_TRUE(wall);
    auto r = test::terrainRig(wall.value(), 2);
    ASSERT_TRUE(r);
    const auto drawWall = [&](const math::Camera& camera, double distance, const glm::vec3& colour) {
        render::TerrainSettings s;
        s.key = {render::Shading::Gooch, terrain::Spacing::Equal, LodPolicy::Uniform, 0};
        s.knob = 1.0f;
        s.modelToWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(-6000.0, -6000.0, distance)) *
                         glm::rotate(glm::dmat4(1.0), glm::radians(-90.0), glm::dvec3(1.0, 0.0, 0.0));
        s.shading.goochCool = s.shading.goochWarm = colour;
        s.shading.goochAlpha = s.shading.goochBeta = 0.0f;
        ASSERT_TRUE(r.value()->renderer.draw(camera, s));
    };
    const glm::vec3 nearColour(0.0f, 1.0f, 0.0f), farColour(1.0f, 0.0f, 0.0f);
    // Pixels showing the near wall's green, drawn near-first and far-first.
    const auto nearPixels = [&](math::DepthMode mode, bool nearFirst) {
        math::CameraDesc d;
        d.eye = {0.0, 0.0, 0.0};
        d.target = {0.0, 0.0, 1.0};
        d.aspect = double(kWidth) / kHeight;
        d.fovYDegrees = 20.0;
        d.near = 0.1;
        d.far = 30000.0;
        d.depth = mode;
        const math::Camera camera = math::Camera::create(d).value();
        mTarget->clear(0.0f, 0.0f, 1.0f, math::farDepth(mode));
        if (nearFirst) drawWall(camera, 20000.0, nearColour);
        drawWall(camera, 20001.0, farColour);
        if (!nearFirst) drawWall(camera, 20000.0, nearColour);
        const auto rgba = mTarget->readRgba8();
        int n = 0;
        for (std::size_t i = 0; i < rgba.size(); i += 4) n += rgba[i] < 16 && rgba[i + 1] > 240 && rgba[i + 2] < 16;
        return n;
    };
    // The walls cover the whole frame (12 km square; the view is 9.4 x 7.1 km at 20 km).
    for (bool nearFirst : {true, false})
        EXPECT_EQ(nearPixels(math::DepthMode::ReversedZ, nearFirst), kWidth * kHeight) << "near first " << nearFirst;
    // Classic: z_ndc = 1 - 2N/z differs by 5e-10 between the walls, below float's 6e-8 steps at 1,
    // so both get the same depth and the wall drawn second loses the GL_LESS test wherever it is.
    EXPECT_LT(nearPixels(math::DepthMode::Classic, false), kWidth * kHeight / 2) << "the classic matrix should fail";
}

TEST_F(CameraGLTest, ExtremeCamerasGiveFiniteLevelsAndPixelsAndCullingHidesNothingSeen) {
    const glm::dvec3 e = terrain::worldExtent(*mMap);
    const glm::dvec3 centre(e.x * 0.5, 0.0, e.z * 0.5);
    const double ground = mMap->sample(float(mMap->width() / 2), float(mMap->height() / 2));
    struct Pose {
        const char* name;
        math::CameraDesc desc;
    };
    std::vector<Pose> poses;
    const auto pose = [&](const char* name, glm::dvec3 eye, glm::dvec3 target, auto edit) {
        math::CameraDesc d = oblique(*mMap);
        d.eye = eye;
        d.target = target;
        d.near = 0.5;
        edit(d);
        poses.push_back({name, d});
    };
    const auto none = [](math::CameraDesc&) {};
    pose("on the ground", centre + glm::dvec3(0, ground + 0.01, 0), centre + glm::dvec3(1000, ground, 300), none);
    pose("under the terrain", centre + glm::dvec3(0, ground - 50, 0), centre + glm::dvec3(800, ground - 50, 200), none);
    pose("straight down", centre + glm::dvec3(0, 3000, 0), centre, none);
    pose("grazing the horizon", centre + glm::dvec3(-e.x * 0.45, mMap->maxHeight() + 2, 0),
         centre + glm::dvec3(e.x, mMap->maxHeight() + 2, 10), none);
    // 200 km up: the 7.7 km map is about 4 pixels wide.
    pose("far above", centre + glm::dvec3(0, 2e5, 1), centre, [](math::CameraDesc& d) { d.far = 3e5; });
    pose("fov 1", oblique(*mMap).eye, oblique(*mMap).target, [](math::CameraDesc& d) { d.fovYDegrees = 1.0; });
    pose("fov 170", oblique(*mMap).eye, oblique(*mMap).target, [](math::CameraDesc& d) { d.fovYDegrees = 170.0; });
    pose("aspect 0.1", oblique(*mMap).eye, oblique(*mMap).target, [](math::CameraDesc& d) { d.aspect = 0.1; });
    pose("aspect 10", oblique(*mMap).eye, oblique(*mMap).target, [](math::CameraDesc& d) { d.aspect = 10.0; });

    const float maxLevel = float(mRig->renderer.maxLevel());
    for (const Pose& p : poses) {
        for (math::DepthMode mode : {math::DepthMode::Classic, math::DepthMode::ReversedZ}) {
            math::CameraDesc d = p.desc;
            d.depth = mode;
            const auto camera = math::Camera::create(d);
            ASSERT_TRUE(camera) << p.name << ": " << camera.error().message;
            for (const glm::mat4* m : {&camera.value().worldToCamera(), &camera.value().cameraToScreen()})
                for (int i = 0; i < 16; ++i) ASSERT_TRUE(std::isfinite((&(*m)[0][0])[i])) << p.name;
            for (LodPolicy policy : kPolicies) {
                const std::string where = std::string(p.name) + " " + std::string(terrain::lodPolicyName(policy)) +
                                          (mode == math::DepthMode::ReversedZ ? " reversed-Z" : "");
                const auto seen = frame(camera.value(), settings(policy, render::kEffectLevelCapture));
                // Every pose but the one under the ground sees some terrain, 4 pixels of it from 200 km.
                int terrainPixels = 0;
                for (std::size_t i = 0; i < seen.pixels.size(); i += 4)
                    terrainPixels += seen.pixels[i] != seen.pixels[0] || seen.pixels[i + 1] != seen.pixels[1] ||
                                     seen.pixels[i + 2] != seen.pixels[2];
                if (std::string(p.name) != "under the terrain") {
                    EXPECT_GT(terrainPixels, 0) << where << ": no terrain drawn";
                }
                for (const terrain::QuadLevels& l : mRig->renderer.capturedLevels()) {
                    for (float v : l.outer) ASSERT_TRUE(v >= 1.0f && v <= maxLevel) << where << ": outer level " << v;
                    for (float v : l.inner) ASSERT_TRUE(v >= 1.0f && v <= maxLevel) << where << ": inner level " << v;
                }
                for (float v : mTarget->readRgbaFloat()) ASSERT_TRUE(std::isfinite(v)) << where << ": a pixel is " << v;
                // Culling may only give outer level 0 (never NaN, Inf or negative), and removes no pixel.
                const auto culled = frame(camera.value(), settings(policy, render::kEffectLevelCapture | render::kEffectCulling));
                for (const terrain::QuadLevels& l : mRig->renderer.capturedLevels())
                    for (float v : l.outer) ASSERT_TRUE(v == 0.0f || (v >= 1.0f && v <= maxLevel)) << where << ": " << v;
                const auto diff = test::compareImages(culled, seen, 0);
                EXPECT_EQ(diff.badPixels, 0) << where << ": culling changed " << diff.badPixels << " pixels, "
                                             << (diff.worst.empty() ? "" : diff.worst.front());
            }
        }
    }
}

}  // namespace
