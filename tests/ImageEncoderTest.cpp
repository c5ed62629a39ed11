// Image encoding (PNG through PngWriter, EXR through OpenImageIO): decoded
// again with OpenImageIO and checked pixel by pixel.
#include "DecodedImage.h"
#include "ImageEncoder.h"
#include "PngWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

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
    ASSERT_TRUE(d.ok);
    // 1.055 · 0.5^(1/2.4) − 0.055 = 0.735357 → round(255 · 0.735357) = 188.
    EXPECT_FLOAT_EQ(d.pixels[2] * 255.0f, 188.0f);
    EXPECT_NEAR(srgbFromLinear(0.002), 12.92 * 0.002, 1e-15);  // the linear toe
    EXPECT_NEAR(srgbFromLinear(1.0), 1.0, 1e-12);
}

TEST(ImageEncoder, Png16KeepsSixteenBits) {
    ImageOptions options;
    options.format = ImageFormat::Png16;
    const test::DecodedImage d = decode(encodeImage(floatFrame(0.3f), options), "png");
    ASSERT_TRUE(d.ok);
    EXPECT_EQ(d.spec.format, OIIO::TypeDesc::UINT16);
    EXPECT_NEAR(d.pixels[2] * 65535.0f, std::round(0.3f * 65535.0f), 0.01);
}

TEST(ImageEncoder, ExrKeepsFloats) {
    ImageOptions options;
    options.format = ImageFormat::Exr;
    const EncodedImage encoded = encodeImage(floatFrame(0.123456f), options);
    EXPECT_EQ(encoded.contentType, "image/x-exr");
    const test::DecodedImage d = decode(encoded, "exr");
    ASSERT_TRUE(d.ok);
    EXPECT_EQ(d.spec.format, OIIO::TypeDesc::FLOAT);
    EXPECT_FLOAT_EQ(d.pixels[2], 0.123456f);
}

// ---- PngWriter, through encodeImage and directly -------------------------

constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// A PNG decoded into its own sample type, so that pixels compare exactly
// rather than through floats. Rows top-down, RGB.
template <typename Sample>
struct ExactPng {
    OIIO::ImageSpec spec;
    std::vector<Sample> samples;
    bool ok = false;
    std::string error;
};

template <typename Sample>
ExactPng<Sample> decodeExact(const std::vector<std::uint8_t>& png) {
    ExactPng<Sample> decoded;
    OIIO::Filesystem::IOMemReader reader(const_cast<std::uint8_t*>(png.data()), png.size());
    auto input = OIIO::ImageInput::open("image.png", nullptr, &reader);
    if (!input) {
        decoded.error = OIIO::geterror();
        return decoded;
    }
    decoded.spec = input->spec();
    decoded.samples.resize(decoded.spec.image_pixels() * decoded.spec.nchannels);
    const OIIO::TypeDesc type = sizeof(Sample) == 1 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16;
    decoded.ok = input->read_image(0, 0, 0, decoded.spec.nchannels, type, decoded.samples.data());
    decoded.error = input->geterror();
    return decoded;
}

// width × height RGBA samples, bottom-up as GL reads them. Flat content is one
// colour everywhere (long runs for the compressor); random content is noise
// over the whole sample range, alpha included, so that nothing compresses and
// every filter byte is exercised.
enum class Content { Random, Flat };

template <typename Sample>
std::vector<Sample> makeRgba(int width, int height, Content content, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<unsigned> sample(0, (1u << (8 * sizeof(Sample))) - 1);
    std::vector<Sample> rgba(std::size_t(width) * height * 4);
    const Sample flat[4] = {Sample(sample(random)), Sample(sample(random)), Sample(sample(random)), Sample(255)};
    for (std::size_t i = 0; i < rgba.size(); ++i) {
        rgba[i] = content == Content::Flat ? flat[i % 4] : Sample(sample(random));
    }
    return rgba;
}

// The decoded PNG must be the buffer's RGB exactly, rows flipped.
template <typename Sample>
void expectSamePixels(const std::vector<Sample>& rgba, int width, int height, const std::vector<std::uint8_t>& png) {
    ASSERT_GE(png.size(), sizeof kPngSignature);
    EXPECT_EQ(std::memcmp(png.data(), kPngSignature, sizeof kPngSignature), 0);
    const ExactPng<Sample> decoded = decodeExact<Sample>(png);
    ASSERT_TRUE(decoded.ok) << decoded.error;
    EXPECT_EQ(decoded.error, "");
    ASSERT_EQ(decoded.spec.width, width);
    ASSERT_EQ(decoded.spec.height, height);
    ASSERT_EQ(decoded.spec.nchannels, 3);
    ASSERT_EQ(decoded.spec.format, sizeof(Sample) == 1 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
    std::size_t mismatches = 0;
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            for (int channel = 0; channel < 3; ++channel) {
                const Sample expected = rgba[(std::size_t(height - 1 - row) * width + x) * 4 + channel];
                const Sample actual = decoded.samples[(std::size_t(row) * width + x) * 3 + channel];
                if (actual != expected && ++mismatches <= 5) {
                    ADD_FAILURE() << "pixel (" << x << ", row " << row << " from the top), channel " << channel
                                  << ": " << unsigned(actual) << " instead of " << unsigned(expected);
                }
            }
        }
    }
    EXPECT_EQ(mismatches, 0u);
}

struct PngCase {
    int width;
    int height;
    Content content;
};

const PngCase kPngCases[] = {
    {1, 1, Content::Random}, {1, 1, Content::Flat},   {3, 5, Content::Random},  {3, 5, Content::Flat},
    {513, 2, Content::Random}, {2, 513, Content::Random}, {513, 2, Content::Flat}, {64, 47, Content::Random},
    {512, 512, Content::Flat},
};

std::string describe(const PngCase& c) {
    return std::to_string(c.width) + "x" + std::to_string(c.height) +
           (c.content == Content::Flat ? " flat" : " random");
}

TEST(PngWriter, EightBitFramesRoundTripExactlyThroughEncodeImage) {
    unsigned seed = 1;
    for (const PngCase& c : kPngCases) {
        SCOPED_TRACE(describe(c));
        Image image;
        image.width = c.width;
        image.height = c.height;
        image.bytes = makeRgba<std::uint8_t>(c.width, c.height, c.content, seed++);
        const EncodedImage encoded = encodeImage(image, ImageOptions{});
        EXPECT_EQ(encoded.contentType, "image/png");
        expectSamePixels(image.bytes, c.width, c.height, encoded.bytes);
    }
}

TEST(PngWriter, SixteenBitFramesRoundTripExactlyThroughEncodeImage) {
    unsigned seed = 100;
    ImageOptions options;
    options.format = ImageFormat::Png16;
    for (const PngCase& c : kPngCases) {
        SCOPED_TRACE(describe(c));
        // Floats k / 65535 quantise back to k exactly, so the decoded samples
        // must be the integers the floats were made from.
        const std::vector<std::uint16_t> expected = makeRgba<std::uint16_t>(c.width, c.height, c.content, seed++);
        Image image;
        image.width = c.width;
        image.height = c.height;
        image.pixels = Image::Pixels::RgbaFloat;
        image.floats.resize(expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) image.floats[i] = float(expected[i]) / 65535.0f;
        expectSamePixels(expected, c.width, c.height, encodeImage(image, options).bytes);
    }
}

TEST(PngWriter, EveryFilterAndLevelRoundTripsExactly) {
    unsigned seed = 200;
    for (const PngFilter filter : {PngFilter::None, PngFilter::Sub, PngFilter::Up}) {
        for (const int level : {0, 1, 6, 12}) {
            for (const PngCase& c : {PngCase{3, 5, Content::Random}, PngCase{513, 2, Content::Random},
                                     PngCase{1, 1, Content::Random}, PngCase{17, 9, Content::Flat}}) {
                SCOPED_TRACE(describe(c) + ", filter " + std::to_string(int(filter)) + ", level " +
                             std::to_string(level));
                const PngSettings settings{filter, level};
                const auto rgba8 = makeRgba<std::uint8_t>(c.width, c.height, c.content, seed++);
                expectSamePixels(rgba8, c.width, c.height, writePng(rgba8.data(), c.width, c.height, settings));
                const auto rgba16 = makeRgba<std::uint16_t>(c.width, c.height, c.content, seed++);
                expectSamePixels(rgba16, c.width, c.height, writePng(rgba16.data(), c.width, c.height, settings));
            }
        }
    }
}

TEST(PngWriter, TheLastBufferRowIsTheFirstFileRow) {
    // 2×3, bottom-up: buffer row 0 (the bottom of the picture) red, row 1
    // green, row 2 (the top) blue.
    const std::vector<std::uint8_t> rgba = {255, 0, 0, 255, 255, 0, 0, 255,  //
                                            0, 255, 0, 255, 0, 255, 0, 255,  //
                                            0, 0, 255, 255, 0, 0, 255, 255};
    const ExactPng<std::uint8_t> decoded = decodeExact<std::uint8_t>(writePng(rgba.data(), 2, 3));
    ASSERT_TRUE(decoded.ok) << decoded.error;
    const std::vector<std::uint8_t> topDown = {0, 0, 255, 0, 0, 255,  //
                                               0, 255, 0, 0, 255, 0,  //
                                               255, 0, 0, 255, 0, 0};
    EXPECT_EQ(decoded.samples, topDown);
}

// The chunk types of a PNG file, in order.
std::vector<std::string> chunkTypes(const std::vector<std::uint8_t>& png) {
    std::vector<std::string> types;
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const std::size_t length = (std::size_t(png[at]) << 24) | (std::size_t(png[at + 1]) << 16) |
                                   (std::size_t(png[at + 2]) << 8) | png[at + 3];
        types.emplace_back(png.begin() + long(at) + 4, png.begin() + long(at) + 8);
        at += 12 + length;
    }
    return types;
}

TEST(PngWriter, ChunksAreIhdrColourIdatIend) {
    const auto rgba = makeRgba<std::uint8_t>(3, 5, Content::Random, 7);
    const std::vector<std::uint8_t> png = writePng(rgba.data(), 3, 5);
    EXPECT_EQ(chunkTypes(png), (std::vector<std::string>{"IHDR", "gAMA", "cHRM", "IDAT", "IEND"}));
    // IEND has no data, so its CRC is the CRC-32 of "IEND" alone, AE 42 60 82.
    const std::vector<std::uint8_t> iend = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    EXPECT_EQ(std::vector<std::uint8_t>(png.end() - 12, png.end()), iend);
    PngSettings srgb;
    srgb.colourSpace = PngColourSpace::Srgb;
    EXPECT_EQ(chunkTypes(writePng(rgba.data(), 3, 5, srgb)),
              (std::vector<std::string>{"IHDR", "sRGB", "gAMA", "cHRM", "IDAT", "IEND"}));
}

TEST(ImageEncoder, PngsSayWhetherTheyAreLinearOrSrgb) {
    // As a decoder reads them: OpenImageIO names the colour space from the chunks.
    ImageOptions options;
    const test::DecodedImage linear = decode(encodeImage(floatFrame(0.5f), options), "png");
    EXPECT_EQ(linear.spec.get_string_attribute("oiio:ColorSpace"), "linear");
    EXPECT_FLOAT_EQ(linear.spec.get_float_attribute("oiio:Gamma", 0.0f), 1.0f);
    options.encoding = Encoding::Srgb;
    EXPECT_EQ(decode(encodeImage(floatFrame(0.5f), options), "png").spec.get_string_attribute("oiio:ColorSpace"),
              "sRGB");
    options.format = ImageFormat::Png16;
    EXPECT_EQ(decode(encodeImage(floatFrame(0.5f), options), "png").spec.get_string_attribute("oiio:ColorSpace"),
              "sRGB");
}

TEST(PngWriter, ThreadsEncodingAtOnceGetTheSameBytes) {
    // Each thread has its own compressor; a shared one would corrupt streams.
    const int width = 200, height = 150;
    const auto rgba = makeRgba<std::uint8_t>(width, height, Content::Random, 11);
    const std::vector<std::uint8_t> expected = writePng(rgba.data(), width, height);
    std::vector<int> mismatches(4, 0);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < mismatches.size(); ++t) {
        threads.emplace_back([&, t] {
            for (int i = 0; i < 20; ++i) mismatches[t] += writePng(rgba.data(), width, height) != expected;
        });
    }
    for (std::thread& thread : threads) thread.join();
    for (const int count : mismatches) EXPECT_EQ(count, 0);
}

TEST(PngWriter, RefusesWhatItCannotWrite) {
    const std::uint8_t pixel[4] = {1, 2, 3, 255};
    EXPECT_THROW(writePng(pixel, 0, 1), std::invalid_argument);
    EXPECT_THROW(writePng(pixel, 1, 0), std::invalid_argument);
    EXPECT_THROW(writePng(pixel, 1, 1, PngSettings{PngFilter::Sub, 13}), std::invalid_argument);
    EXPECT_THROW(writePng(pixel, 1, 1, PngSettings{PngFilter::Sub, -1}), std::invalid_argument);
}

}  // namespace
}  // namespace phongd
