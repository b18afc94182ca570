// Heightmaps from a server: each test starts tests/support/http_server.py on 127.0.0.1 over its
// own scratch folder, runs the tessera command against it and stops it. A COG read by URL must
// give the local file's frame byte for byte; every fault must exit 2 naming the URL, within the
// stated timeout.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gdal_priv.h>
#include <gdal_utils.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/raster/SourceAccess.h"
#include "tests/support/Scratch.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The block cache's entries in the test's cache folder.
int cacheEntries() {
    const fs::path folder = tessera::test::scratchDir() / "cache";
    int n = 0;
    if (fs::exists(folder))
        for (const auto& e : fs::recursive_directory_iterator(folder)) n += e.path().extension() == ".blk";
    return n;
}

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// Smooth hills of `side`² Float32 samples, written as a COG of 256² DEFLATE blocks with overviews
// (GDAL's COG driver), `phase` shifting them so that two maps differ everywhere.
void writeCog(const fs::path& out, int side, float phase) {
    tessera::raster::registerGdal();
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDatasetUniquePtr ds(mem->Create("", side, side, 1, GDT_Float32, nullptr));
    std::vector<float> h(std::size_t(side) * side);
    for (int z = 0; z < side; ++z)
        for (int x = 0; x < side; ++x)
            h[std::size_t(z) * side + x] = 40.0f * std::sin(0.021f * x + phase) * std::cos(0.017f * z) + 0.03f * x;
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, side, side, h.data(), side, side, GDT_Float32, 0, 0, nullptr), CE_None);
    const char* args[] = {"-of", "COG", "-co", "BLOCKSIZE=256", "-co", "COMPRESS=DEFLATE", nullptr};
    GDALTranslateOptions* options = GDALTranslateOptionsNew(const_cast<char**>(args), nullptr);
    GDALDatasetH cog = GDALTranslate(out.c_str(), GDALDataset::ToHandle(ds.get()), options, nullptr);
    GDALTranslateOptionsFree(options);
    ASSERT_NE(cog, nullptr);
    GDALClose(cog);
}

// Terrarium RGB (h = R*256 + G + B/256 - 32768) of `h` at `side`² from (x0, z0), as a PNG.
void writeTerrarium(const fs::path& out, const std::vector<float>& h, int mapSide, int x0, int z0, int side) {
    GDALDatasetUniquePtr ds(GetGDALDriverManager()->GetDriverByName("MEM")->Create("", side, side, 3, GDT_Byte, nullptr));
    std::vector<std::uint8_t> rgb(std::size_t(side) * side * 3);
    for (int z = 0; z < side; ++z)
        for (int x = 0; x < side; ++x) {
            const double v = h[std::size_t(z0 + z) * mapSide + x0 + x] + 32768.0;
            const int whole = static_cast<int>(std::floor(v));
            std::uint8_t* p = &rgb[(std::size_t(z) * side + x) * 3];
            p[0] = static_cast<std::uint8_t>(whole / 256);
            p[1] = static_cast<std::uint8_t>(whole % 256);
            p[2] = static_cast<std::uint8_t>(std::floor((v - whole) * 256.0));
        }
    int bands[3] = {1, 2, 3};
    ASSERT_EQ(ds->RasterIO(GF_Write, 0, 0, side, side, rgb.data(), side, side, GDT_Byte, 3, bands, 3, 3 * side, 1, nullptr), CE_None);
    fs::create_directories(out.parent_path());
    GDALClose(GetGDALDriverManager()->GetDriverByName("PNG")->CreateCopy(out.c_str(), ds.get(), FALSE, nullptr, nullptr, nullptr));
}

// The hills as XYZ tiles of 256² at zoom 2 (4 x 4 of them, row 0 north), a GDAL_WMS description
// of them on `url`, and the whole map as one local Terrarium PNG: the same samples either way.
void writeTiles(const fs::path& root, const fs::path& whole, const std::string& url) {
    constexpr int kSide = 1024;
    std::vector<float> h(std::size_t(kSide) * kSide);
    for (int z = 0; z < kSide; ++z)
        for (int x = 0; x < kSide; ++x) h[std::size_t(z) * kSide + x] = 40.0f * std::sin(0.021f * x) * std::cos(0.017f * z) + 0.03f * x;
    for (int ty = 0; ty < 4; ++ty)
        for (int tx = 0; tx < 4; ++tx)
            writeTerrarium(root / "tiles" / "2" / std::to_string(tx) / (std::to_string(ty) + ".png"), h, kSide, tx * 256, ty * 256, 256);
    writeTerrarium(whole, h, kSide, 0, 0, kSide);
    std::ofstream(root / "tiles.xml") << "<GDAL_WMS><Service name=\"TMS\"><ServerUrl>" << url
                                      << "tiles/${z}/${x}/${y}.png</ServerUrl></Service><DataWindow><UpperLeftX>0</UpperLeftX>"
                                         "<UpperLeftY>1024</UpperLeftY><LowerRightX>1024</LowerRightX><LowerRightY>0</LowerRightY>"
                                         "<TileLevel>2</TileLevel><TileCountX>1</TileCountX><TileCountY>1</TileCountY>"
                                         "<YOrigin>top</YOrigin></DataWindow><BlockSizeX>256</BlockSizeX><BlockSizeY>256</BlockSizeY>"
                                         "<BandsCount>3</BandsCount></GDAL_WMS>";
}

struct Command {
    int status = -1;
    std::string output;
    double seconds = 0.0;
};

// The command in the test's scratch folder's own cache (--cache), never the user's; `wrapper`
// runs it (xvfb-run for fly).
Command tessera(const std::string& args, const std::string& wrapper = "") {
    const auto start = Clock::now();
    const std::string cache = (tessera::test::scratchDir() / "cache").string();
    FILE* pipe = popen((wrapper + TESSERA_BINARY " " + args + " --cache " + cache + " 2>&1").c_str(), "r");
    Command run;
    if (!pipe) return run;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
    const int status = pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return run;
}

// The server over `root`, with its options; stopped when the object goes.
class Server {
public:
    Server(const fs::path& root, const std::vector<std::string>& options) : mLog(root / "requests.log") {
        const fs::path portFile = root / "port";
        std::vector<std::string> argv{"python3", TESSERA_HTTP_SERVER, "--root", root.string(), "--port-file",
                                      portFile.string(), "--log", mLog.string(), "--lifetime", "240"};
        argv.insert(argv.end(), options.begin(), options.end());
        mPid = fork();
        if (mPid == 0) {
            std::vector<char*> c;
            for (auto& a : argv) c.push_back(a.data());
            c.push_back(nullptr);
            execvp(c[0], c.data());
            _exit(127);
        }
        for (int i = 0; i < 200 && !fs::exists(portFile); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        mPort = readAll(portFile);
    }
    ~Server() { stop(); }
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    void stop() {
        if (mPid <= 0) return;
        kill(mPid, SIGTERM);
        waitpid(mPid, nullptr, 0);
        mPid = -1;
    }
    bool up() const { return !mPort.empty(); }
    std::string url(const std::string& path) const { return "http://127.0.0.1:" + mPort + "/" + path; }
    /// The requests the server has logged, one line each.
    int requests() const {
        const std::string log = readAll(mLog);
        return static_cast<int>(std::count(log.begin(), log.end(), '\n'));
    }

private:
    fs::path mLog;
    pid_t mPid = -1;
    std::string mPort;
};

const std::string kFrame = " --size 160x120 --msaa 0 --texel-size 30 ";
// For the cases about bytes and the cache, whose frames need not be error-bounded: distance LOD
// builds no error tables, which under ASan took most of each render (about 40 s a run).
const std::string kFrameWithoutTables = kFrame + "--policy distance ";

class NetworkTest : public ::testing::Test {
protected:
    void SetUp() override {
        mRoot = tessera::test::scratchDir() / "served";
        fs::create_directories(mRoot);
        writeCog(mRoot / "hills.tif", 1025, 0.0f);
    }
    fs::path out(const std::string& name) const { return tessera::test::scratchDir() / name; }
    fs::path mRoot;
};

TEST_F(NetworkTest, ACogByUrlGivesTheLocalFilesFrameByteForByte) {
    Server server(mRoot, {});
    ASSERT_TRUE(server.up());
    const Command local = tessera("render --heightmap " + (mRoot / "hills.tif").string() + kFrame + "--out " + out("local.png").string());
    ASSERT_EQ(local.status, 0) << local.output;
    const Command remote = tessera("render --allow-network --heightmap " + server.url("hills.tif") + kFrame + "--out " +
                               out("remote.png").string() + " --stats " + out("remote.json").string());
    ASSERT_EQ(remote.status, 0) << remote.output;
    EXPECT_EQ(readAll(out("local.png")), readAll(out("remote.png"))) << "the frames differ";
    const auto stats = nlohmann::json::parse(readAll(out("remote.json")));
    EXPECT_EQ(stats["primitives_generated"], stats["primitives_predicted"]);
    const auto& network = stats["heightmap"]["network"];
    ASSERT_TRUE(network.is_object()) << stats["heightmap"].dump();
    // GDAL's own count of its requests, which the server's log must match exactly.
    EXPECT_EQ(network["requests"].get<int>(), server.requests());
    EXPECT_GT(network["bytes_fetched"].get<std::int64_t>(), 100000);  // a 1025² DEFLATE float map
    EXPECT_GT(network["wait_ms"].get<double>(), 0.0);
    EXPECT_EQ(network["cache"]["hits"], 0);
    EXPECT_EQ(network["cache"]["misses"], cacheEntries());
}

// A second run reads its rows from the block cache: the server answers only the revalidation and
// the header, and the frame is the same. An entry altered on disk is found, deleted and fetched
// again, and the frame is still the same.
TEST_F(NetworkTest, ASecondRunReadsTheCacheAndAnAlteredEntryIsFetchedAgain) {
    Server server(mRoot, {});
    ASSERT_TRUE(server.up());
    const std::string remote = "render --allow-network --heightmap " + server.url("hills.tif") + kFrameWithoutTables;
    const auto run = [&](const std::string& name) {
        const Command c = tessera(remote + "--out " + out(name + ".png").string() + " --stats " + out(name + ".json").string());
        EXPECT_EQ(c.status, 0) << c.output;
        return nlohmann::json::parse(readAll(out(name + ".json")))["heightmap"]["network"];
    };
    const auto first = run("first");
    const int fetched = first["cache"]["misses"].get<int>();
    ASSERT_GT(fetched, 0);
    ASSERT_EQ(cacheEntries(), fetched);
    const int before = server.requests();
    const auto second = run("second");
    EXPECT_EQ(second["cache"]["hits"], fetched);
    EXPECT_EQ(second["cache"]["misses"], 0);
    EXPECT_EQ(second["requests"].get<int>(), server.requests() - before);
    // The probe, the revalidation and the COG's header: a few kilobytes, not the map's rows.
    EXPECT_LT(second["bytes_fetched"].get<std::int64_t>() * 20, first["bytes_fetched"].get<std::int64_t>()) << second.dump();
    EXPECT_EQ(readAll(out("first.png")), readAll(out("second.png")));
    for (const auto& e : fs::recursive_directory_iterator(tessera::test::scratchDir() / "cache"))
        if (e.path().extension() == ".blk") {
            std::fstream f(e.path(), std::ios::binary | std::ios::in | std::ios::out);
            f.seekp(static_cast<std::streamoff>(fs::file_size(e.path()) / 2));
            f.put('\x7f');
            break;
        }
    const auto third = run("third");
    EXPECT_EQ(third["cache"]["discarded"], 1);
    EXPECT_EQ(third["cache"]["misses"], 1);
    EXPECT_EQ(readAll(out("first.png")), readAll(out("third.png")));
}

TEST_F(NetworkTest, WithoutAllowNetworkNothingIsRequested) {
    Server server(mRoot, {});
    ASSERT_TRUE(server.up());
    for (const std::string& name : {server.url("hills.tif"), "/vsicurl/" + server.url("hills.tif")}) {
        const Command run = tessera("render --heightmap " + name + kFrame + "--out " + out("x.png").string());
        EXPECT_EQ(run.status, 2) << run.output;
        EXPECT_NE(run.output.find("[AccessRefused]: heightmap '" + name + "'"), std::string::npos) << run.output;
    }
    EXPECT_EQ(server.requests(), 0);
}

TEST_F(NetworkTest, A404NamesTheUrl) {
    Server server(mRoot, {"--fault", "/hills.tif=404"});
    const Command run = tessera("render --allow-network --heightmap " + server.url("hills.tif") + kFrame + "--out " + out("x.png").string());
    EXPECT_EQ(run.status, 2) << run.output;
    EXPECT_NE(run.output.find("[SourceUnreachable]: heightmap '" + server.url("hills.tif") + "': cannot be reached: HTTP error code : 404"),
              std::string::npos)
        << run.output;
}

TEST_F(NetworkTest, CorruptBytesAreRefusedAsCorrupt) {
    Server server(mRoot, {"--fault", "/hills.tif=corrupt"});
    const Command run = tessera("render --allow-network --heightmap " + server.url("hills.tif") + kFrame + "--out " + out("x.png").string());
    EXPECT_EQ(run.status, 2) << run.output;
    EXPECT_NE(run.output.find("[FileCorrupt]: heightmap '" + server.url("hills.tif") + "': not a readable image"), std::string::npos)
        << run.output;
    EXPECT_EQ(cacheEntries(), 0);
}

// A server that accepts and never answers: one request's timeout (1 s here), then exit 2. The
// limit allows the process's start and GL context (under 2 s on this VM) and the probe's one
// timeout; without the timeout the command would wait for the server's 240 s lifetime.
TEST_F(NetworkTest, AStalledServerTimesOut) {
    Server server(mRoot, {"--fault", "/=stall"});
    const Command run = tessera("render --allow-network --network-timeout 1 --heightmap " + server.url("hills.tif") + kFrame +
                            "--out " + out("x.png").string());
    EXPECT_EQ(run.status, 2) << run.output;
    EXPECT_NE(run.output.find("[SourceUnreachable]: heightmap '" + server.url("hills.tif") + "'"), std::string::npos) << run.output;
    EXPECT_LT(run.seconds, 10.0) << run.output;
}

// The server answers the probe and the header, then goes away: the rows it held back name the URL.
TEST_F(NetworkTest, AServerGoingAwayMidReadNamesTheUrl) {
    Server server(mRoot, {"--quit-after", "2"});
    const Command run = tessera("render --allow-network --network-timeout 2 --heightmap " + server.url("hills.tif") + kFrame +
                            "--out " + out("x.png").string());
    EXPECT_EQ(run.status, 2) << run.output;
    EXPECT_NE(run.output.find("[SourceUnreachable]: heightmap '" + server.url("hills.tif") + "'"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(out("x.png")));
    EXPECT_EQ(cacheEntries(), 0);  // the one band of rows was never read whole
}

// Between two runs the served map changes: the second run draws the new map, as its local file does.
TEST_F(NetworkTest, ASourceThatChangesBetweenRunsIsReadAnew) {
    Server server(mRoot, {});
    const std::string remote = "render --allow-network --heightmap " + server.url("hills.tif") + kFrameWithoutTables + "--out ";
    ASSERT_EQ(tessera(remote + out("before.png").string()).status, 0);
    writeCog(mRoot / "hills.tif", 1025, 1.5f);
    ASSERT_EQ(tessera(remote + out("after.png").string()).status, 0);
    ASSERT_EQ(tessera("render --heightmap " + (mRoot / "hills.tif").string() + kFrameWithoutTables + "--out " + out("local.png").string()).status, 0);
    EXPECT_NE(readAll(out("before.png")), readAll(out("after.png")));
    EXPECT_EQ(readAll(out("after.png")), readAll(out("local.png")));
}

// XYZ tiles through a GDAL_WMS service description give the frame of the same Terrarium samples
// in one local file, byte for byte (the encoding's 1/256 m steps are in both).
TEST_F(NetworkTest, XyzTilesThroughAServiceDescriptionGiveTheLocalFilesFrame) {
    Server server(mRoot, {});
    ASSERT_TRUE(server.up());
    writeTiles(mRoot, out("whole.png"), server.url(""));
    const std::string terrarium = " --encoding terrarium" + kFrame;
    const Command local = tessera("render --heightmap " + out("whole.png").string() + terrarium + "--out " + out("local.png").string());
    ASSERT_EQ(local.status, 0) << local.output;
    const Command tiles = tessera("render --allow-network --heightmap " + (mRoot / "tiles.xml").string() + terrarium + "--out " +
                                  out("tiles.png").string());
    ASSERT_EQ(tiles.status, 0) << tiles.output;
    EXPECT_EQ(readAll(out("local.png")), readAll(out("tiles.png"))) << "the frames differ";
    EXPECT_EQ(server.requests(), 16);  // each tile once
    // Again, within the cache's age: every row from the cache, no tile fetched.
    const Command again = tessera("render --allow-network --heightmap " + (mRoot / "tiles.xml").string() + terrarium + "--out " +
                                  out("again.png").string() + " --stats " + out("again.json").string());
    ASSERT_EQ(again.status, 0) << again.output;
    EXPECT_EQ(server.requests(), 16);
    EXPECT_EQ(readAll(out("local.png")), readAll(out("again.png")));
    const auto network = nlohmann::json::parse(readAll(out("again.json")))["heightmap"]["network"];
    // GDAL's WMS driver fetches outside its network statistics: not counted, rather than 0.
    EXPECT_TRUE(network["requests"].is_null() && network["bytes_fetched"].is_null()) << network.dump();
    const auto& cache = network["cache"];
    EXPECT_EQ(cache["misses"], 0);
    EXPECT_GT(cache["hits"].get<int>(), 0);
    // With an age of 0 h the tiles are fetched again: nothing says they did not change.
    const Command expired = tessera("render --allow-network --cache-max-age 0 --heightmap " + (mRoot / "tiles.xml").string() +
                                    terrarium + "--out " + out("expired.png").string());
    ASSERT_EQ(expired.status, 0) << expired.output;
    EXPECT_EQ(server.requests(), 32);
}

// Imagery by URL drapes as the same file does locally, and a second run takes it from the block
// cache: the server answers the probe, the revalidation and the header, not the pixels again.
TEST_F(NetworkTest, ImageryByUrlIsTheLocalFilesAndIsCached) {
    Server server(mRoot, {});
    ASSERT_TRUE(server.up());
    {
        constexpr int n = 300;
        GDALDatasetUniquePtr ds(GetGDALDriverManager()->GetDriverByName("GTiff")->Create((mRoot / "photo.tif").c_str(), n, n, 3, GDT_Byte, nullptr));
        std::vector<std::uint8_t> rgb(std::size_t(n) * n * 3);
        for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>((i / 3 % n) * 255 / n * (i % 3 != 1) + (i / 3 / n) * (i % 3 == 1));
        int bands[3] = {1, 2, 3};
        ASSERT_EQ(ds->RasterIO(GF_Write, 0, 0, n, n, rgb.data(), n, n, GDT_Byte, 3, bands, 3, 3 * n, 1, nullptr), CE_None);
    }
    const std::string map = " --heightmap " + (mRoot / "hills.tif").string() + kFrameWithoutTables;
    const Command local = tessera("render --imagery " + (mRoot / "photo.tif").string() + map + "--out " + out("local.png").string());
    ASSERT_EQ(local.status, 0) << local.output;
    const std::string remote = "render --allow-network --imagery " + server.url("photo.tif") + map + "--out ";
    const Command first = tessera(remote + out("first.png").string());
    ASSERT_EQ(first.status, 0) << first.output;
    EXPECT_NE(first.output.find("fetched into the block cache"), std::string::npos) << first.output;
    const int before = server.requests();
    const Command second = tessera(remote + out("second.png").string());
    ASSERT_EQ(second.status, 0) << second.output;
    EXPECT_NE(second.output.find("from the block cache"), std::string::npos) << second.output;
    EXPECT_LE(server.requests() - before, 4);
    EXPECT_EQ(readAll(out("local.png")), readAll(out("first.png")));
    EXPECT_EQ(readAll(out("local.png")), readAll(out("second.png")));
    ASSERT_EQ(tessera("render" + map + "--out " + out("plain.png").string()).status, 0);
    EXPECT_NE(readAll(out("local.png")), readAll(out("plain.png")));  // the imagery was drawn
}

// With the network off (the default policy, in this process), GDAL's /vsicurl/ itself refuses a
// live server's file: nothing is requested.
TEST_F(NetworkTest, GdalItselfMakesNoRequestWhenTheNetworkIsOff) {
    Server server(mRoot, {});
    ASSERT_TRUE(server.up());
    tessera::raster::registerGdal();
    const std::string name = "/vsicurl/" + server.url("hills.tif");
    VSIStatBufL stat;
    CPLPushErrorHandler(CPLQuietErrorHandler);
    EXPECT_NE(VSIStatL(name.c_str(), &stat), 0);
    GDALDatasetUniquePtr ds(GDALDataset::Open(name.c_str(), GDAL_OF_RASTER));
    CPLPopErrorHandler();
    EXPECT_EQ(ds, nullptr);
    EXPECT_EQ(server.requests(), 0);
}

// A VRT on the server may read its own folder there, not another server or this machine's files.
TEST_F(NetworkTest, AServedVrtReadsOnlyItsOwnFolder) {
    Server server(mRoot, {});
    const auto vrt = [&](const std::string& name, const std::string& source, const char* relative) {
        std::ofstream(mRoot / name) << "<VRTDataset rasterXSize=\"1025\" rasterYSize=\"1025\"><VRTRasterBand dataType=\"Float32\" "
                                       "band=\"1\"><SimpleSource><SourceFilename relativeToVRT=\""
                                    << relative << "\">" << source << "</SourceFilename><SourceBand>1</SourceBand>"
                                    << "</SimpleSource></VRTRasterBand></VRTDataset>";
    };
    vrt("inside.vrt", "hills.tif", "1");
    vrt("local.vrt", "/etc/hostname", "0");
    const std::string frame = kFrame + "--out " + out("x.png").string();
    const Command inside = tessera("render --allow-network --heightmap " + server.url("inside.vrt") + frame);
    EXPECT_EQ(inside.status, 0) << inside.output;
    const Command local = tessera("render --allow-network --heightmap " + server.url("local.vrt") + frame);
    EXPECT_EQ(local.status, 2) << local.output;
    EXPECT_NE(local.output.find("VRT refused: source '/etc/hostname' lies outside the VRT's folder"), std::string::npos) << local.output;
}

}  // namespace

namespace {

// The frame's pixels right of fly's HUD (which prints times and the stream's counts), through GDAL.
std::vector<std::uint8_t> rightOfHud(const fs::path& png) {
    GDALDatasetUniquePtr ds(GDALDataset::Open(png.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!ds) return {};
    const int w = ds->GetRasterXSize(), h = ds->GetRasterYSize(), x0 = 370;  // the HUD is 362 px wide
    std::vector<std::uint8_t> rgb(std::size_t(w - x0) * h * 3);
    int bands[3] = {1, 2, 3};
    if (ds->RasterIO(GF_Read, x0, 0, w - x0, h, rgb.data(), w - x0, h, GDT_Byte, 3, bands, 3, 3 * (w - x0), 1, nullptr) != CE_None) return {};
    return rgb;
}

// `tessera fly` under Xvfb at 640x360 without samples, at fixed steps (frame k is the same view in
// every run).
Command fly(const std::string& args) {
    return tessera("fly --texel-size 30 --size 640x360 --msaa 0 " + args, "xvfb-run -a -s '-screen 0 640x360x24' ");
}

}  // namespace

// fly over a COG by URL streams it by view, the server taking 300 ms over each answer: the first
// frames draw its overview while tiles arrive frame after frame (none waited for them), every
// frame draws the triangles the CPU twin predicts from the tables it holds, and once every tile is
// in and measured (settled), frames are the local file's along the same path: the same triangles,
// the same pixels. --until-streamed holds the path's end until then, however slow the build.
TEST_F(NetworkTest, FlyStreamsAMapByViewUntilItsFramesAreTheLocalFiles) {
    const std::string local = (mRoot / "hills.tif").string();
    const Command recorded = fly("--heightmap " + local + " --frames 20 --fixed-step 0.1 --record " + out("path.txt").string());
    ASSERT_EQ(recorded.status, 0) << recorded.output;
    Server server(mRoot, {"--delay-ms", "300"});
    ASSERT_TRUE(server.up());
    // 2 s of path in 60 frames, so the tiles (and their tables) arrive mid-flight or at the path's
    // end, which --until-streamed holds. Few frames and 24-texel patches: under ASan a frame of fly
    // takes about 1 s and the tables a third of their work in 12.
    constexpr int kFrames = 60;
    const std::string flight = " --patch-texels 24 --fixed-step 0.035 --frames " + std::to_string(kFrames) + " --play " + out("path.txt").string();
    const Command streamed = fly("--allow-network --until-streamed --heightmap " + server.url("hills.tif") + flight + " --stats " + out("streamed.json").string() +
                                 " --screenshot " + out("streamed.png").string());
    ASSERT_EQ(streamed.status, 0) << streamed.output;
    EXPECT_NE(streamed.output.find("streamed by view in 9 tiles"), std::string::npos) << streamed.output;
    const Command whole = fly("--heightmap " + local + flight + " --stats " + out("local.json").string() + " --screenshot " + out("local.png").string());
    ASSERT_EQ(whole.status, 0) << whole.output;
    const auto s = nlohmann::json::parse(readAll(out("streamed.json"))), l = nlohmann::json::parse(readAll(out("local.json")));
    ASSERT_GE(s["frames"].size(), std::size_t(kFrames));
    ASSERT_EQ(l["frames"].size(), std::size_t(kFrames));
    EXPECT_LT(s["frames"][0]["stream"]["arrived"].get<int>(), 9) << "the first frame did not wait for the map";
    int settled = -1, last = 0;
    std::vector<int> tiles;  // as the frames applied them: each once, with its fetch and table times
    double fetchMs = 0.0, tablesMs = 0.0;
    for (std::size_t i = 0; i < s["frames"].size(); ++i) {
        const auto& f = s["frames"][i];
        EXPECT_EQ(f["triangles"], f["predicted"]) << "frame " << i;
        for (const auto& a : f["stream"]["applied"]) {
            ASSERT_EQ(a["tiles"].size(), a["fetch_ms"].size()) << a.dump();
            for (const auto& t : a["tiles"]) tiles.push_back(t.get<int>());
            for (const auto& ms : a["fetch_ms"]) fetchMs += ms.get<double>();
            tablesMs += a["tables_ms"].get<double>();
        }
        const int arrived = f["stream"]["arrived"].get<int>();
        EXPECT_GE(arrived, last) << "frame " << i;
        last = arrived;
        if (f["stream"]["settled"].get<bool>() && settled < 0) settled = int(i);
        // Past the local flight's frames both hold the path's end.
        const auto& local = l["frames"][std::min(i, std::size_t(kFrames) - 1)];
        if (settled >= 0) {
            EXPECT_EQ(f["triangles"], local["triangles"]) << "frame " << i << ", settled since " << settled;
        }
    }
    ASSERT_GE(settled, 1) << "the tiles arrived while frames were drawn";
    EXPECT_EQ(last, 9);
    std::sort(tiles.begin(), tiles.end());
    EXPECT_EQ(tiles, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
    // The frames' times add up to the flight's (the same sums; 1e-6 ms for the decimal round trip).
    EXPECT_NEAR(fetchMs, s["stream"]["fetch_ms"].get<double>(), 1e-6);
    EXPECT_NEAR(tablesMs, s["stream"]["tables_ms"].get<double>(), 1e-6);
    EXPECT_GT(fetchMs, 300.0) << "no tile waited for the server's 300 ms";
    EXPECT_EQ(s["stream"]["failed"], 0);
    EXPECT_TRUE(s["stream"]["settled"].get<bool>());
    const std::vector<std::uint8_t> a = rightOfHud(out("streamed.png")), b = rightOfHud(out("local.png"));
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << "the last frames differ right of the HUD";
}

// A server that goes away mid-flight: the tiles it no longer answers keep the overview, with a
// warning naming the URL, and the flight goes on to its end.
TEST_F(NetworkTest, AServerGoingAwayMidFlightLeavesTheOverviewAndTheFlightGoesOn) {
    Server server(mRoot, {"--quit-after", "8"});
    ASSERT_TRUE(server.up());
    // Distance LOD: no error tables to measure over the tiles that do arrive (the case is the fault's).
    const Command run = fly("--allow-network --until-streamed --network-timeout 5 --policy distance --heightmap " + server.url("hills.tif") +
                            " --frames 100 --fixed-step 0.02 --stats " +
                            out("gone.json").string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("warning: tile"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(server.url("hills.tif")), std::string::npos) << run.output;
    const auto stats = nlohmann::json::parse(readAll(out("gone.json")));
    EXPECT_GT(stats["stream"]["failed"].get<int>(), 0);
    EXPECT_EQ(stats["stream"]["arrived"].get<int>() + stats["stream"]["failed"].get<int>(), 9);
    // The overview's one entry and a tile's each, a failed tile's none.
    EXPECT_EQ(cacheEntries(), 1 + stats["stream"]["arrived"].get<int>()) << "a failed tile leaves nothing in the cache";
}
