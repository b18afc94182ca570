// The accuracy measure behind the benchmark's headline: the projected screen-space error of
// surface points placed on known pixels' rays, the reprojection guard, the statistics, coverage
// against a reference, and PSNR.
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/math/Camera.h"
#include "engine/render/Accuracy.h"

using namespace tessera;

namespace {

constexpr int kW = 16, kH = 12;
constexpr float kGround = 100.0f;

// A flat map at 100 m over 10 km, and a camera 500 m up looking along +x, level: below the
// horizon every pixel's ray meets the ground. Camera depth is then x - eye.x, and a vertical
// offset moves a point straight up the screen: f * dy / depth pixels, exactly.
terrain::Heightmap flat() {
    return terrain::Heightmap::fromSamples(2, 2, {kGround, kGround, kGround, kGround}, terrain::squareTexels(1.0, 0.0, 1e4, 16), "flat").value();
}

math::Camera level() {
    math::CameraDesc d;
    d.eye = {0.0, 500.0, 5000.0};
    d.target = {1000.0, 500.0, 5000.0};
    d.fovYDegrees = 50.0;
    d.aspect = double(kW) / kH;
    d.near = 1.0;
    d.far = 1e5;
    return math::Camera::create(d).value();
}

terrain::LodView viewOf(const math::Camera& c) {
    terrain::LodView v;
    v.worldToClip = c.cameraToClassicClip() * c.worldToCamera();
    v.drawEye = c.position();
    return v;
}

// The world point on pixel (col, row)'s ray (row 0 at the top) at height y, from the camera's
// own axes (the rows of its rotation: right, up, forward).
glm::dvec3 onRay(const math::Camera& c, double col, double row, double y) {
    const double t = std::tan(c.desc().fovYDegrees * 3.14159265358979 / 360.0);
    const double sx = ((col + 0.5) / kW * 2.0 - 1.0) * t * c.desc().aspect, sy = (1.0 - (row + 0.5) / kH * 2.0) * t;
    const glm::dmat4& m = c.worldToCameraD();
    const auto axis = [&](int r) { return glm::dvec3(m[0][r], m[1][r], m[2][r]); };
    const glm::dvec3 dir = axis(2) + sx * axis(0) + sy * axis(1);
    return c.desc().eye + dir * ((y - c.desc().eye.y) / dir.y);
}

std::vector<float> uncovered() { return std::vector<float>(std::size_t(kW) * kH * 4, 0.0f); }

void put(std::vector<float>& world, int col, int row, const glm::dvec3& p) {
    const std::size_t i = (std::size_t(row) * kW + col) * 4;
    world[i] = float(p.x), world[i + 1] = float(p.y), world[i + 2] = float(p.z), world[i + 3] = 1.0f;
}

double focal() { return math::focalPixels(kH, 50.0); }

}  // namespace

TEST(AccuracyTest, ErrorIsTheProjectedDistanceNotVerticalErrorOverDistance) {
    const math::Camera c = level();
    auto world = uncovered();
    // 2 m above the ground on the centre-bottom pixel and on the bottom-left corner pixel.
    const glm::dvec3 centre = onRay(c, kW / 2, kH - 1, kGround + 2.0), corner = onRay(c, 0, kH - 1, kGround + 2.0);
    put(world, kW / 2, kH - 1, centre);
    put(world, 0, kH - 1, corner);
    const auto e = render::pixelErrors(world, {}, kW, kH, viewOf(c), flat());
    const double expectCorner = 2.0 * focal() / (corner.x - c.desc().eye.x);
    EXPECT_NEAR(e.signedPx[std::size_t(kH - 1) * kW], expectCorner, 1e-3 * expectCorner);
    EXPECT_NEAR(e.signedPx[std::size_t(kH - 1) * kW + kW / 2], 2.0 * focal() / (centre.x - c.desc().eye.x), 1e-3);
    // The old measure, 2 m * f / distance, understates the corner by the secant of its angle.
    const double old = 2.0 * focal() / glm::length(corner - c.desc().eye);
    EXPECT_GT(e.signedPx[std::size_t(kH - 1) * kW] / old, 1.2);
    EXPECT_TRUE(std::isnan(e.signedPx[0])) << "an uncovered pixel has no error";
    EXPECT_FALSE(e.artefact[std::size_t(kH - 1) * kW]);

    // Below the ground the sign flips.
    put(world, 3, kH - 2, onRay(c, 3, kH - 2, kGround - 1.0));
    EXPECT_LT(render::pixelErrors(world, {}, kW, kH, viewOf(c), flat()).signedPx[std::size_t(kH - 2) * kW + 3], 0.0f);
}

TEST(AccuracyTest, APointThatDoesNotProjectIntoItsOwnPixelIsAnArtefactReportedApart) {
    const math::Camera c = level();
    auto world = uncovered();
    put(world, 4, kH - 1, onRay(c, 4, kH - 1, kGround + 1.0));
    // Pixel (5, kH-1) holds a point of pixel (5, 2)'s ray, far up the frame: its error would be large.
    put(world, 5, kH - 1, onRay(c, 5, kH / 2 + 1, kGround + 40.0));
    // And one a quarter pixel beside its own (beyond the tolerance, within the pixel's neighbour).
    put(world, 6, kH - 1, onRay(c, 6.75, kH - 1, kGround + 1.0));
    // And one on its own ray that the shader saw outside its patch (alpha 2).
    put(world, 7, kH - 1, onRay(c, 7, kH - 1, kGround + 1.0));
    world[(std::size_t(kH - 1) * kW + 7) * 4 + 3] = 2.0f;
    const auto e = render::measureScreenError(world, {}, kW, kH, viewOf(c), flat());
    EXPECT_EQ(e.coveredPixels, 4);
    EXPECT_EQ(e.measuredPixels, 1);
    EXPECT_EQ(e.artefactPixels, 3);
    EXPECT_EQ(e.firstArtefact, (kH - 1) * kW + 5);
    EXPECT_GT(e.artefactMaxPx, 5.0 * e.maxPx) << "the artefact would have set the maximum";
    EXPECT_GT(e.maxPx, 0.0);
}

TEST(AccuracyTest, APointAtAnotherDepthThanTheDepthBufferIsAnArtefact) {
    // On its own ray but where the depth buffer says the surface is twice as far: a point slid
    // along the ray (the rasterizer's extrapolation), not the surface the pixel shows.
    const math::Camera c = level();
    auto world = uncovered();
    const glm::dvec3 p = onRay(c, 4, kH - 1, kGround + 1.0);
    put(world, 4, kH - 1, p);
    put(world, 5, kH - 1, onRay(c, 5, kH - 1, kGround + 1.0));
    // Window depth of camera depth z for the classic projection: ndc = a + b / z (clip w = z).
    const glm::dmat4 proj(c.cameraToScreen());
    const auto windowDepth = [&](double z) { return float(((proj[2][2] * z + proj[3][2]) / z) * 0.5 + 0.5); };
    std::vector<float> depth(std::size_t(kW) * kH, 1.0f);
    const double z4 = (glm::dmat4(c.worldToCamera()) * glm::dvec4(p, 1.0)).z;
    const double z5 = (glm::dmat4(c.worldToCamera()) * glm::dvec4(onRay(c, 5, kH - 1, kGround + 1.0), 1.0)).z;
    depth[std::size_t(kH - 1) * kW + 4] = windowDepth(z4 * 2.0);
    depth[std::size_t(kH - 1) * kW + 5] = windowDepth(z5);
    auto view = viewOf(c);
    view.cameraToScreen = c.cameraToScreen();
    view.worldToCamera = c.worldToCamera();
    const auto e = render::pixelErrors(world, depth, kW, kH, view, flat());
    EXPECT_TRUE(e.artefact[std::size_t(kH - 1) * kW + 4]);
    EXPECT_FALSE(e.artefact[std::size_t(kH - 1) * kW + 5]);
}

TEST(AccuracyTest, StatisticsAreMaxNearestRankP999P99AndMeanOfMeasuredPixels) {
    // 2000 measured pixels of 1..2000 px (signs alternating), 20 uncovered, 5 artefacts of 1e6 px.
    render::PixelErrors px;
    for (int i = 1; i <= 2000; ++i) {
        px.signedPx.push_back(i % 2 ? float(i) : -float(i));
        px.artefact.push_back(false);
    }
    for (int i = 0; i < 20; ++i) {
        px.signedPx.push_back(std::numeric_limits<float>::quiet_NaN());
        px.artefact.push_back(false);
    }
    for (int i = 0; i < 5; ++i) {
        px.signedPx.push_back(1e6f);
        px.artefact.push_back(true);
    }
    const auto e = render::summarize(px);
    EXPECT_EQ(e.coveredPixels, 2005);
    EXPECT_EQ(e.measuredPixels, 2000);
    EXPECT_EQ(e.artefactPixels, 5);
    EXPECT_EQ(e.firstArtefact, 2020);
    EXPECT_EQ(e.maxPx, 2000.0);
    EXPECT_EQ(e.p999Px, 1998.0);  // the 1998th of 2000 sorted values
    EXPECT_EQ(e.p99Px, 1980.0);
    EXPECT_DOUBLE_EQ(e.meanPx, 1000.5);
    EXPECT_EQ(e.artefactMaxPx, 1e6);
    const auto none = render::summarize({{std::numeric_limits<float>::quiet_NaN()}, {false}});
    EXPECT_EQ(none.coveredPixels, 0);
    EXPECT_EQ(none.maxPx, 0.0);
}

TEST(AccuracyTest, CoverageTellsACrackFromASilhouetteShift) {
    // Reference: rows 4.. covered (ground below a straight horizon). Frame: the horizon two rows
    // lower in columns 0-7 (a silhouette 2 px off, open to the sky), and a one-pixel crack down
    // column 12 from row 6, enclosed by the surface.
    auto reference = uncovered(), frame = uncovered();
    const glm::dvec3 any(1.0, 1.0, 1.0);
    for (int row = 4; row < kH; ++row)
        for (int col = 0; col < kW; ++col) {
            put(reference, col, row, any);
            if ((col < 8 && row < 6) || (col == 12 && row >= 6)) continue;
            put(frame, col, row, any);
        }
    const auto d = render::compareCoverage(frame, reference, kW, kH);
    EXPECT_EQ(d.holes, kH - 6);
    EXPECT_EQ(d.missing, 16 + kH - 6);
    EXPECT_EQ(d.extra, 0);
    EXPECT_EQ(d.silhouettePx, 2);
    const auto same = render::compareCoverage(reference, reference, kW, kH);
    EXPECT_EQ(same.missing + same.extra + same.holes + same.silhouettePx, 0);
}

TEST(AccuracyTest, PsnrOfIdenticalImagesIsInfiniteAndOfAKnownErrorExact) {
    const render::Rgba8Image a{2, 1, {10, 20, 30, 255, 40, 50, 60, 255}};
    EXPECT_EQ(render::psnr(a, a), std::numeric_limits<double>::infinity());
    render::Rgba8Image b = a;
    b.pixels[0] = 10 + 51;  // one of 6 colour channels off by 51; alpha is not compared
    b.pixels[3] = 0;
    const double mse = 51.0 * 51.0 / 6.0;
    EXPECT_NEAR(render::psnr(b, a), 10.0 * std::log10(255.0 * 255.0 / mse), 1e-9);
}
