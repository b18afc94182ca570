// Image files: frames written and read back unchanged, grey and grey + alpha read as RGBA, float
// frames in OpenEXR, and refusals that name the file.
#include <cstdint>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "engine/render/ImageFile.h"
#include "tests/support/Scratch.h"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

fs::path writeRaw(const std::string& name, int w, int h, int channels, const std::vector<std::uint8_t>& data) {
    const fs::path p = test::scratchDir() / name;
    auto out = OIIO::ImageOutput::create(p.string());
    EXPECT_TRUE(out);
    OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // the bytes as given, alpha straight
    EXPECT_TRUE(out->open(p.string(), spec));
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, data.data()));
    EXPECT_TRUE(out->close());
    return p;
}

}  // namespace

// Alpha below 255 included: straight alpha must not be premultiplied on the way out or in.
TEST(ImageFileTest, Rgba8RoundTripsThroughPngBitForBit) {
    render::Rgba8Image image{3, 2, {}};
    for (int i = 0; i < 3 * 2 * 4; ++i) image.pixels.push_back(static_cast<std::uint8_t>(i * 37 + 5));
    const fs::path p = test::scratchDir() / "sub" / "frame.png";  // the folder is made
    ASSERT_TRUE(render::writeRgba8(p, image));
    const auto back = render::readRgba8(p);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back.value().width, 3);
    EXPECT_EQ(back.value().height, 2);
    EXPECT_EQ(back.value().pixels, image.pixels);
}

TEST(ImageFileTest, GreyAndGreyAlphaAndRgbReadAsRgba) {
    const auto grey = render::readRgba8(writeRaw("grey.png", 2, 1, 1, {7, 200}));
    ASSERT_TRUE(grey);
    EXPECT_EQ(grey.value().pixels, (std::vector<std::uint8_t>{7, 7, 7, 255, 200, 200, 200, 255}));
    const auto greyAlpha = render::readRgba8(writeRaw("ga.png", 2, 1, 2, {7, 30, 200, 99}));
    ASSERT_TRUE(greyAlpha);
    EXPECT_EQ(greyAlpha.value().pixels, (std::vector<std::uint8_t>{7, 7, 7, 30, 200, 200, 200, 99}));
    const auto rgb = render::readRgba8(writeRaw("rgb.png", 1, 1, 3, {1, 2, 3}));
    ASSERT_TRUE(rgb);
    EXPECT_EQ(rgb.value().pixels, (std::vector<std::uint8_t>{1, 2, 3, 255}));
}

TEST(ImageFileTest, FloatFramesKeepTheirValuesInOpenExr) {
    const std::vector<float> rgba{-12.5f, 8848.86f, 1e-3f, 1.0f, 0.0f, 3.25f, -1e6f, 0.0f};
    const fs::path p = test::scratchDir() / "world.exr";
    ASSERT_TRUE(render::writeRgbaFloat(p, 2, 1, rgba));
    auto in = OIIO::ImageInput::open(p.string());
    ASSERT_TRUE(in);
    std::vector<float> back(rgba.size());
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, back.data()));
    EXPECT_EQ(back, rgba);
}

TEST(ImageFileTest, FailuresNameTheFile) {
    const fs::path missing = test::scratchDir() / "missing.png";
    const auto r = render::readRgba8(missing);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, core::ErrorCode::FileUnreadable);
    EXPECT_NE(r.error().message.find(missing.string()), std::string::npos) << r.error().message;
    const fs::path odd = test::scratchDir() / "frame.no-such-format";
    const auto w = render::writeRgba8(odd, {1, 1, {0, 0, 0, 255}});
    ASSERT_FALSE(w);
    EXPECT_EQ(w.error().code, core::ErrorCode::OutputFailed);
    EXPECT_NE(w.error().message.find(odd.string()), std::string::npos) << w.error().message;
}
