#include "ImageEncoder.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phongd {

namespace {

// PNG settings, chosen for speed: zlib level 1 and the Sub filter. On the
// textbook frame that is 2.1 ms for 37.5 kB, where libpng's adaptive filter
// takes 5.5 ms for 38.7 kB (docs/scene-format.md has the table). RGB only,
// since every pixel is opaque.
constexpr int kPngCompressionLevel = 1;
constexpr int kPngFilterSub = 0x10;  // PNG_FILTER_SUB

std::uint8_t quantize8(float value, Encoding encoding) {
    double v = std::clamp(double(value), 0.0, 1.0);
    if (encoding == Encoding::Srgb) v = srgbFromLinear(v);
    return static_cast<std::uint8_t>(std::lround(255.0 * v));
}

std::uint16_t quantize16(float value, Encoding encoding) {
    double v = std::clamp(double(value), 0.0, 1.0);
    if (encoding == Encoding::Srgb) v = srgbFromLinear(v);
    return static_cast<std::uint16_t>(std::lround(65535.0 * v));
}

// Writes RGB out of an RGBA buffer whose rows are bottom-up: negative y stride
// from the last row, so neither the flip nor the alpha drop needs a copy here.
template <typename T>
std::vector<std::uint8_t> write(const char* format, const T* rgba, int width, int height, OIIO::TypeDesc type,
                                void (*configure)(OIIO::ImageSpec&)) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    auto output = OIIO::ImageOutput::create(format);
    if (!output) throw std::runtime_error(std::string("OpenImageIO has no ") + format + " writer");
    OIIO::ImageSpec spec(width, height, 3, type);
    configure(spec);
    output->set_ioproxy(&proxy);
    const std::string name = std::string("frame.") + format;
    if (!output->open(name, spec)) throw std::runtime_error("OpenImageIO open: " + output->geterror());
    const OIIO::stride_t pixelStride = 4 * sizeof(T);
    const OIIO::stride_t rowStride = OIIO::stride_t(width) * pixelStride;
    const T* lastRow = rgba + std::size_t(height - 1) * width * 4;
    if (!output->write_image(type, lastRow, pixelStride, -rowStride)) {
        throw std::runtime_error("OpenImageIO write: " + output->geterror());
    }
    if (!output->close()) throw std::runtime_error("OpenImageIO close: " + output->geterror());
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

void pngSettings(OIIO::ImageSpec& spec) {
    spec.attribute("png:compressionLevel", kPngCompressionLevel);
    spec.attribute("png:filter", kPngFilterSub);
}

void exrSettings(OIIO::ImageSpec& spec) { spec.attribute("compression", "zip"); }

}  // namespace

double srgbFromLinear(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

EncodedImage encodeImage(const Image& image, const ImageOptions& options) {
    const int w = image.width;
    const int h = image.height;
    EncodedImage encoded;
    encoded.contentType = options.format == ImageFormat::Exr ? "image/x-exr" : "image/png";

    if (options.format == ImageFormat::Exr) {
        if (image.pixels != Image::Pixels::RgbaFloat) throw std::runtime_error("EXR needs a float frame");
        encoded.bytes = write("exr", image.floats.data(), w, h, OIIO::TypeDesc::FLOAT, exrSettings);
        return encoded;
    }
    if (options.format == ImageFormat::Png16) {
        if (image.pixels != Image::Pixels::RgbaFloat) throw std::runtime_error("16-bit PNG needs a float frame");
        std::vector<std::uint16_t> rgba(image.floats.size());
        for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = quantize16(image.floats[i], options.encoding);
        encoded.bytes = write("png", rgba.data(), w, h, OIIO::TypeDesc::UINT16, pngSettings);
        return encoded;
    }
    if (image.pixels == Image::Pixels::Rgba8) {
        // GL already wrote round(255·I): the linear 8-bit fast path.
        encoded.bytes = write("png", image.bytes.data(), w, h, OIIO::TypeDesc::UINT8, pngSettings);
        return encoded;
    }
    std::vector<std::uint8_t> rgba(image.floats.size());
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = quantize8(image.floats[i], options.encoding);
    encoded.bytes = write("png", rgba.data(), w, h, OIIO::TypeDesc::UINT8, pngSettings);
    return encoded;
}

}  // namespace phongd
