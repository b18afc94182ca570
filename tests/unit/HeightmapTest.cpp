// Heightmap loading: every supported format, and a clear refusal of every kind of bad file.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "engine/terrain/Heightmap.h"
#include "tests/support/Scratch.h"

using tessera::core::ErrorCode;
using tessera::terrain::Heightmap;
using tessera::terrain::HeightmapOptions;
using tessera::terrain::squareTexels;
namespace fs = std::filesystem;

namespace {

class HeightmapTest : public ::testing::Test {
protected:
    void SetUp() override { mDir = tessera::test::scratchDir(); }

    template <class T>
    fs::path write(const std::string& name, int w, int h, int channels, OIIO::TypeDesc type, const std::vector<T>& data) {
        const fs::path p = mDir / name;
        auto out = OIIO::ImageOutput::create(p.string());
        EXPECT_TRUE(out);
        OIIO::ImageSpec spec(w, h, channels, type);
        spec.attribute("oiio:UnassociatedAlpha", 1);  // the samples as given, alpha straight
        EXPECT_TRUE(out->open(p.string(), spec));
        EXPECT_TRUE(out->write_image(type, data.data()));
        EXPECT_TRUE(out->close());
        return p;
    }
    fs::path writeBytes(const std::string& name, const std::string& bytes) {
        const fs::path p = mDir / name;
        std::ofstream(p, std::ios::binary) << bytes;
        return p;
    }
    static std::string readBytes(const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), {}};
    }

    fs::path mDir;
};

void expectError(const tessera::core::Result<Heightmap>& r, ErrorCode code, const std::string& file,
                 const std::string& mentions) {
    ASSERT_FALSE(r) << "expected " << mentions;
    EXPECT_EQ(r.error().code, code) << r.error().message;
    EXPECT_NE(r.error().message.find(file), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(mentions), std::string::npos) << r.error().message;
}

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char c : bytes) {
        crc ^= c;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

void putBigEndian(std::string& s, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
}

}  // namespace

TEST_F(HeightmapTest, Png16UsesStoredValuesTimesScalePlusOffset) {
    const std::vector<std::uint16_t> v{0, 1000, 43798, 65535};
    const auto map = Heightmap::load(write("a.png", 2, 2, 1, OIIO::TypeDesc::UINT16, v), squareTexels(0.1, 5.0, 160.0, 4096));
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_FLOAT_EQ(map.value().at(0, 0), 5.0f);
    EXPECT_FLOAT_EQ(map.value().at(1, 0), 105.0f);
    EXPECT_FLOAT_EQ(map.value().at(0, 1), 4384.8f);
    EXPECT_FLOAT_EQ(map.value().maxHeight(), 6558.5f);
    EXPECT_EQ(map.value().spacing(), glm::vec2(160.0f));
}

TEST_F(HeightmapTest, Png8AndTiff16AndFloatTiffAndFloatAndHalfExrLoad) {
    const std::vector<std::uint8_t> u8{0, 10, 20, 255, 1, 2};
    auto a = Heightmap::load(write("a.png", 3, 2, 1, OIIO::TypeDesc::UINT8, u8), {});
    ASSERT_TRUE(a) << a.error().message;
    EXPECT_EQ(a.value().at(0, 1), 255.0f);

    const std::vector<std::uint16_t> u16{7, 65535, 300, 4};
    auto b = Heightmap::load(write("b.tif", 2, 2, 1, OIIO::TypeDesc::UINT16, u16), {});
    ASSERT_TRUE(b) << b.error().message;
    EXPECT_EQ(b.value().at(1, 0), 65535.0f);

    const std::vector<float> f{-12.5f, 8848.86f, 0.0f, 1e-3f};
    auto c = Heightmap::load(write("c.tif", 2, 2, 1, OIIO::TypeDesc::FLOAT, f), {});
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_EQ(c.value().at(1, 0), 8848.86f);
    EXPECT_EQ(c.value().minHeight(), -12.5f);

    auto d = Heightmap::load(write("d.exr", 2, 2, 1, OIIO::TypeDesc::FLOAT, f), {});
    ASSERT_TRUE(d) << d.error().message;
    EXPECT_EQ(d.value().at(0, 0), -12.5f);

    // Half floats, written from float samples that half holds exactly.
    const fs::path half = mDir / "h.exr";
    auto out = OIIO::ImageOutput::create(half.string());
    ASSERT_TRUE(out && out->open(half.string(), OIIO::ImageSpec(2, 2, 1, OIIO::TypeDesc::HALF)));
    const std::vector<float> exact{-12.5f, 2048.0f, 0.25f, 65504.0f};
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, exact.data()) && out->close());
    auto e = Heightmap::load(half, {});
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_TRUE(std::ranges::equal(e.value().metres(), exact));
}

TEST_F(HeightmapTest, TakesGreyOfGreyAndAlphaWithAWarningAndRefusesColour) {
    // Alpha below 255 too: the heights are the grey as stored, not premultiplied by alpha.
    const std::vector<std::uint8_t> greyAlpha{10, 255, 20, 0, 30, 128, 40, 255};
    auto map = Heightmap::load(write("ga.png", 2, 2, 2, OIIO::TypeDesc::UINT8, greyAlpha), {});
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_TRUE(std::ranges::equal(map.value().metres(), std::vector<float>{10.0f, 20.0f, 30.0f, 40.0f}));
    ASSERT_EQ(map.value().warnings().size(), 1u);
    EXPECT_NE(map.value().warnings()[0].find("2 channels"), std::string::npos) << map.value().warnings()[0];

    const std::vector<std::uint8_t> rgb{10, 99, 99, 20, 99, 99, 30, 99, 99, 40, 99, 99};
    auto colour = Heightmap::load(write("rgb.png", 2, 2, 3, OIIO::TypeDesc::UINT8, rgb), {});
    ASSERT_FALSE(colour);
    EXPECT_EQ(colour.error().code, ErrorCode::UnsupportedFormat);
    EXPECT_NE(colour.error().message.find("3 channels"), std::string::npos) << colour.error().message;
}

TEST_F(HeightmapTest, RefusesMissingEmptyAndNonImageFiles) {
    const fs::path missing = mDir / "missing.png";
    expectError(Heightmap::load(missing, {}), ErrorCode::FileUnreadable, missing.string(), "no such file");
    const fs::path empty = writeBytes("empty.png", "");
    expectError(Heightmap::load(empty, {}), ErrorCode::FileCorrupt, empty.string(), "empty");
    const fs::path text = writeBytes("text.png", "this is not a picture\n");
    expectError(Heightmap::load(text, {}), ErrorCode::FileCorrupt, text.string(), "not a readable image");
    expectError(Heightmap::load(mDir, {}), ErrorCode::FileUnreadable, mDir.string(), "directory");
}

TEST_F(HeightmapTest, RefusesTruncatedFiles) {
    std::vector<std::uint16_t> v(64 * 64);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint16_t>(i * 2654435761u >> 16);
    for (const char* name : {"t.png", "t.tif", "t.exr"}) {
        const std::string whole = readBytes(write(name, 64, 64, 1, OIIO::TypeDesc::UINT16, v));
        const fs::path cut = writeBytes(std::string("cut_") + name, whole.substr(0, whole.size() / 2));
        const auto r = Heightmap::load(cut, {});
        ASSERT_FALSE(r) << name;
        EXPECT_EQ(r.error().code, ErrorCode::FileCorrupt) << r.error().message;
        EXPECT_NE(r.error().message.find(cut.string()), std::string::npos) << r.error().message;
    }
}

TEST_F(HeightmapTest, DecodesFromMemoryAsFromTheFile) {
    const std::vector<std::uint16_t> v{0, 1000, 43798, 65535, 7, 9};
    for (const std::string extension : {".png", ".tif", ".exr"}) {
        const fs::path file = write("m" + extension, 3, 2, 1, OIIO::TypeDesc::UINT16, v);
        const auto fromFile = Heightmap::load(file, squareTexels(0.1, 5.0, 160.0, 4096));
        const auto fromMemory = Heightmap::decode(readBytes(file), "in-memory" + extension, squareTexels(0.1, 5.0, 160.0, 4096));
        ASSERT_TRUE(fromFile && fromMemory) << extension << ": " << (fromMemory ? "" : fromMemory.error().message);
        EXPECT_TRUE(std::ranges::equal(fromMemory.value().metres(), fromFile.value().metres())) << extension;
        EXPECT_EQ(fromMemory.value().name(), "in-memory" + extension);
    }
    // A wrong extension only changes which reader is tried first.
    EXPECT_TRUE(Heightmap::decode(readBytes(mDir / "m.png"), "in-memory.exr", {}));
    expectError(Heightmap::decode("", "e.png", {}), ErrorCode::FileCorrupt, "e.png", "file is empty");
    expectError(Heightmap::decode("not a picture", "t.png", {}), ErrorCode::FileCorrupt, "t.png", "not a readable image");
}

// A decoder would allocate what a chunk or attribute declares before finding the file short
// (OpenEXR clears up to 2 GiB for a string attribute): such files are refused first, by name.
// The fuzzer's find: an OpenEXR whose pixel data lies past the end of the bytes. OpenImageIO 2.4's
// own memory reader copied past the end of its buffer here (AddressSanitizer, in the asan preset,
// sees any such read); ours stops at the end, and the file is refused.
TEST_F(HeightmapTest, DecodingFromMemoryReadsNothingPastTheBytes) {
    const std::string bytes = readBytes(TESSERA_FUZZ_SEEDS "/heightmap/regression_exr_read_past_end.exr");
    ASSERT_FALSE(bytes.empty());
    expectError(Heightmap::decode(bytes, "r.exr", {}), ErrorCode::FileCorrupt, "r.exr", "truncated or corrupt pixel data");
}

TEST_F(HeightmapTest, RefusesChunksAndAttributesReachingPastTheEndOfTheFile) {
    const std::vector<std::uint8_t> v{1, 2, 3, 4};
    std::string png = readBytes(write("p.png", 2, 2, 1, OIIO::TypeDesc::UINT8, v));
    const std::size_t idat = png.find("IDAT") - 4;
    putBigEndian(png, idat, 0x7ffffff0u);
    expectError(Heightmap::decode(png, "p.png", {}), ErrorCode::FileCorrupt, "p.png",
                "chunk 'IDAT' declares 2147483632 bytes at offset " + std::to_string(idat + 8) + ", past the end of the file (" +
                    std::to_string(png.size()) + " bytes)");
    // OpenEXR: magic, version 2, then one string attribute declaring 2^31 - 1 bytes.
    std::string exr("\x76\x2f\x31\x01\x02\0\0\0comments\0string\0\xff\xff\xff\x7f" "abc", 31);
    expectError(Heightmap::decode(exr, "e.exr", {}), ErrorCode::FileCorrupt, "e.exr",
                "attribute 'comments' declares 2147483647 bytes at offset 28, past the end of the file (31 bytes)");
    // A declared size is refused before the decoder allocates for it: a dataWindow 100000 wide.
    std::string wide("\x76\x2f\x31\x01\x02\0\0\0dataWindow\0box2i\0\x10\0\0\0", 29);
    for (std::int32_t v : {0, 0, 99999, 1}) wide.append(reinterpret_cast<const char*>(&v), 4);  // little-endian x86
    wide += '\0';
    expectError(Heightmap::decode(wide, "w.exr", squareTexels(1, 0, 1, 16384)), ErrorCode::ImageTooLarge, "w.exr",
                "size 100000x2 exceeds the largest map side, 16384");
    // The same through a file.
    const fs::path file = writeBytes("e.exr", exr);
    expectError(Heightmap::load(file, {}), ErrorCode::FileCorrupt, file.string(), "attribute 'comments' declares");
}

TEST_F(HeightmapTest, RefusesTooSmallSizes) {
    const std::vector<std::uint8_t> one{5};
    expectError(Heightmap::load(write("one.png", 1, 1, 1, OIIO::TypeDesc::UINT8, one), {}), ErrorCode::ImageTooSmall,
                "one.png", "1x1");
    const std::vector<std::uint8_t> row{5, 6, 7};
    expectError(Heightmap::load(write("row.png", 3, 1, 1, OIIO::TypeDesc::UINT8, row), {}), ErrorCode::ImageTooSmall,
                "row.png", "3x1");
}

TEST_F(HeightmapTest, RefusesADeclaredHugeSizeBeforeReadingPixels) {
    // A real 2x2 PNG whose IHDR is rewritten to 100000x100000 with a valid CRC.
    const std::vector<std::uint8_t> v{1, 2, 3, 4};
    std::string png = readBytes(write("small.png", 2, 2, 1, OIIO::TypeDesc::UINT8, v));
    putBigEndian(png, 16, 100000);
    putBigEndian(png, 20, 100000);
    putBigEndian(png, 29, crc32(png.substr(12, 17)));
    const fs::path huge = writeBytes("huge.png", png);
    expectError(Heightmap::load(huge, squareTexels(1, 0, 1, 16384)), ErrorCode::ImageTooLarge, huge.string(),
                "100000x100000 exceeds the largest map side, 16384");
}

TEST_F(HeightmapTest, RefusesSizesAboveTheTextureLimit) {
    const std::vector<std::uint8_t> v(40 * 3, 1);
    expectError(Heightmap::load(write("wide.png", 40, 3, 1, OIIO::TypeDesc::UINT8, v), squareTexels(1, 0, 1, 32)),
                ErrorCode::ImageTooLarge, "wide.png", "exceeds the largest map side, 32");
}

TEST_F(HeightmapTest, RefusesNaNAndInfiniteSamplesSayingHowManyAndWhere) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const std::vector<float> f{1, 2, 3, 4, 5, nan, 7, inf, nan};
    for (const char* name : {"nan.tif", "nan.exr"}) {
        expectError(Heightmap::load(write(name, 3, 3, 1, OIIO::TypeDesc::FLOAT, f), {}), ErrorCode::NonFiniteSample,
                    name, "3 NaN or infinite samples, the first at column 2, row 1");
    }
}

// Past the memory budget the checks run band by band and say the same; OpenEXR, read whole, is
// refused there before any pixel is read.
TEST_F(HeightmapTest, PastTheMemoryBudgetNaNIsRefusedAsInMemoryAndOpenExrIsRefused) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const std::vector<float> f{1, 2, 3, 4, 5, nan, 7, inf, nan};
    HeightmapOptions o;
    o.memoryBudget = 1;
    o.scratchFolder = mDir;
    expectError(Heightmap::load(write("nan.tif", 3, 3, 1, OIIO::TypeDesc::FLOAT, f), o), ErrorCode::NonFiniteSample,
                "nan.tif", "3 NaN or infinite samples, the first at column 2, row 1");
    expectError(Heightmap::load(write("nan.exr", 3, 3, 1, OIIO::TypeDesc::FLOAT, f), o), ErrorCode::UnsupportedFormat,
                "nan.exr", "OpenEXR is read whole, and its 3x3 heights are past the memory budget of 1 bytes");
}

TEST_F(HeightmapTest, ScaleThatOverflowsFloatIsRefusedAsNonFinite) {
    const std::vector<std::uint16_t> v{1, 2, 3, 65535};
    expectError(Heightmap::load(write("big.png", 2, 2, 1, OIIO::TypeDesc::UINT16, v), squareTexels(1e36, 0, 1, 4096)),
                ErrorCode::NonFiniteSample, "big.png", "1 NaN or infinite sample, the first at column 1, row 1");
}

TEST_F(HeightmapTest, RefusesBadTexelSize) {
    const std::vector<std::uint8_t> v{1, 2, 3, 4};
    expectError(Heightmap::load(write("a.png", 2, 2, 1, OIIO::TypeDesc::UINT8, v), squareTexels(1, 0, 0, 4096)),
                ErrorCode::InvalidValue, "a.png", "texel size");
}

TEST(HeightmapSampleTest, BilinearBetweenTexelsExactAtTexels) {
    const auto map = Heightmap::fromSamples(2, 2, {0, 10, 20, 30}, {}, "quad").value();
    EXPECT_EQ(map.sample(0, 0), 0.0f);
    EXPECT_EQ(map.sample(1, 1), 30.0f);
    EXPECT_FLOAT_EQ(map.sample(0.5f, 0.5f), 15.0f);
    EXPECT_EQ(map.sample(-3, 9), 20.0f);  // clamped to the border
}

TEST(ShippedHeightmapTest, LoadsWithItsDocumentedScale) {
    const auto map = Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", squareTexels(0.02, 0.0, 30.0, 16384));
    ASSERT_TRUE(map) << map.error().message;
    EXPECT_EQ(map.value().width(), 257);
    EXPECT_EQ(map.value().height(), 257);
    EXPECT_EQ(map.value().minHeight(), 0.0f);
    EXPECT_FLOAT_EQ(map.value().maxHeight(), 1200.0f);
}
