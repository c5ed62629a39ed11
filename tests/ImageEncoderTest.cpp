// Image encoding through OpenImageIO: decoded again and checked pixel by pixel.
#include "DecodedImage.h"
#include "ImageEncoder.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phongd {
namespace {

// A 3×2 frame, rows bottom-up as GL reads them: the bottom row red, the top blue.
Image floatFrame(float value) {
    Image image;
    image.width = 3;
    image.height = 2;
    image.pixels = Image::Pixels::RgbaFloat;
    image.floats.assign(3 * 2 * 4, 0.0f);
    for (int x = 0; x < 3; ++x) {
        image.floats[(0 * 3 + x) * 4 + 0] = value;  // bottom row: red
        image.floats[(1 * 3 + x) * 4 + 2] = value;  // top row: blue
        image.floats[(0 * 3 + x) * 4 + 3] = image.floats[(1 * 3 + x) * 4 + 3] = 1.0f;
    }
    return image;
}

test::DecodedImage decode(const EncodedImage& encoded, const char* extension) {
    test::DecodedImage decoded = test::decodeImage(encoded.bytes.data(), encoded.bytes.size(), extension);
    EXPECT_TRUE(decoded.ok) << OIIO::geterror();
    return decoded;
}

TEST(ImageEncoder, PngIsRgbTopRowFirst) {
    ImageOptions options;
    const EncodedImage encoded = encodeImage(floatFrame(0.5f), options);
    EXPECT_EQ(encoded.contentType, "image/png");
    ASSERT_GE(encoded.bytes.size(), 8u);
    EXPECT_EQ(encoded.bytes[1], 'P');
    const test::DecodedImage d = decode(encoded, "png");
    ASSERT_EQ(d.spec.width, 3);
    ASSERT_EQ(d.spec.height, 2);
    ASSERT_EQ(d.spec.nchannels, 3);  // opaque: no alpha channel
    EXPECT_EQ(d.spec.format, OIIO::TypeDesc::UINT8);
    // Top row (first in the file) is blue: round(255 · 0.5) = 128.
    EXPECT_FLOAT_EQ(d.pixels[2] * 255.0f, 128.0f);
    EXPECT_FLOAT_EQ(d.pixels[0], 0.0f);
    // Bottom row red.
    EXPECT_FLOAT_EQ(d.pixels[3 * 3 + 0] * 255.0f, 128.0f);
}

TEST(ImageEncoder, EightBitFramesAreWrittenAsTheyAre) {
    Image image;
    image.width = 1;
    image.height = 1;
    image.bytes = {10, 20, 30, 255};
    const test::DecodedImage d = decode(encodeImage(image, ImageOptions{}), "png");
    ASSERT_EQ(d.pixels.size(), 3u);
    EXPECT_FLOAT_EQ(d.pixels[0] * 255.0f, 10.0f);
    EXPECT_FLOAT_EQ(d.pixels[1] * 255.0f, 20.0f);
    EXPECT_FLOAT_EQ(d.pixels[2] * 255.0f, 30.0f);
}

TEST(ImageEncoder, SrgbUsesTheExactTransferCurve) {
    ImageOptions options;
    options.encoding = Encoding::Srgb;
    const test::DecodedImage d = decode(encodeImage(floatFrame(0.5f), options), "png");
    // 1.055 · 0.5^(1/2.4) − 0.055 = 0.735357 → round(255 · 0.735357) = 188.
    EXPECT_FLOAT_EQ(d.pixels[2] * 255.0f, 188.0f);
    EXPECT_NEAR(srgbFromLinear(0.002), 12.92 * 0.002, 1e-15);  // the linear toe
    EXPECT_NEAR(srgbFromLinear(1.0), 1.0, 1e-12);
}

TEST(ImageEncoder, Png16KeepsSixteenBits) {
    ImageOptions options;
    options.format = ImageFormat::Png16;
    const test::DecodedImage d = decode(encodeImage(floatFrame(0.3f), options), "png");
    EXPECT_EQ(d.spec.format, OIIO::TypeDesc::UINT16);
    EXPECT_NEAR(d.pixels[2] * 65535.0f, std::round(0.3f * 65535.0f), 0.01);
}

TEST(ImageEncoder, ExrKeepsFloats) {
    ImageOptions options;
    options.format = ImageFormat::Exr;
    const EncodedImage encoded = encodeImage(floatFrame(0.123456f), options);
    EXPECT_EQ(encoded.contentType, "image/x-exr");
    const test::DecodedImage d = decode(encoded, "exr");
    EXPECT_EQ(d.spec.format, OIIO::TypeDesc::FLOAT);
    EXPECT_FLOAT_EQ(d.pixels[2], 0.123456f);
}

}  // namespace
}  // namespace phongd
