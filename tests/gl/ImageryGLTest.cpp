// Imagery lines up with the map within one texel: a synthetic image in WGS 84 (longitude and
// latitude) with red squares at known coordinates is draped over a map in UTM zone 10N (Mount St
// Helens' DEM on NAD27 where ../shared has it, else hills written here on WGS 84 / UTM 10N), and
// each square is found in the frame where its coordinates project: the datum shift and the
// projection both lie between the two georeferencings, and GDAL's warp resolves them.
#include <cmath>
#include <filesystem>

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/raster/Imagery.h"
#include "engine/raster/SourceAccess.h"
#include "engine/render/ImageFile.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/scene/FrameSetup.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/support/Scratch.h"

using namespace tessera;

namespace {

namespace fs = std::filesystem;
constexpr int kWidth = 640, kHeight = 480;

// Hills of 327 x 468 texels of 30 m in WGS 84 / UTM zone 10N, near St Helens.
fs::path writeUtmHills(const fs::path& out) {
    raster::registerGdal();
    GDALDatasetUniquePtr ds(GetGDALDriverManager()->GetDriverByName("GTiff")->Create(out.c_str(), 327, 468, 1, GDT_Float32, nullptr));
    std::vector<float> h(327 * 468);
    for (int z = 0; z < 468; ++z)
        for (int x = 0; x < 327; ++x) h[std::size_t(z) * 327 + x] = float(1500.0 + 300.0 * std::sin(x * 0.03) * std::cos(z * 0.025));
    EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 327, 468, h.data(), 327, 468, GDT_Float32, 0, 0, nullptr), CE_None);
    double gt[6] = {557805.0, 30.0, 0.0, 5122005.0, 0.0, -30.0};
    ds->SetGeoTransform(gt);
    OGRSpatialReference utm;
    utm.importFromEPSG(32610);
    ds->SetSpatialRef(&utm);
    return out;
}

struct Feature {
    double lon, lat;
};

// A 1024² RGB image in WGS 84 over [lon0, lon1] x [lat0, lat1], grey, with a red square of
// `side` degrees of latitude (and as many metres of longitude) centred on each feature.
void writeImage(const fs::path& out, double lon0, double lon1, double lat0, double lat1, const std::vector<Feature>& features) {
    constexpr int n = 1024;
    GDALDatasetUniquePtr ds(GetGDALDriverManager()->GetDriverByName("GTiff")->Create(out.c_str(), n, n, 3, GDT_Byte, nullptr));
    const double dx = (lon1 - lon0) / n, dy = (lat1 - lat0) / n;
    const double halfLat = 0.00030, halfLon = halfLat / std::cos(lat0 * 3.14159265358979 / 180.0);  // about 67 m across
    std::vector<std::uint8_t> rgb(std::size_t(n) * n * 3, 110);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double lon = lon0 + (x + 0.5) * dx, lat = lat1 - (y + 0.5) * dy;
            for (const Feature& f : features)
                if (std::abs(lon - f.lon) < halfLon && std::abs(lat - f.lat) < halfLat) {
                    std::uint8_t* p = &rgb[(std::size_t(y) * n + x) * 3];
                    p[0] = 240, p[1] = 16, p[2] = 16;
                }
        }
    int bands[3] = {1, 2, 3};
    EXPECT_EQ(ds->RasterIO(GF_Write, 0, 0, n, n, rgb.data(), n, n, GDT_Byte, 3, bands, 3, 3 * n, 1, nullptr), CE_None);
    double gt[6] = {lon0, dx, 0.0, lat1, 0.0, -dy};
    ds->SetGeoTransform(gt);
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4326);
    ds->SetSpatialRef(&wgs84);
}

// Coordinates between the map's CRS and WGS 84, longitude first in both.
struct Transform {
    explicit Transform(const std::string& mapWkt) {
        map.importFromWkt(mapWkt.c_str());
        wgs84.importFromEPSG(4326);
        map.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        toWgs84.reset(OGRCreateCoordinateTransformation(&map, &wgs84));
        toMap.reset(OGRCreateCoordinateTransformation(&wgs84, &map));
    }
    glm::dvec2 run(OGRCoordinateTransformation& t, glm::dvec2 p) const {
        EXPECT_TRUE(t.Transform(1, &p.x, &p.y));
        return p;
    }
    OGRSpatialReference map, wgs84;
    std::unique_ptr<OGRCoordinateTransformation> toWgs84, toMap;
};

class ImageryGLTest : public test::GlTest {};

TEST_F(ImageryGLTest, FeaturesAtKnownCoordinatesAppearWithinATexelOfWhereTheyProject) {
    const fs::path dir = test::scratchDir();
    const fs::path shared = TESSERA_SHARED_HEIGHTMAPS "/mt_st_helens/SainteHelens.dem";
    terrain::HeightmapOptions options;
    options.fillVoids = true;
    auto loaded = terrain::Heightmap::load(fs::exists(shared) ? shared : writeUtmHills(dir / "hills.tif"), options);
    ASSERT_TRUE(loaded) << loaded.error().message;
    const terrain::Heightmap& map = loaded.value();
    ASSERT_TRUE(map.geo());
    const raster::GeoReference& geo = *map.geo();
    const Transform t(geo.wkt);
    // The map's corners in WGS 84, and features inside its middle, away from the edges.
    const auto& gt = geo.transform;
    const glm::dvec2 nw = t.run(*t.toWgs84, {gt[0], gt[3]});
    const glm::dvec2 se = t.run(*t.toWgs84, {gt[0] + map.width() * gt[1], gt[3] + map.height() * gt[5]});
    const auto at = [&](double u, double v) { return Feature{nw.x + u * (se.x - nw.x), nw.y + v * (se.y - nw.y)}; };
    const std::vector<Feature> features = {at(0.5, 0.5), at(0.38, 0.42), at(0.62, 0.4), at(0.4, 0.6), at(0.6, 0.62)};
    writeImage(dir / "image.tif", nw.x - 0.01, se.x + 0.01, se.y - 0.01, nw.y + 0.01, features);

    auto imagery = raster::loadImagery((dir / "image.tif").string(), {map.width(), map.height(), map.geo(), 8192});
    ASSERT_TRUE(imagery) << imagery.error().message;
    EXPECT_EQ(imagery.value().alignment.rfind("reprojected from WGS 84", 0), 0u) << imagery.value().alignment;
    auto rig = test::terrainRig(map, 16);
    ASSERT_TRUE(rig) << rig.error().message;
    rig.value()->renderer.setImagery(imagery.value());

    // Steeply down onto the map's middle, 30 m texels about 4 pixels wide.
    const glm::dvec3 centre(map.width() * map.spacing().x * 0.5, 0.0, map.height() * map.spacing().y * 0.5);
    const glm::dvec3 target(centre.x, map.heightAt(centre.x, centre.z), centre.z);
    const glm::dvec3 eye = target + glm::dvec3(0.0, 4800.0, 900.0);
    scene::Scene sc;
    sc.imagery = dir / "image.tif";
    for (render::Shading shading : {render::Shading::Phong, render::Shading::Gouraud}) {
        sc.key.shading = shading;
        const math::CameraDesc d = scene::frameCamera(sc, map, double(kWidth) / kHeight, eye, target, glm::dvec3(0.0));
        const auto camera = math::Camera::create(d).value();
        auto fb = gl::OffscreenTarget::create(kWidth, kHeight, 0, false, d.depth == math::DepthMode::ReversedZ);
        ASSERT_TRUE(fb) << fb.error().message;
        fb.value().bind();
        fb.value().clear(0.62f, 0.74f, 0.86f, math::farDepth(d.depth));
        render::TerrainSettings s = scene::frameSettings(sc, map, glm::dvec3(0.0), kHeight, 0.0);
        ASSERT_TRUE(s.key.effects & render::kEffectImagery);
        s.key.policy = terrain::LodPolicy::Uniform;
        s.knob = 16.0f;  // a segment per texel
        const auto drawn = rig.value()->renderer.draw(camera, s);
        ASSERT_TRUE(drawn) << drawn.error().message;
        const auto rgba = fb.value().readRgba8();
        // Kept with the scratch folder when the test fails, to look at.
        ASSERT_TRUE(render::writeRgba8(test::artefact(std::string(render::shadingName(shading)) + ".png"), {kWidth, kHeight, rgba}));

        const glm::dmat4 toClip = glm::dmat4(camera.cameraToScreen()) * camera.worldToCameraD();
        for (const Feature& f : features) {
            // Where the feature lies on the map: its texel, then the model's metres and the height there.
            const glm::dvec2 p = t.run(*t.toMap, {f.lon, f.lat});
            const double tx = (p.x - geo.origin.x) / gt[1], tz = (p.y - geo.origin.y) / gt[5];
            const double mx = tx * map.spacing().x, mz = tz * map.spacing().y;
            const glm::dvec4 clip = toClip * glm::dvec4(mx, map.heightAt(mx, mz), mz, 1.0);
            const glm::dvec2 expected((clip.x / clip.w * 0.5 + 0.5) * kWidth, (0.5 - clip.y / clip.w * 0.5) * kHeight);
            // A texel's width in pixels there: what the alignment must be within.
            const glm::dvec4 next = toClip * glm::dvec4(mx + map.spacing().x, map.heightAt(mx, mz), mz, 1.0);
            const double texelPx = std::abs((next.x / next.w - clip.x / clip.w) * 0.5 * kWidth);
            ASSERT_GT(texelPx, 2.0);
            // The red pixels within 6 texels of there: their centroid.
            glm::dvec2 sum(0.0);
            int n = 0;
            const int r = int(6 * texelPx);
            for (int y = std::max(0, int(expected.y) - r); y < std::min(kHeight, int(expected.y) + r); ++y)
                for (int x = std::max(0, int(expected.x) - r); x < std::min(kWidth, int(expected.x) + r); ++x) {
                    const std::uint8_t* c = &rgba[(std::size_t(y) * kWidth + x) * 4];
                    if (c[0] > 2 * c[1] + 20 && c[0] > 2 * c[2] + 20) {
                        sum += glm::dvec2(x + 0.5, y + 0.5);
                        ++n;
                    }
                }
            ASSERT_GT(n, 10) << "no red square near (" << expected.x << ", " << expected.y << ")";
            const glm::dvec2 found = sum / double(n);
            EXPECT_LT(glm::length(found - expected), texelPx)
                << render::shadingName(shading) << ": feature at " << f.lon << ", " << f.lat << " found at (" << found.x << ", " << found.y
                << "), expected (" << expected.x << ", " << expected.y << "), a texel " << texelPx << " px";
        }
    }
}

}  // namespace
