#include "ImageEncoder.h"

#include "PngWriter.h"

#include "OpenImageIOPlugin.h"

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
        encoded.bytes = writeExrWithOpenImageIO(image.floats.data(), w, h);
        return encoded;
    }
    PngSettings png;
    png.colourSpace = options.encoding == Encoding::Srgb ? PngColourSpace::Srgb : PngColourSpace::Linear;
    if (options.format == ImageFormat::Png16) {
        if (image.pixels != Image::Pixels::RgbaFloat) throw std::runtime_error("16-bit PNG needs a float frame");
        std::vector<std::uint16_t> rgba(image.floats.size());
        for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = quantize16(image.floats[i], options.encoding);
        encoded.bytes = writePng(rgba.data(), w, h, png);
        return encoded;
    }
    if (image.pixels == Image::Pixels::Rgba8) {
        // GL already wrote round(255·I): the linear 8-bit fast path.
        encoded.bytes = writePng(image.bytes.data(), w, h, png);
        return encoded;
    }
    std::vector<std::uint8_t> rgba(image.floats.size());
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = quantize8(image.floats[i], options.encoding);
    encoded.bytes = writePng(rgba.data(), w, h, png);
    return encoded;
}

}  // namespace phongd
