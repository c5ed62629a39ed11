// The texel lookup's specification (api/Texture.h) in closed form, and the
// decoding of texture files: limits read from the header before decoding,
// PNG and JPEG through OpenImageIO, a clear problem for anything else.
#include "OpenImageIOPlugin.h"
#include "TextureDecoding.h"
#include "TextureImages.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phongd {
namespace {

Texture twoByTwo(TextureFilter filter, TextureWrap wrap) {
    Texture t;
    t.width = 2;
    t.height = 2;
    // Red channel 0, 1, 2, 3 in row order; green 10× that; blue constant.
    t.texels = {0, 0, 1, 1, 10, 1, 2, 20, 1, 3, 30, 1};
    t.filter = filter;
    t.wrapU = t.wrapV = wrap;
    return t;
}

TEST(TextureSpecification, WrapsIndicesAsGLDoes) {
    EXPECT_EQ(wrapTexelIndex(-1, 4, TextureWrap::Repeat), 3);
    EXPECT_EQ(wrapTexelIndex(9, 4, TextureWrap::Repeat), 1);
    EXPECT_EQ(wrapTexelIndex(-1, 4, TextureWrap::ClampToEdge), 0);
    EXPECT_EQ(wrapTexelIndex(7, 4, TextureWrap::ClampToEdge), 3);
    // Mirrored: 0 1 2 3 | 3 2 1 0 | 0 1 …, and −1 is 0, −5 is 3.
    EXPECT_EQ(wrapTexelIndex(4, 4, TextureWrap::MirroredRepeat), 3);
    EXPECT_EQ(wrapTexelIndex(6, 4, TextureWrap::MirroredRepeat), 1);
    EXPECT_EQ(wrapTexelIndex(8, 4, TextureWrap::MirroredRepeat), 0);
    EXPECT_EQ(wrapTexelIndex(-1, 4, TextureWrap::MirroredRepeat), 0);
    EXPECT_EQ(wrapTexelIndex(-5, 4, TextureWrap::MirroredRepeat), 3);
}

TEST(TextureSpecification, NearestTakesTheTexelUnderTheCoordinate) {
    const Texture t = twoByTwo(TextureFilter::Nearest, TextureWrap::Repeat);
    EXPECT_EQ(sampleTexture(t, {0.25, 0.25}).r, 0.0);
    EXPECT_EQ(sampleTexture(t, {0.75, 0.25}).r, 1.0);
    EXPECT_EQ(sampleTexture(t, {0.25, 0.75}).r, 2.0) << "v grows down the rows";
    EXPECT_EQ(sampleTexture(t, {0.5, 0.5}).r, 3.0) << "a texel's lower edge belongs to it";
    EXPECT_EQ(sampleTexture(t, {1.25, -0.25}).r, 2.0) << "repeat: u 0.25, v 0.75";
}

TEST(TextureSpecification, LinearBlendsTheFourNearestTexelCentres) {
    const Texture t = twoByTwo(TextureFilter::Linear, TextureWrap::ClampToEdge);
    EXPECT_DOUBLE_EQ(sampleTexture(t, {0.25, 0.25}).r, 0.0) << "a texel's centre is the texel";
    EXPECT_DOUBLE_EQ(sampleTexture(t, {0.5, 0.25}).r, 0.5);
    EXPECT_DOUBLE_EQ(sampleTexture(t, {0.5, 0.5}).r, 1.5) << "the four texels' mean";
    EXPECT_DOUBLE_EQ(sampleTexture(t, {0.5, 0.5}).g, 15.0);
    EXPECT_DOUBLE_EQ(sampleTexture(t, {0.0, 0.25}).r, 0.0) << "clamped: the edge texel alone";
    const Texture repeat = twoByTwo(TextureFilter::Linear, TextureWrap::Repeat);
    EXPECT_DOUBLE_EQ(sampleTexture(repeat, {0.0, 0.25}).r, 0.5) << "repeat: half texel 1, half texel 0";
}

TEST(TextureSpecification, SrgbCurveAtItsKnownPoints) {
    EXPECT_EQ(srgbToLinear(0), 0.0f);
    EXPECT_EQ(srgbToLinear(255), 1.0f);
    EXPECT_NEAR(srgbToLinear(10), 10.0 / 255.0 / 12.92, 1e-7) << "the linear toe";
    EXPECT_NEAR(srgbToLinear(128), 0.2158605, 1e-6);
}

class TextureDecodingTest : public testing::Test {
protected:
    void SetUp() override { installTextureDecoder(); }
};

TEST_F(TextureDecodingTest, PngAndJpegDecodeToLinearTexels) {
    const std::vector<std::uint8_t> rgb = test::distinctTexels();
    std::string problem;
    const std::optional<Texture> png = decodeTexture(test::encodeImage(rgb, 4, 4, "png"), Limits{}, problem);
    ASSERT_TRUE(png) << problem;
    EXPECT_EQ(png->width, 4);
    EXPECT_EQ(png->height, 4);
    ASSERT_EQ(png->texels.size(), 48u);
    for (std::size_t i = 0; i < rgb.size(); ++i) EXPECT_EQ(png->texels[i], srgbToLinear(rgb[i])) << i;
    // JPEG is lossy, and subsamples colour: one flat colour, 8 × 8 (one
    // block), comes back within a few levels of 255.
    std::vector<std::uint8_t> flat;
    for (int i = 0; i < 64; ++i) flat.insert(flat.end(), {200, 100, 50});
    const std::optional<Texture> jpeg = decodeTexture(test::encodeImage(flat, 8, 8, "jpeg"), Limits{}, problem);
    ASSERT_TRUE(jpeg) << problem;
    ASSERT_EQ(jpeg->texels.size(), 192u);
    for (std::size_t i = 0; i < flat.size(); ++i) {
        EXPECT_NEAR(jpeg->texels[i], srgbToLinear(flat[i]), 0.02) << i;
    }
}

TEST_F(TextureDecodingTest, HeadersGiveTheSizeWithoutDecoding) {
    std::string problem;
    const auto png = readImageHeader(test::encodeImage(std::vector<std::uint8_t>(5 * 3 * 3, 7), 5, 3, "png"), problem);
    ASSERT_TRUE(png) << problem;
    EXPECT_EQ(png->format, ImageFileFormat::Png);
    EXPECT_EQ(png->width, 5);
    EXPECT_EQ(png->height, 3);
    const auto jpeg = readImageHeader(test::encodeImage(std::vector<std::uint8_t>(5 * 3 * 3, 7), 5, 3, "jpeg"), problem);
    ASSERT_TRUE(jpeg) << problem;
    EXPECT_EQ(jpeg->format, ImageFileFormat::Jpeg);
    EXPECT_EQ(jpeg->width, 5);
    EXPECT_EQ(jpeg->height, 3);
}

int g_decodes = 0;
bool countingDecoder(std::string_view, const ImageHeader&, DecodedImage&, std::string& problem) {
    ++g_decodes;
    problem = "was decoded";
    return false;
}

// A PNG whose header declares 5000 × 5000 pixels is refused from the header:
// the decoder is never called.
TEST_F(TextureDecodingTest, PixelsAndBytesOverTheLimitsAreRefusedBeforeDecoding) {
    std::string png = test::encodeImage(std::vector<std::uint8_t>(4 * 4 * 3, 1), 4, 4, "png");
    auto bigEndian = [&](std::size_t at, std::uint32_t value) {
        for (int i = 0; i < 4; ++i) png[at + std::size_t(i)] = char(value >> (24 - 8 * i));
    };
    bigEndian(16, 5000);
    bigEndian(20, 5000);
    installImageDecoder(&countingDecoder);
    g_decodes = 0;
    std::string problem;
    EXPECT_FALSE(decodeTexture(png, Limits{}, problem));
    EXPECT_NE(problem.find("5000 × 5000"), std::string::npos) << problem;
    Limits small;
    small.maxTextureBytes = 16;
    EXPECT_FALSE(decodeTexture(test::encodeImage(std::vector<std::uint8_t>(12, 1), 2, 2, "png"), small, problem));
    EXPECT_NE(problem.find("at most 16"), std::string::npos) << problem;
    EXPECT_EQ(g_decodes, 0) << "refused from the header and the size alone";
    EXPECT_FALSE(decodeTexture(test::encodeImage(std::vector<std::uint8_t>(12, 1), 2, 2, "png"), Limits{}, problem));
    EXPECT_EQ(g_decodes, 1) << "a file within the limits reaches the decoder";
    installTextureDecoder();
}

TEST_F(TextureDecodingTest, WhatIsNoImageOrIsCorruptIsAProblem) {
    std::string problem;
    EXPECT_FALSE(decodeTexture("GIF89a......", Limits{}, problem));
    EXPECT_NE(problem.find("neither a PNG nor a JPEG"), std::string::npos) << problem;
    std::string png = test::encodeImage(test::distinctTexels(), 4, 4, "png");
    EXPECT_FALSE(decodeTexture(png.substr(0, 20), Limits{}, problem)) << "the header cut short";
    std::string corrupt = png.substr(0, 40) + std::string(png.size() - 40, '\x55');
    EXPECT_FALSE(decodeTexture(corrupt, Limits{}, problem)) << "the image data overwritten";
    EXPECT_FALSE(problem.empty());
    std::string jpeg = test::encodeImage(test::distinctTexels(), 4, 4, "jpeg");
    EXPECT_FALSE(decodeTexture(jpeg.substr(0, jpeg.size() / 3), Limits{}, problem)) << "a JPEG cut short";
}

// A PNG may carry any text chunk, and OpenImageIO makes each an attribute of
// the image. One named "tiff:RowsPerStrip" once set the size of the scratch
// buffer OpenImageIO's read_image converts through (rows × the row's bytes,
// and never less than 64 MB whatever the image's size): a 3 × 2 PNG of 411
// bytes asked for 3 GB, past every pixel and byte limit (the texture fuzzer's
// finding). decodeTexture no longer hands text chunks on (the test below), so
// this asks the decoder itself, with the whole file: 2·10⁹ rows of a
// 1000-pixel row ask for 2 TB, which no allocator gives (the decode failed
// with std::bad_alloc); read in the file's own layout, the image is its
// 1000 × 1 pixels and nothing more.
TEST_F(TextureDecodingTest, ATextChunkDoesNotSizeTheDecodersBuffers) {
    std::vector<std::uint8_t> rgb;
    for (int i = 0; i < 1000; ++i) rgb.insert(rgb.end(), {std::uint8_t(i % 256), 100, 7});
    const std::string png = test::encodeImage(rgb, 1000, 1, "png", {{"tiff:RowsPerStrip", "2000000000"}});
    ASSERT_NE(png.find("tiff:RowsPerStrip"), std::string::npos) << "the text chunk is in the file";
    std::string problem;
    const std::optional<ImageHeader> header = readImageHeader(png, problem);
    ASSERT_TRUE(header) << problem;
    const ImageDecoder decoder = installedImageDecoder();
    ASSERT_NE(decoder, nullptr);
    DecodedImage image;
    ASSERT_TRUE(decoder(png, *header, image, problem)) << problem;
    ASSERT_EQ(image.rgb, rgb);
    const std::optional<Texture> texture = decodeTexture(png, Limits{}, problem);
    ASSERT_TRUE(texture) << problem;
    for (std::size_t i = 0; i < rgb.size(); i += 37) EXPECT_EQ(texture->texels[i], srgbToLinear(rgb[i])) << i;
}

std::string g_decoded;  // the bytes the decoder below was given
bool capturingDecoder(std::string_view bytes, const ImageHeader&, DecodedImage&, std::string& problem) {
    ++g_decodes;
    g_decoded = std::string(bytes);
    problem = "was decoded";
    return false;
}

// libpng allocates a text chunk's buffer at the length the chunk declares,
// before reading it: a 411-byte PNG whose tEXt said 1,258,306,181 bytes asked
// for 1.2 GB (the texture fuzzer's finding). A chunk that runs past the end of
// the file is refused from the file's structure, before any decoding.
TEST_F(TextureDecodingTest, APngChunkPastTheEndOfTheFileIsRefusedBeforeDecoding) {
    std::string png = test::encodeImage(std::vector<std::uint8_t>(3 * 2 * 3, 128), 3, 2, "png", {{"Comment", "a note"}});
    const std::size_t text = png.find("tEXt");
    ASSERT_NE(text, std::string::npos);
    const std::uint32_t declared = 1258306181;
    for (int i = 0; i < 4; ++i) png[text - 4 + std::size_t(i)] = char(declared >> (24 - 8 * i));
    installImageDecoder(&capturingDecoder);
    g_decodes = 0;
    std::string problem;
    EXPECT_FALSE(decodeTexture(png, Limits{}, problem));
    EXPECT_NE(problem.find("declares 1258306181 bytes, past the end of the file"), std::string::npos) << problem;
    EXPECT_EQ(g_decodes, 0) << "refused from the chunks' lengths alone";
    installTextureDecoder();
}

// What phongd does not read (text, colour profiles, any ancillary chunk but
// tRNS) never reaches the decoder; the pixels are the same without it.
TEST_F(TextureDecodingTest, TheDecoderIsGivenOnlyThePngChunksOfThePixels) {
    const std::vector<std::uint8_t> rgb = test::distinctTexels();
    const std::string plain = test::encodeImage(rgb, 4, 4, "png");
    const std::string annotated = test::encodeImage(rgb, 4, 4, "png", {{"Comment", "a note"}, {"Author", "phongd"}});
    ASSERT_NE(annotated.find("tEXt"), std::string::npos);
    installImageDecoder(&capturingDecoder);
    g_decodes = 0;
    std::string problem;
    decodeTexture(annotated, Limits{}, problem);
    ASSERT_EQ(g_decodes, 1);
    EXPECT_EQ(g_decoded.find("tEXt"), std::string::npos) << "no text chunk is handed on";
    EXPECT_NE(g_decoded.find("IHDR"), std::string::npos);
    EXPECT_NE(g_decoded.find("IDAT"), std::string::npos);
    EXPECT_NE(g_decoded.find("IEND"), std::string::npos);
    installTextureDecoder();
    const std::optional<Texture> a = decodeTexture(plain, Limits{}, problem);
    ASSERT_TRUE(a) << problem;
    const std::optional<Texture> b = decodeTexture(annotated, Limits{}, problem);
    ASSERT_TRUE(b) << problem;
    EXPECT_EQ(a->texels, b->texels);
}

// 16-bit and grey-with-alpha files are read in their own layout and narrowed
// by phongd: 16 bits to the nearest 8-bit level, grey to three equal channels.
TEST_F(TextureDecodingTest, SixteenBitAndGreyAlphaFilesNarrowToEightBitRgb) {
    std::vector<unsigned short> wide = {0, 65535, 257 * 128, 257 * 128 + 128, 1000, 30000};
    std::string png = test::encodeRawImage(wide.data(), 6, 1, 1, OIIO::TypeDesc::UINT16, "png");
    std::string problem;
    std::optional<Texture> texture = decodeTexture(png, Limits{}, problem);
    ASSERT_TRUE(texture) << problem;
    const std::uint8_t expected[] = {0, 255, 128, 128, 4, 117};  // round(v · 255 / 65535)
    for (int i = 0; i < 6; ++i) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(texture->texels[3 * i + c], srgbToLinear(expected[i])) << i << " " << c;
    }
    const std::vector<std::uint8_t> greyAlpha = {10, 255, 200, 255};
    png = test::encodeRawImage(greyAlpha.data(), 2, 1, 2, OIIO::TypeDesc::UINT8, "png");
    texture = decodeTexture(png, Limits{}, problem);
    ASSERT_TRUE(texture) << problem;
    EXPECT_EQ(texture->texels, (std::vector<float>{srgbToLinear(10), srgbToLinear(10), srgbToLinear(10),
                                                   srgbToLinear(200), srgbToLinear(200), srgbToLinear(200)}));
}

}  // namespace
}  // namespace phongd
