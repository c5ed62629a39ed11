#pragma once
// A texture file of a scene (PNG or JPEG) → a Texture: its size read from its
// header and checked against the limits before anything is decoded, then
// decoded to 8-bit sRGB and taken to linear RGB (Texture.h).
//
// api/ holds no image decoder: the program installs one at start
// (image/OpenImageIOPlugin.h installs OpenImageIO's, through its plugin), so
// the parser stays free of image libraries. Without one, a texture is refused.
#include "Limits.h"
#include "Texture.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongd {

enum class ImageFileFormat { Png, Jpeg };

struct ImageHeader {
    ImageFileFormat format = ImageFileFormat::Png;
    int width = 0;
    int height = 0;
};

// The format and size a PNG (its IHDR) or a JPEG (its first SOF marker)
// declares, or a problem in plain words (neither, or truncated).
std::optional<ImageHeader> readImageHeader(std::string_view bytes, std::string& problem);

// 8-bit sRGB RGB, rows top-down, three bytes a pixel.
struct DecodedImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;
};

// Decodes a whole file already checked by readImageHeader; false with a
// problem in plain words (a corrupt file). Must be safe to call from any thread.
using ImageDecoder = bool (*)(std::string_view bytes, const ImageHeader& header, DecodedImage& image,
                              std::string& problem);

// Installs the decoder every later decodeTexture uses (nullptr: none).
void installImageDecoder(ImageDecoder decoder);
// The decoder installed now (nullptr: none).
ImageDecoder installedImageDecoder();

// The texture of an image file, sampled by `wrapU`, `wrapV`, `filter`; nullopt
// with a problem where the file is not PNG or JPEG, is over
// Limits::maxTextureBytes or maxTexturePixels, is a PNG with a chunk that
// runs past its end, or does not decode. A PNG reaches the decoder as the
// chunks of its pixels alone (no text or other metadata: TextureDecoding.cpp).
std::optional<Texture> decodeTexture(std::string_view bytes, const Limits& limits, std::string& problem);

}  // namespace phongd
