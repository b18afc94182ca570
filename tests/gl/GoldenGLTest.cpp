// Reviewed golden frames of the shipped terrain: each shading model, the other two spacings, each
// surface effect, and the lecture's sphere hierarchy standing on the hills (its example scene).
// TESSERA_UPDATE_GOLDENS=1 rewrites them (then look at every one before committing).
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/scene/Scene.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/ImageCompare.h"
#include "tests/support/Scratch.h"

using namespace tessera;
using render::Shading;
using terrain::LodPolicy;
using terrain::Spacing;
namespace fs = std::filesystem;

namespace {

struct GoldenCase {
    const char* name;
    render::RenderKey key;
    // Goldens come from this Mesa llvmpipe; another LLVM may fuse or reorder float operations,
    // moving silhouette pixels by one and shading by a level or two. So: no channel more than 48
    // off (a moved silhouette pixel, sky against ground), the mean under 0.5 levels, and at most
    // 0.5% of pixels (138 of 192x144) more than 8 levels off.
    int maxDelta;
    double meanDelta;
    int maxBadPixels;
    render::EffectParams params{};
    /// A scene in heightmaps/ whose camera, key, knob and objects the frame takes instead.
    const char* scene = nullptr;
};

// The surface effects' frames: contours every 100 m (12 lines over the hills), and a fog thick
// enough to grey the far side of the map.
render::EffectParams surfaceParams() {
    render::EffectParams p;
    p.contourInterval = 100.0f;
    p.fogDensity = 2e-4f;
    p.fogFalloff = 5e-4f;
    return p;
}

const GoldenCase kCases[] = {
    {"phong_fractional_odd", {Shading::Phong, Spacing::FractionalOdd, LodPolicy::Distance, 0}, 48, 0.5, 138},
    {"gouraud_fractional_odd", {Shading::Gouraud, Spacing::FractionalOdd, LodPolicy::Distance, 0}, 48, 0.5, 138},
    {"gooch_fractional_odd", {Shading::Gooch, Spacing::FractionalOdd, LodPolicy::Distance, 0}, 48, 0.5, 138},
    {"phong_equal", {Shading::Phong, Spacing::Equal, LodPolicy::Distance, 0}, 48, 0.5, 138},
    {"phong_fractional_even", {Shading::Phong, Spacing::FractionalEven, LodPolicy::Distance, 0}, 48, 0.5, 138},
    {"materials", {Shading::Phong, Spacing::FractionalOdd, LodPolicy::Distance, render::kEffectMaterials}, 48, 0.5, 138},
    {"materials_gouraud", {Shading::Gouraud, Spacing::FractionalOdd, LodPolicy::Distance, render::kEffectMaterials}, 48, 0.5,
     138},
    {"contours", {Shading::Phong, Spacing::FractionalOdd, LodPolicy::Distance, render::kEffectContours}, 48, 0.5, 138,
     surfaceParams()},
    {"fog", {Shading::Phong, Spacing::FractionalOdd, LodPolicy::Distance, render::kEffectFog}, 48, 0.5, 138, surfaceParams()},
    {"edges_gooch", {Shading::Gooch, Spacing::FractionalOdd, LodPolicy::Distance, render::kEffectEdges}, 48, 0.5, 138},
    {"surface_effects_gooch",
     {Shading::Gooch, Spacing::FractionalOdd, LodPolicy::Distance,
      render::kEffectMaterials | render::kEffectContours | render::kEffectFog | render::kEffectEdges},
     48, 0.5, 138, surfaceParams()},
    {"sphere_hierarchy", {}, 48, 0.5, 138, {}, "hills_spheres.toml"},
};
constexpr int kBadThreshold = 8;

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

class GoldenGLTest : public test::GlTest, public ::testing::WithParamInterface<GoldenCase> {};

}  // namespace

TEST_P(GoldenGLTest, MatchesTheReviewedFrame) {
    const GoldenCase& c = GetParam();
    auto map = terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", terrain::squareTexels(0.02, 0.0, 30.0, 16384));
    ASSERT_TRUE(map) << map.error().message;
    auto renderer = test::terrainRig(map.value(), 32);
    ASSERT_TRUE(renderer) << renderer.error().message;
    math::CameraDesc view = terrain::overviewCamera(map.value(), 192.0 / 144.0, 50.0);
    render::TerrainSettings settings;
    settings.key = c.key;
    settings.knob = 128.0f;
    settings.params = c.params;
    if (c.scene) {
        // At 192 x 144, neither supersampled nor wider: the hierarchy's shapes and edges are the point.
        const auto sc = scene::loadScene(fs::path(TESSERA_HEIGHTMAPS) / c.scene);
        ASSERT_TRUE(sc) << sc.error().message;
        view.eye = *sc.value().eye;
        view.target = *sc.value().target;
        view.fovYDegrees = sc.value().camera.fovYDegrees;
        settings.key = sc.value().key;
        settings.knob = sc.value().knob;
        settings.params = sc.value().params;
        settings.objects = scene::placeObjects(sc.value().objects, sc.value().time, map.value());
    }
    auto target = gl::OffscreenTarget::create(192, 144, 0, false, false, settings.key.effects & render::kEffectEdges);
    ASSERT_TRUE(target);
    const auto camera = math::Camera::create(view).value();
    settings.viewportHeight = 144;
    settings.shading.lightPosition = terrain::northWestLight(map.value());

    target.value().bind();
    target.value().clear(0.62f, 0.74f, 0.86f);  // edge data to zero: no surface
    ASSERT_TRUE(renderer.value()->renderer.draw(camera, settings));
    const render::Rgba8Image actual{192, 144, target.value().readRgba8()};
    // A frame of sky alone, or of nothing, must neither pass nor become a golden: this render
    // shows both terrain and sky (the clear colour 0.62, 0.74, 0.86 is 158, 189, 219).
    int sky = 0;
    for (std::size_t i = 0; i < actual.pixels.size(); i += 4)
        sky += actual.pixels[i] == 158 && actual.pixels[i + 1] == 189 && actual.pixels[i + 2] == 219;
    const int total = actual.width * actual.height;
    EXPECT_GT(total - sky, total / 3) << c.name << ": too little terrain";
    EXPECT_GT(sky, total / 50) << c.name << ": no sky: the camera is not where the overview puts it";

    const fs::path golden = fs::path(TESSERA_GOLDEN_DIR) / "TerrainGolden" / (std::string(c.name) + ".png");
    if (std::getenv("TESSERA_UPDATE_GOLDENS")) {
        ASSERT_FALSE(HasFailure()) << "not writing a frame that fails the checks above";
        ASSERT_TRUE(render::writeRgba8(golden, actual));
        GTEST_SKIP() << "wrote " << golden << ": look at it before committing";
    }
    const auto expected = render::readRgba8(golden);
    ASSERT_TRUE(expected) << expected.error().message;
    ASSERT_EQ(expected.value().width, actual.width);
    ASSERT_EQ(expected.value().height, actual.height);

    const auto d = test::compareImages(actual, expected.value(), kBadThreshold);
    const bool pass = d.maxDelta <= c.maxDelta && d.meanDelta <= c.meanDelta && d.badPixels <= c.maxBadPixels;
    if (!pass) {
        const fs::path actualPath = test::artefact("actual.png"), diffPath = test::artefact("diff.png");
        (void)render::writeRgba8(actualPath, actual);
        (void)render::writeRgba8(diffPath, test::diffImage(actual, expected.value()));
        std::string worst;
        for (const auto& w : d.worst) worst += "\n  " + w;
        ADD_FAILURE() << c.name << ": max delta " << d.maxDelta << " (allowed " << c.maxDelta << "), mean "
                      << d.meanDelta << " (allowed " << c.meanDelta << "), " << d.badPixels
                      << " pixels off by more than " << kBadThreshold << " (allowed " << c.maxBadPixels
                      << "); actual " << actualPath.string() << ", diff " << diffPath.string() << "; worst pixels:" << worst;
    }
}

INSTANTIATE_TEST_SUITE_P(Frames, GoldenGLTest, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });
