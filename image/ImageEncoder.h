#pragma once
// Image → file bytes in memory (PNG 8/16-bit through PngWriter, EXR float
// through OpenImageIO), with the output encoding of docs/design.md §1 ("linear" or
// "srgb").
#include "Image.h"
#include "Scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace phongd {

struct EncodedImage {
    std::vector<std::uint8_t> bytes;
    std::string contentType;  // "image/png" or "image/x-exr"
};

// Safe to call from any thread; needs no GL context. Throws std::runtime_error
// when OpenImageIO fails (which would be a bug: the formats are fixed), and
// what writePng throws (std::bad_alloc aside, a bug too).
EncodedImage encodeImage(const Image& image, const ImageOptions& options);

// The exact sRGB transfer curve, for a linear value in [0, 1].
double srgbFromLinear(double linear);

}  // namespace phongd
