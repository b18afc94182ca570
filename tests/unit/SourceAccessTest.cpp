// What a heightmap name reaches, and GDAL's own configuration for the default policy (network
// off, nothing outside a map's folder): each test is its own process (gtest_discover_tests),
// configured once.
#include <filesystem>
#include <fstream>

#include <cpl_http.h>
#include <gdal_priv.h>
#include <gtest/gtest.h>

#include "engine/raster/SourceAccess.h"
#include "engine/raster/VrtSources.h"
#include "tests/support/Scratch.h"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

const std::string kBad = TESSERA_BAD_INPUT;

TEST(SourceAccessTest, NamesThatReachTheNetwork) {
    EXPECT_TRUE(raster::reachesNetwork("http://a/b.tif"));
    EXPECT_TRUE(raster::reachesNetwork("HTTPS://a/b.tif"));
    EXPECT_TRUE(raster::reachesNetwork("/vsizip//vsicurl/http://a/b.zip/c.tif"));
    EXPECT_TRUE(raster::reachesNetwork("/vsis3/bucket/key.tif"));
    EXPECT_FALSE(raster::reachesNetwork("/data/maps/b.tif"));
    EXPECT_FALSE(raster::reachesNetwork("/vsizip/maps.zip/b.tif"));
}

TEST(SourceAccessTest, ConnectionNamesAreNotPaths) {
    EXPECT_TRUE(raster::isConnectionName("WMS:http://a/wms"));
    EXPECT_TRUE(raster::isConnectionName("/vsizip/a.zip/b.tif"));
    EXPECT_TRUE(raster::isConnectionName("https://a/b.tif"));
    EXPECT_FALSE(raster::isConnectionName("maps/b.tif"));
    EXPECT_FALSE(raster::isConnectionName("/data/b:1.tif"));  // a colon after a slash is a file's
    EXPECT_FALSE(raster::isConnectionName("a:b.tif"));  // one letter before the colon: no driver
}

TEST(SourceAccessTest, APathLiesWithinItsFolderOnlyOnceLinksAndDotsAreResolved) {
    const fs::path dir = test::scratchDir();
    fs::create_directories(dir / "maps" / "sub");
    std::ofstream(dir / "maps" / "sub" / "a.tif") << "x";
    std::ofstream(dir / "outside.tif") << "x";
    fs::create_symlink(dir / "outside.tif", dir / "maps" / "link.tif");
    EXPECT_TRUE(raster::liesWithin(dir / "maps" / "sub" / "a.tif", dir / "maps"));
    EXPECT_FALSE(raster::liesWithin(dir / "maps" / ".." / "outside.tif", dir / "maps"));
    EXPECT_FALSE(raster::liesWithin(dir / "maps" / "link.tif", dir / "maps"));  // a link out of the folder
    EXPECT_FALSE(raster::liesWithin(dir / "maps", dir / "maps"));  // the folder is not inside itself
    EXPECT_FALSE(raster::liesWithin(dir / "mapsx" / "a.tif", dir / "maps"));  // a longer name is another folder
    EXPECT_TRUE(raster::liesWithin("/vsicurl/http://h/d/a.tif", "/vsicurl/http://h/d"));
    EXPECT_FALSE(raster::liesWithin("/vsicurl/http://h/d/../e/a.tif", "/vsicurl/http://h/d"));
}

TEST(SourceAccessTest, AUrlIsReadByRangeRequestsOnlyWhenTheNetworkIsAllowed) {
    raster::AccessPolicy off, on;
    on.network = true;
    const auto refused = raster::resolveSource("https://example.org/dem.tif", off);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, core::ErrorCode::AccessRefused);
    const auto archive = raster::resolveSource("/vsizip/" + kBad + "/none.zip/a.tif", off);
    ASSERT_TRUE(archive) << archive.error().message;  // an archive of a local file is local
    EXPECT_FALSE(archive.value().network);
    // A policy that allows the network passes Tessera's check, but GDAL, configured here with the
    // default policy, still fetches nothing: the probe finds the URL unreachable, and says why.
    const auto unreachable = raster::resolveSource("http://127.0.0.1:1/dem.tif", on);
    ASSERT_FALSE(unreachable);
    EXPECT_EQ(unreachable.error().code, core::ErrorCode::SourceUnreachable);
    EXPECT_NE(unreachable.error().message.find("network access is off"), std::string::npos)
        << unreachable.error().message;
}

TEST(SourceAccessTest, AServiceDescriptionAndAVrtAreKnownByTheirFirstBytes) {
    EXPECT_EQ(raster::describedBy(kBad + "/tiles.xml"), raster::Description::Service);
    EXPECT_EQ(raster::describedBy(kBad + "/raw_band.vrt"), raster::Description::Vrt);
    EXPECT_EQ(raster::describedBy(kBad + "/voids.tif"), raster::Description::None);
}

// GDAL's configuration holds on its own, whatever Tessera's name checks miss: the network drivers
// are not registered, GDAL's HTTP client refuses, and the policy is set once. (GDAL 3.6 has no
// gate on raw VRT bands: there the VRT walk is the one check, which the bad-input corpus runs.)
TEST(SourceAccessTest, GdalItselfRefusesWhatTheDefaultPolicyRefuses) {
    raster::registerGdal();
    EXPECT_FALSE(raster::configureAccess(raster::AccessPolicy{true, true, 1.0, {}}));
    EXPECT_FALSE(raster::accessPolicy().network);
    EXPECT_EQ(GetGDALDriverManager()->GetDriverByName("WMS"), nullptr);
    EXPECT_EQ(GetGDALDriverManager()->GetDriverByName("HTTP"), nullptr);
    EXPECT_NE(GetGDALDriverManager()->GetDriverByName("GTiff"), nullptr);
    CPLHTTPResult* fetched = CPLHTTPFetch("http://127.0.0.1:1/dem.tif", nullptr);
    ASSERT_NE(fetched, nullptr);
    EXPECT_STREQ(fetched->pszErrBuf, "network access is off: 'http://127.0.0.1:1/dem.tif' was not fetched");
    CPLHTTPDestroyResult(fetched);
}

}  // namespace
