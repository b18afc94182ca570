// Scene objects draw under every shading model, with and without fog and the edges pass: each
// variant compiles, links, is given exactly the uniforms it uses (or the frame fails), and
// changes the frame where the objects stand.
#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/scene/Objects.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/ImageCompare.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;

namespace {
class ObjectsGLTest : public test::GlTest {};
}  // namespace

TEST_F(ObjectsGLTest, EveryShadingModelWithFogAndEdgesDrawsThem) {
    const terrain::Heightmap map = test::shippedHills();
    auto rig = test::terrainRig(map, 32);
    ASSERT_TRUE(rig);
    auto target = gl::OffscreenTarget::create(160, 120, 0, false, false, true);
    ASSERT_TRUE(target);
    target.value().bind();
    const math::Camera camera = math::Camera::create(terrain::overviewCamera(map, 4.0 / 3.0, 50.0)).value();
    scene::SceneObject box, cone;
    box.mesh = render::MeshKind::Box;
    box.translate = {3800.0, 0.0, 3800.0};
    box.scale = glm::dvec3(300.0);
    box.onGround = true;
    cone.mesh = render::MeshKind::Cone;
    cone.translate = {0.0, 2.0, 0.0};
    box.children = {cone};
    for (render::Shading shading : render::kShadings)
        for (std::uint32_t effects : {0u, std::uint32_t(render::kEffectFog), std::uint32_t(render::kEffectEdges | render::kEffectFog)}) {
            render::TerrainSettings s;
            s.key = {shading, terrain::Spacing::FractionalOdd, terrain::LodPolicy::Distance, effects};
            s.knob = 64.0f;
            s.viewportHeight = 120;
            s.shading.lightPosition = terrain::northWestLight(map);
            target.value().clear(0.62f, 0.74f, 0.86f);
            ASSERT_TRUE(rig.value()->renderer.draw(camera, s));
            const render::Rgba8Image bare{160, 120, target.value().readRgba8()};
            s.objects = scene::placeObjects({box}, 0.0, map);
            target.value().clear(0.62f, 0.74f, 0.86f);
            const auto stats = rig.value()->renderer.draw(camera, s);
            ASSERT_TRUE(stats) << s.key.name() << ": " << stats.error().message;
            const render::Rgba8Image with{160, 120, target.value().readRgba8()};
            EXPECT_GT(test::compareImages(with, bare, 8).badPixels, 100) << s.key.name() << ": the objects are not in the frame";
        }
}
