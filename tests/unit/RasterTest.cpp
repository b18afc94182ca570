// Heightmaps as published: every GDAL sample type in its own units, georeferenced spacing and
// placement (projected and geographic), no-data refused or filled, SRTM .hgt, colour encodings.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include "engine/raster/GdalRaster.h"
#include "engine/raster/GeoReference.h"
#include "engine/terrain/Heightmap.h"
#include "tests/support/Scratch.h"

using namespace tessera;
using core::ErrorCode;
using terrain::Heightmap;
using terrain::HeightmapOptions;
namespace fs = std::filesystem;

namespace {

// A raster to write: samples per band (row 0 first), and what the file says about itself.
struct Spec {
    int width = 2, height = 2;
    GDALDataType type = GDT_Float32;
    std::vector<std::vector<double>> bands;
    std::optional<std::array<double, 6>> geotransform;
    int epsg = 0;
    std::optional<double> noData;
    double scale = 1.0, offset = 0.0;
    std::string unit;
};

class RasterTest : public ::testing::Test {
protected:
    void SetUp() override {
        mDir = test::scratchDir();
        raster::registerGdal();
    }

    // Written through GDAL's own drivers (GTiff, PNG, SRTMHGT) from an in-memory dataset.
    fs::path write(const std::string& name, const Spec& s, const char* driver = "GTiff") {
        GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
        GDALDatasetUniquePtr ds(mem->Create("", s.width, s.height, int(s.bands.size()), s.type, nullptr));
        for (std::size_t b = 0; b < s.bands.size(); ++b) {
            GDALRasterBand* band = ds->GetRasterBand(int(b) + 1);
            std::vector<double> v = s.bands[b];
            EXPECT_EQ(band->RasterIO(GF_Write, 0, 0, s.width, s.height, v.data(), s.width, s.height, GDT_Float64, 0, 0, nullptr),
                      CE_None);
            if (s.noData) band->SetNoDataValue(*s.noData);
            if (s.scale != 1.0) band->SetScale(s.scale);
            if (s.offset != 0.0) band->SetOffset(s.offset);
            if (!s.unit.empty()) band->SetUnitType(s.unit.c_str());
        }
        if (s.geotransform) ds->SetGeoTransform(const_cast<double*>(s.geotransform->data()));
        if (s.epsg) {
            OGRSpatialReference srs;
            EXPECT_EQ(srs.importFromEPSG(s.epsg), OGRERR_NONE);
            srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
            ds->SetSpatialRef(&srs);
        }
        const fs::path p = mDir / name;
        GDALDatasetUniquePtr out(GetGDALDriverManager()->GetDriverByName(driver)->CreateCopy(p.c_str(), ds.get(), FALSE,
                                                                                            nullptr, nullptr, nullptr));
        EXPECT_TRUE(out) << CPLGetLastErrorMsg();
        return p;
    }

    fs::path mDir;
};

// 4 x 3 Int16 with three declared no-data samples, the first at column 1, row 1.
Spec voids() {
    Spec s;
    s.width = 4;
    s.height = 3;
    s.type = GDT_Int16;
    s.bands = {{5, 5, 5, 5, 5, -32768, -32768, 5, 5, 5, 5, -32768}};
    s.noData = -32768;
    return s;
}

HeightmapOptions fill() {
    HeightmapOptions o;
    o.fillVoids = true;
    return o;
}

void expectError(const core::Result<Heightmap>& r, ErrorCode code, const std::string& mentions) {
    ASSERT_FALSE(r) << "expected " << mentions;
    EXPECT_EQ(r.error().code, code) << r.error().message;
    EXPECT_NE(r.error().message.find(mentions), std::string::npos) << r.error().message;
}

}  // namespace

TEST_F(RasterTest, EverySampleTypeLoadsInItsOwnUnits) {
    const struct {
        GDALDataType type;
        std::vector<double> values;
    } cases[] = {{GDT_Byte, {0, 1, 200, 255}},
                 {GDT_UInt16, {0, 1, 40000, 65535}},
                 {GDT_Int16, {-32767, -1, 0, 8848}},
                 {GDT_Int32, {-400, 0, 100000, 16777216}},
                 {GDT_Float32, {-10.5, 0.25, 8848.125, 1e-3}},
                 {GDT_Float64, {-430.5, 0.1, 8848.86, 1e6}}};
    for (const auto& c : cases) {
        const std::string type = GDALGetDataTypeName(c.type);
        Spec s;
        s.type = c.type;
        s.bands = {c.values};
        const auto map = Heightmap::load(write(type + ".tif", s), {});
        ASSERT_TRUE(map) << type << ": " << map.error().message;
        EXPECT_EQ(map.value().sampleType(), type);
        for (int i = 0; i < 4; ++i)
            EXPECT_EQ(map.value().at(i % 2, i / 2), static_cast<float>(c.values[std::size_t(i)])) << type << " sample " << i;
    }
}

TEST_F(RasterTest, BandScaleOffsetAndFeetBecomeMetres) {
    Spec s;
    s.type = GDT_Int16;
    s.bands = {{0, 10, -20, 1000}};
    s.scale = 0.5;
    s.offset = 100.0;
    s.unit = "ft";
    const auto map = Heightmap::load(write("feet.tif", s), terrain::squareTexels(2.0, 1.0, 1.0));
    ASSERT_TRUE(map) << map.error().message;
    // metres = option offset + option scale * (file offset + file scale * stored) * 0.3048
    EXPECT_FLOAT_EQ(map.value().at(1, 0), float(1.0 + 2.0 * (100.0 + 5.0) * 0.3048));
    EXPECT_FLOAT_EQ(map.value().at(1, 1), float(1.0 + 2.0 * (100.0 + 500.0) * 0.3048));
    s.unit = "furlong";
    expectError(Heightmap::load(write("furlong.tif", s), {}), ErrorCode::UnsupportedFormat, "height unit 'furlong'");
}

TEST_F(RasterTest, ProjectedSpacingAndPlacementComeFromTheFile) {
    Spec s;
    s.width = 3;
    s.bands = {{1, 2, 3, 4, 5, 6}};
    s.geotransform = {{500000.0, 30.0, 0.0, 5000000.0, 0.0, -45.0}};
    s.epsg = 32610;  // WGS 84 / UTM zone 10N
    const auto map = Heightmap::load(write("utm.tif", s), {});
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_EQ(map.value().spacing(), glm::vec2(30.0f, 45.0f));
    EXPECT_NE(map.value().spacingSource().find("UTM zone 10N"), std::string::npos) << map.value().spacingSource();
    // Texel (0, 0)'s centre, half a texel in from the geotransform's corner; z = -northing.
    EXPECT_EQ(map.value().placement(), glm::dvec3(500015.0, 0.0, -4999977.5));
    // An option overrides the file.
    HeightmapOptions o;
    o.texelSize = glm::dvec2(7.0, 8.0);
    const auto overridden = Heightmap::load(write("utm.tif", s), o);
    ASSERT_TRUE(overridden);
    EXPECT_EQ(overridden.value().spacing(), glm::vec2(7.0f, 8.0f));
    EXPECT_EQ(overridden.value().spacingSource(), "the texel size option");
}

TEST_F(RasterTest, ProjectedFeetAreConvertedToMetres) {
    Spec s;
    s.bands = {{1, 2, 3, 4}};
    s.geotransform = {{1000000.0, 100.0, 0.0, 500000.0, 0.0, -100.0}};
    s.epsg = 2927;  // NAD83(HARN) / Washington South (ftUS)
    const auto map = Heightmap::load(write("ftus.tif", s), {});
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_FLOAT_EQ(map.value().spacing().x, float(100.0 * 1200.0 / 3937.0));
    EXPECT_FLOAT_EQ(map.value().spacing().y, float(100.0 * 1200.0 / 3937.0));
}

TEST(GeoReferenceTest, MetresPerDegreeMatchTheEllipsoid) {
    constexpr double a = 6378137.0, invF = 298.257223563, pi = 3.14159265358979323846;
    const double e2 = (2.0 - 1.0 / invF) / invF;
    // At the equator a degree of longitude is the semi-major axis' arc, of latitude the
    // meridian's radius of curvature a(1 - e^2); 1e-6 m is double rounding.
    const glm::dvec2 equator = raster::geographicSpacing(1.0, 1.0, 0.0, a, invF);
    EXPECT_NEAR(equator.x, a * pi / 180.0, 1e-6);
    EXPECT_NEAR(equator.y, a * (1.0 - e2) * pi / 180.0, 1e-6);
    // Elsewhere against the WGS 84 series for a degree's length (cos 2, 3, 4, 5 phi terms, good to
    // about 0.01 m): a different route to the same numbers.
    for (double latitude : {27.5, 45.0, 60.0}) {
        const double p = latitude * pi / 180.0;
        const glm::dvec2 d = raster::geographicSpacing(1.0, 1.0, latitude, a, invF);
        EXPECT_NEAR(d.x, 111412.84 * std::cos(p) - 93.5 * std::cos(3 * p) + 0.118 * std::cos(5 * p), 0.05) << latitude;
        EXPECT_NEAR(d.y, 111132.954 - 559.822 * std::cos(2 * p) + 1.175 * std::cos(4 * p), 0.05) << latitude;
    }
    // A sphere (inverse flattening 0): both are the radius' arc times cos(latitude) for x.
    const glm::dvec2 sphere = raster::geographicSpacing(1.0, 1.0, 60.0, 6371000.0, 0.0);
    EXPECT_NEAR(sphere.x, 6371000.0 * pi / 180.0 * 0.5, 1e-6);
    EXPECT_NEAR(sphere.y, 6371000.0 * pi / 180.0, 1e-6);
}

TEST_F(RasterTest, GeographicSpacingIsConvertedAtTheCentralLatitude) {
    // 3 arc-seconds from 28 N, 86 E, as SRTM3 tile N27E086: 82.3 x 92.3 m (the shared README).
    Spec s;
    s.width = 4;
    s.height = 3;
    s.bands = {std::vector<double>(12, 100.0)};
    const double step = 1.0 / 1200.0;
    s.geotransform = {{86.0 - step / 2, step, 0.0, 28.0 + step / 2, 0.0, -step}};
    s.epsg = 4326;
    const auto map = Heightmap::load(write("geo.tif", s), {});
    ASSERT_TRUE(map) << map.error().message;
    const double latitude = 28.0 + step / 2 - 1.5 * step;  // the grid's centre
    const glm::dvec2 expected = raster::geographicSpacing(step, step, latitude, 6378137.0, 298.257223563);
    EXPECT_FLOAT_EQ(map.value().spacing().x, float(expected.x));
    EXPECT_FLOAT_EQ(map.value().spacing().y, float(expected.y));
    EXPECT_NEAR(map.value().spacing().x, 81.9, 0.1);  // at 28 N, a little less than the tile's 27.5 N
    EXPECT_NEAR(map.value().spacing().y, 92.35, 0.05);
    ASSERT_TRUE(map.value().geo());
    EXPECT_TRUE(map.value().geo()->geographic);
    EXPECT_EQ(map.value().geo()->origin, glm::dvec2(86.0, 28.0));
    EXPECT_EQ(map.value().placement(), glm::dvec3(0.0));  // degrees have no flat placement
}

TEST_F(RasterTest, SouthUpRowsAreFlippedSoRowZeroIsNorth) {
    Spec s;
    s.bands = {{1, 2, 3, 4}};  // row 0 is the south row here
    s.geotransform = {{500000.0, 10.0, 0.0, 4000000.0, 0.0, 10.0}};
    s.epsg = 32610;
    const auto map = Heightmap::load(write("southup.tif", s), {});
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_EQ(map.value().at(0, 0), 3.0f);
    EXPECT_EQ(map.value().at(1, 1), 2.0f);
    EXPECT_EQ(map.value().placement(), glm::dvec3(500005.0, 0.0, -4000015.0));
}

TEST_F(RasterTest, RotatedGridsAreRefusedAndACrsLessGeotransformIsIgnoredWithAWarning) {
    Spec s;
    s.bands = {{1, 2, 3, 4}};
    s.geotransform = {{0.0, 10.0, 2.0, 0.0, 0.0, -10.0}};
    s.epsg = 32610;
    expectError(Heightmap::load(write("rotated.tif", s), {}), ErrorCode::UnsupportedFormat, "rotated or sheared");
    s.geotransform = {{0.0, 10.0, 0.0, 0.0, 0.0, -10.0}};
    s.epsg = 0;
    const auto map = Heightmap::load(write("nocrs.tif", s), {});
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_EQ(map.value().spacing(), glm::vec2(1.0f));
    ASSERT_EQ(map.value().warnings().size(), 1u);
    EXPECT_NE(map.value().warnings()[0].find("without a CRS is ignored"), std::string::npos) << map.value().warnings()[0];
}

TEST_F(RasterTest, NoDataIsRefusedNamingTheCountAndTheFirstPosition) {
    const fs::path p = write("voids.tif", voids());
    expectError(Heightmap::load(p, {}), ErrorCode::NoDataSample,
                "3 no-data samples (value -32768), the first at column 1, row 1; --fill-voids");
    // With filling: a flat rim fills flat (inverse-distance weights sum to one; 1e-4 m is float
    // rounding of the weighted sum), and every other sample is as stored.
    const auto map = Heightmap::load(p, fill());
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_EQ(map.value().filledVoids(), 3u);
    for (float h : map.value().metres()) EXPECT_NEAR(h, 5.0f, 1e-4f);
    EXPECT_NE(map.value().describe().find("3 voids filled"), std::string::npos) << map.value().describe();
}

TEST_F(RasterTest, FilledVoidsLieWithinTheirRimAndNaNIsAVoidToo) {
    // A ramp 0..70 m west to east with a 3x3 void (NaN, no declared no-data) in the middle.
    Spec s;
    s.width = s.height = 8;
    std::vector<double> v(64);
    for (int i = 0; i < 64; ++i) v[std::size_t(i)] = 10.0 * (i % 8);
    for (int z = 3; z < 6; ++z)
        for (int x = 3; x < 6; ++x) v[std::size_t(z * 8 + x)] = std::numeric_limits<double>::quiet_NaN();
    s.bands = {v};
    const fs::path p = write("nan.tif", s);
    expectError(Heightmap::load(p, {}), ErrorCode::NonFiniteSample, "9 NaN or infinite samples, the first at column 3, row 3");
    const auto map = Heightmap::load(p, fill());
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_EQ(map.value().filledVoids(), 9u);
    for (int z = 3; z < 6; ++z)
        for (int x = 3; x < 6; ++x) {
            EXPECT_GE(map.value().at(x, z), 20.0f) << x << "," << z;  // the rim's columns 2 and 6
            EXPECT_LE(map.value().at(x, z), 60.0f) << x << "," << z;
        }
    // Filled from both sides, the void's west column is lower than its east one.
    EXPECT_LT(map.value().at(3, 4), map.value().at(5, 4));
}

TEST_F(RasterTest, AMapOfVoidsAloneCannotBeFilled) {
    Spec s;
    s.type = GDT_Int16;
    s.bands = {{-1, -1, -1, -1}};
    s.noData = -1;
    expectError(Heightmap::load(write("allvoid.tif", s), fill()), ErrorCode::NonFiniteSample, "every sample is a void");
}

TEST_F(RasterTest, SrtmHgtReadsWithTheSpacingItsNameImplies) {
    // An .hgt carries no header: GDAL's SRTMHGT driver places it by its file name.
    Spec s;
    s.width = s.height = 1201;
    s.type = GDT_Int16;
    std::vector<double> v(1201 * 1201);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = double((i * 7919) % 5000);
    v[1201 * 600 + 17] = -32768;
    s.bands = {v};
    s.geotransform = {{86.0 - 1.0 / 2400, 1.0 / 1200, 0.0, 28.0 + 1.0 / 2400, 0.0, -1.0 / 1200}};
    s.epsg = 4326;
    s.noData = -32768;
    const fs::path hgt = write("N27E086.hgt", s, "SRTMHGT");
    const fs::path tif = write("N27E086.tif", s);
    expectError(Heightmap::load(hgt, {}), ErrorCode::NoDataSample, "1 no-data sample (value -32768), the first at column 17, row 600");
    const auto fromHgt = Heightmap::load(hgt, fill()), fromTif = Heightmap::load(tif, fill());
    ASSERT_TRUE(fromHgt) << fromHgt.error().message;
    ASSERT_TRUE(fromTif) << fromTif.error().message;
    EXPECT_EQ(fromHgt.value().spacing(), fromTif.value().spacing());
    EXPECT_NEAR(fromHgt.value().spacing().x, 82.34, 0.01);
    EXPECT_NEAR(fromHgt.value().spacing().y, 92.34, 0.01);
    EXPECT_TRUE(std::ranges::equal(fromHgt.value().metres(), fromTif.value().metres()));
}

TEST_F(RasterTest, ColourEncodedElevationDecodesOnlyWhenAsked) {
    // Terrarium: R*256 + G + B/256 - 32768; Mapbox: -10000 + (R*65536 + G*256 + B) * 0.1.
    Spec s;
    s.type = GDT_Byte;
    s.bands = {{128, 130, 127, 162}, {0, 10, 255, 64}, {0, 128, 0, 64}};
    const fs::path p = write("terrarium.png", s, "PNG");
    expectError(Heightmap::load(p, {}), ErrorCode::UnsupportedFormat, "has 3 channels");
    HeightmapOptions o;
    o.encoding = raster::Encoding::Terrarium;
    const auto t = Heightmap::load(p, o);
    ASSERT_TRUE(t) << t.error().message;
    EXPECT_EQ(t.value().at(0, 0), 0.0f);
    EXPECT_EQ(t.value().at(1, 0), 522.5f);
    EXPECT_EQ(t.value().at(0, 1), -1.0f);
    EXPECT_EQ(t.value().at(1, 1), 8768.25f);
    o.encoding = raster::Encoding::Mapbox;
    const auto m = Heightmap::load(p, o);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_FLOAT_EQ(m.value().at(0, 0), float(-10000.0 + 128 * 65536 * 0.1));
    EXPECT_FLOAT_EQ(m.value().at(1, 0), float(-10000.0 + (130 * 65536 + 10 * 256 + 128) * 0.1));
    // A grey map named with an encoding is refused, not decoded as garbage.
    Spec grey;
    grey.type = GDT_Byte;
    grey.bands = {{1, 2, 3, 4}};
    expectError(Heightmap::load(write("grey.png", grey, "PNG"), o), ErrorCode::UnsupportedFormat,
                "mapbox encoding needs 8-bit RGB; this has 1 channel of Byte");
}

TEST_F(RasterTest, DecodingFromMemoryGivesTheFilesMap) {
    Spec s;
    s.width = 3;
    s.type = GDT_Int16;
    s.bands = {{1, 2, 3, 4, -9999, 6}};
    s.geotransform = {{500000.0, 30.0, 0.0, 5000000.0, 0.0, -45.0}};
    s.epsg = 32610;
    s.noData = -9999;
    const fs::path p = write("mem.tif", s);
    std::ifstream in(p, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    const auto a = Heightmap::load(p, fill()), b = Heightmap::decode(bytes, "mem.tif", fill());
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(std::ranges::equal(a.value().metres(), b.value().metres()));
    EXPECT_EQ(a.value().spacing(), b.value().spacing());
    EXPECT_EQ(a.value().placement(), b.value().placement());
}

// The published SRTM3 tile exactly as distributed (../shared: Int16, no-data -32768, geographic),
// and its .hgt form written here by GDAL's SRTMHGT driver.
TEST_F(RasterTest, PublishedSrtmTileIsRefusedThenFilledAtItsTrueSpacing) {
    const fs::path tile = TESSERA_SHARED_HEIGHTMAPS "/mt_everest/mt_everest_90m.tif";
    const fs::path filled = TESSERA_SHARED_HEIGHTMAPS "/mt_everest/mt_everest_srtm3_filled_f32.tif";
    if (!fs::exists(tile) || !fs::exists(filled)) GTEST_SKIP() << "no shared SRTM tile";
    GDALDatasetUniquePtr source(GDALDataset::Open(tile.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    ASSERT_TRUE(source);
    const fs::path hgt = mDir / "N27E086.hgt";
    GDALDatasetUniquePtr copy(GetGDALDriverManager()->GetDriverByName("SRTMHGT")->CreateCopy(hgt.c_str(), source.get(), FALSE,
                                                                                             nullptr, nullptr, nullptr));
    ASSERT_TRUE(copy) << CPLGetLastErrorMsg();
    copy.reset();
    // The shared README: 130,953 voids; the filled file keeps every measured sample unchanged.
    const auto reference = Heightmap::load(filled, terrain::squareTexels(1.0, 0.0, 1.0));
    ASSERT_TRUE(reference) << reference.error().message;
    const glm::dvec2 spacing = raster::geographicSpacing(1.0 / 1200, 1.0 / 1200, 27.5, 6378137.0, 298.257223563);
    std::vector<float> first;
    for (const fs::path& file : {tile, hgt}) {
        expectError(Heightmap::load(file, {}), ErrorCode::NoDataSample, "130953 no-data samples (value -32768)");
        const auto map = Heightmap::load(file, fill());
        ASSERT_TRUE(map) << map.error().message;
        const Heightmap& m = map.value();
        EXPECT_EQ(m.filledVoids(), 130953u) << file;
        EXPECT_EQ(m.width(), 1201);
        // 1e-3 m: the centre latitude 27.5 is exact only up to the geotransform's rounding.
        EXPECT_NEAR(m.spacing().x, spacing.x, 1e-3) << file;
        EXPECT_NEAR(m.spacing().y, spacing.y, 1e-3) << file;
        std::size_t same = 0;
        for (int z = 0; z < 1201; ++z)
            for (int x = 0; x < 1201; ++x) {
                const float h = m.at(x, z), r = reference.value().at(x, z);
                same += h == r;
                // Inverse-distance weights are convex: a filled sample lies within the measured range.
                EXPECT_TRUE(h >= 192.0f && h <= 8642.0f) << file << " " << x << "," << z << ": " << h;
            }
        // Every measured sample as published (and a few filled ones that happen to agree).
        EXPECT_GE(same, 1201u * 1201u - 130953u) << file;
        if (first.empty()) first.assign(m.metres().begin(), m.metres().end());
        else EXPECT_TRUE(std::ranges::equal(m.metres(), first)) << "the .hgt and the GeoTIFF fill differently";
    }
}

// Past the memory budget the map is read a band of rows at a time into a scratch file and mapped:
// the same map to the bit as in memory. 3 x 1,500,000 texels take two bands of the reader's 4 M
// samples, and this file is south-up, so its rows land mirrored across both.
TEST_F(RasterTest, PastTheMemoryBudgetTheMapIsMappedBitForBitAsInMemory) {
    Spec s;
    s.width = 3;
    s.height = 1500000;
    s.type = GDT_Int16;
    std::vector<double> v(std::size_t(s.width) * s.height);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = double(i * 7919 % 4001) - 2000.0;
    s.bands = {v};
    s.scale = 0.5;
    s.offset = 10.0;
    s.geotransform = {{500000.0, 10.0, 0.0, 4000000.0, 0.0, 10.0}};
    s.epsg = 32610;
    const fs::path p = write("tall.tif", s);
    HeightmapOptions whole;
    whole.maxSize = s.height;
    HeightmapOptions budget = whole;
    budget.memoryBudget = 1;
    budget.scratchFolder = mDir / "scratch";
    fs::create_directory(budget.scratchFolder);
    const auto inMemory = Heightmap::load(p, whole);
    const auto mapped = Heightmap::load(p, budget);
    ASSERT_TRUE(inMemory && mapped) << (inMemory ? mapped.error().message : inMemory.error().message);
    EXPECT_FALSE(inMemory.value().outOfCore());
    EXPECT_TRUE(mapped.value().outOfCore());
    EXPECT_TRUE(std::ranges::equal(mapped.value().metres(), inMemory.value().metres()));
    EXPECT_EQ(mapped.value().at(0, 0), float(10.0 + 0.5 * v[v.size() - 3]));  // the file's last row is north
    EXPECT_EQ(mapped.value().minHeight(), inMemory.value().minHeight());
    EXPECT_EQ(mapped.value().maxHeight(), inMemory.value().maxHeight());
    EXPECT_EQ(mapped.value().spacing(), inMemory.value().spacing());
    EXPECT_EQ(mapped.value().placement(), inMemory.value().placement());
    EXPECT_NE(mapped.value().describe().find("out of core"), std::string::npos) << mapped.value().describe();
    EXPECT_TRUE(fs::is_empty(budget.scratchFolder)) << "the scratch file is unlinked as it is made";
    // Pages handed back are read again from the file.
    mapped.value().releasePages();
    EXPECT_EQ(mapped.value().at(2, s.height - 1), inMemory.value().at(2, s.height - 1));
    // A map within the budget stays in memory.
    budget.memoryBudget = std::int64_t(v.size()) * 4;
    const auto fits = Heightmap::load(p, budget);
    ASSERT_TRUE(fits) << fits.error().message;
    EXPECT_FALSE(fits.value().outOfCore());
}

TEST_F(RasterTest, PastTheMemoryBudgetVoidsAreRefusedAndTheScratchFolderIsNamed) {
    const fs::path p = write("voids.tif", voids());
    HeightmapOptions o;
    o.memoryBudget = 1;
    o.scratchFolder = mDir;
    expectError(Heightmap::load(p, o), ErrorCode::NoDataSample,
                "3 no-data samples (value -32768), the first at column 1, row 1; --fill-voids");
    // Filling needs the whole map: refused, not filled band by band.
    o.fillVoids = true;
    expectError(Heightmap::load(p, o), ErrorCode::NoDataSample,
                "3 voids, the first at column 1, row 1: filling needs the whole map in memory, 48 bytes past the memory "
                "budget of 1 bytes");
    o.fillVoids = false;
    o.scratchFolder = mDir / "missing";
    expectError(Heightmap::load(p, o), ErrorCode::OutputFailed, "scratch file in '" + o.scratchFolder.string() + "'");
}
