// Heights streamed by view: once every tile has arrived, the map and its error tables are the
// local load's and a full build's, bit for bit, whether the tables existed before the tiles came
// or were built while they came; until then frames hold the placeholder, and tiles come nearest
// the focus first.
#include <cmath>
#include <vector>

#include <gdal_priv.h>
#include <gdal_utils.h>
#include <gtest/gtest.h>

#include "engine/raster/SourceAccess.h"
#include "engine/terrain/HeightStream.h"
#include "engine/terrain/Terrain.h"
#include "tests/support/Scratch.h"

using namespace tessera;
using namespace tessera::terrain;

namespace {

// Hills of w x h Float32 samples as a COG of 256^2 blocks with overviews (GDAL's COG driver).
std::filesystem::path writeCog(int w, int h) {
    raster::registerGdal();
    GDALDatasetUniquePtr ds(GetGDALDriverManager()->GetDriverByName("MEM")->Create("", w, h, 1, GDT_Float32, nullptr));
    std::vector<float> v(std::size_t(w) * h);
    for (int z = 0; z < h; ++z)
        for (int x = 0; x < w; ++x)
            v[std::size_t(z) * w + x] = 300.0f * std::sin(0.013f * x) * std::cos(0.011f * z) + 20.0f * std::sin(0.2f * float(x + 2 * z));
    EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Float32, 0, 0, nullptr), CE_None);
    const std::filesystem::path out = test::scratchDir() / "hills.tif";
    const char* args[] = {"-of", "COG", "-co", "BLOCKSIZE=256", nullptr};
    GDALTranslateOptions* options = GDALTranslateOptionsNew(const_cast<char**>(args), nullptr);
    GDALClose(GDALTranslate(out.c_str(), GDALDataset::ToHandle(ds.get()), options, nullptr));
    GDALTranslateOptionsFree(options);
    return out;
}

void expectSameTables(const ErrorBounds& a, const ErrorBounds& b) {
    EXPECT_TRUE(a.edgeError == b.edgeError && a.edgeMinMax == b.edgeMinMax && a.edgeShift == b.edgeShift);
    EXPECT_TRUE(a.interiorError == b.interiorError && a.quarterError == b.quarterError && a.quarterMinMax == b.quarterMinMax);
    EXPECT_TRUE(a.ringWindowError == b.ringWindowError);
    EXPECT_TRUE(a.patchBounds == b.patchBounds);
}

constexpr int kWidth = 1300, kHeight = 1100;  // 3 x 3 tiles of 512, cut short; a placeholder of 650 x 550
constexpr int kMaxSegments = 16;

}  // namespace

class HeightStreamTest : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(TablesBeforeOrAfter, HeightStreamTest, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "TablesBeforeTheTiles" : "TablesWhileTheyCome"; });

TEST_P(HeightStreamTest, OnceEveryTileArrivedTheMapAndTablesAreTheLocalLoads) {
    const auto path = writeCog(kWidth, kHeight);
    const Heightmap local = Heightmap::load(path, squareTexels(1.0, 0.0, 30.0)).value();
    auto reference = Terrain::create(local, 12, 0, kMaxSegments).value();
    const ErrorBounds& full = reference.errorTables();

    auto source = raster::resolveSource(path.string(), raster::accessPolicy());
    ASSERT_TRUE(source) << source.error().message;
    auto opened = HeightStream::open(source.value(), squareTexels(1.0, 0.0, 30.0));
    ASSERT_TRUE(opened) << opened.error().message;
    HeightStream& stream = *opened.value();
    ASSERT_EQ(stream.counts().tiles, 9);
    EXPECT_NE(std::vector<float>(stream.map().metres().begin(), stream.map().metres().end()),
              std::vector<float>(local.metres().begin(), local.metres().end()))
        << "the placeholder is the overview, not the map";
    auto streamed = Terrain::create(stream.map(), 12, 0, kMaxSegments).value();
    if (GetParam()) streamed.errorTables();
    stream.focus({1299.0, 0.0}, {0.0, 0.0});  // the north-east corner first
    stream.start(streamed);
    if (!GetParam()) streamed.errorTables();  // built on the placeholder and some tiles, the rest in flight
    const std::vector<StreamArrival> arrived = stream.finish(streamed);
    ASSERT_FALSE(arrived.empty());
    if (GetParam()) {
        ASSERT_EQ(arrived.front().tiles.size(), 1u);
        EXPECT_EQ(arrived.front().tiles.front().tile, 2) << "the tile nearest the focus first";
    }
    const StreamCounts counts = stream.counts();
    EXPECT_EQ(counts.arrived, 9);
    EXPECT_EQ(counts.failed, 0);
    EXPECT_EQ(std::vector<float>(stream.map().metres().begin(), stream.map().metres().end()),
              std::vector<float>(local.metres().begin(), local.metres().end()));
    EXPECT_EQ(stream.map().minHeight(), local.minHeight());
    EXPECT_EQ(stream.map().maxHeight(), local.maxHeight());
    ASSERT_NE(streamed.bounds(), nullptr);
    expectSameTables(*streamed.bounds(), full);
}
