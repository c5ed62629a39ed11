#include "ImageEncoder.h"

#include "PngWriter.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phongd {

namespace {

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

// EXR stays on OpenImageIO (PNG has its own writer, PngWriter). Writes RGB
// out of the RGBA buffer whose rows are bottom-up: negative y stride from the
// last row, so neither the flip nor the alpha drop needs a copy here.
std::vector<std::uint8_t> writeExr(const float* rgba, int width, int height) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    auto output = OIIO::ImageOutput::create("exr");
    if (!output) throw std::runtime_error("OpenImageIO has no exr writer");
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    output->set_ioproxy(&proxy);
    if (!output->open("frame.exr", spec)) throw std::runtime_error("OpenImageIO open: " + output->geterror());
    const OIIO::stride_t pixelStride = 4 * sizeof(float);
    const OIIO::stride_t rowStride = OIIO::stride_t(width) * pixelStride;
    const float* lastRow = rgba + std::size_t(height - 1) * width * 4;
    if (!output->write_image(OIIO::TypeDesc::FLOAT, lastRow, pixelStride, -rowStride)) {
        throw std::runtime_error("OpenImageIO write: " + output->geterror());
    }
    if (!output->close()) throw std::runtime_error("OpenImageIO close: " + output->geterror());
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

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
        encoded.bytes = writeExr(image.floats.data(), w, h);
        return encoded;
    }
    if (options.format == ImageFormat::Png16) {
        if (image.pixels != Image::Pixels::RgbaFloat) throw std::runtime_error("16-bit PNG needs a float frame");
        std::vector<std::uint16_t> rgba(image.floats.size());
        for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = quantize16(image.floats[i], options.encoding);
        encoded.bytes = writePng(rgba.data(), w, h);
        return encoded;
    }
    if (image.pixels == Image::Pixels::Rgba8) {
        // GL already wrote round(255·I): the linear 8-bit fast path.
        encoded.bytes = writePng(image.bytes.data(), w, h);
        return encoded;
    }
    std::vector<std::uint8_t> rgba(image.floats.size());
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = quantize8(image.floats[i], options.encoding);
    encoded.bytes = writePng(rgba.data(), w, h);
    return encoded;
}

}  // namespace phongd
