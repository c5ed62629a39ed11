#include "TextureDecoding.h"

#include <algorithm>
#include <atomic>

namespace phongd {

namespace {

std::atomic<ImageDecoder> g_decoder{nullptr};

std::uint32_t bigEndian(std::string_view bytes, std::size_t at, int size) {
    std::uint32_t value = 0;
    for (int i = 0; i < size; ++i) value = value << 8 | static_cast<std::uint8_t>(bytes[at + std::size_t(i)]);
    return value;
}

std::optional<ImageHeader> pngHeader(std::string_view bytes, std::string& problem) {
    // Signature (8), then the IHDR chunk: length (4), "IHDR", width (4), height (4).
    if (bytes.size() < 24 || bytes.substr(12, 4) != "IHDR") {
        problem = "is a PNG too short for its header, or whose first chunk is not IHDR";
        return std::nullopt;
    }
    return ImageHeader{ImageFileFormat::Png, int(std::min<std::uint32_t>(bigEndian(bytes, 16, 4), 1u << 30)),
                       int(std::min<std::uint32_t>(bigEndian(bytes, 20, 4), 1u << 30))};
}

// What of a PNG the decoder is given: the chunks that make its pixels (IHDR,
// PLTE, IDAT, IEND, and tRNS, which makes alpha) and any critical chunk the
// decoder must refuse; no text, colour profile or other metadata, which
// phongd does not read and which libpng holds in memory of its own: a text
// chunk's buffer is allocated at the length it declares (1.2 GB, from a
// 411-byte file, before reading a byte of it), and a compressed one's is what
// it inflates to. Each chunk must lie whole within the file, so what the
// decoder reads is bounded by the file's size and the pixels its header
// declares. nullopt with a problem where a chunk runs past the file's end.
std::optional<std::string> pngPixelChunks(std::string_view bytes, std::string& problem) {
    std::string kept(bytes.substr(0, 8));
    std::size_t at = 8;
    while (at + 12 <= bytes.size()) {
        const std::uint32_t length = bigEndian(bytes, at, 4);
        const std::string_view type = bytes.substr(at + 4, 4);
        if (length > bytes.size() - at - 12) {
            problem = "is a PNG whose chunk at byte " + std::to_string(at) + " declares " + std::to_string(length) +
                      " bytes, past the end of the file (" + std::to_string(bytes.size()) + " bytes)";
            return std::nullopt;
        }
        const bool ancillary = type[0] >= 'a' && type[0] <= 'z';
        if (!ancillary || type == "tRNS") kept.append(bytes.substr(at, 12 + std::size_t(length)));
        at += 12 + std::size_t(length);
        if (type == "IEND") return kept;  // what follows it is no part of the image
    }
    kept.append(bytes.substr(at));  // a file cut short: the decoder says so
    return kept;
}

std::optional<ImageHeader> jpegHeader(std::string_view bytes, std::string& problem) {
    // Segments after SOI: FF, a marker, a 2-byte length that counts itself.
    std::size_t at = 2;
    while (at + 4 <= bytes.size()) {
        if (static_cast<std::uint8_t>(bytes[at]) != 0xFF) break;
        const std::uint8_t marker = static_cast<std::uint8_t>(bytes[at + 1]);
        if (marker == 0xFF) {  // fill bytes
            ++at;
            continue;
        }
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
            at += 2;
            continue;
        }
        const std::uint32_t length = bigEndian(bytes, at + 2, 2);
        const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (frame) {
            // Length, precision (1), height (2), width (2).
            if (at + 9 > bytes.size() || length < 7) break;
            return ImageHeader{ImageFileFormat::Jpeg, int(bigEndian(bytes, at + 7, 2)), int(bigEndian(bytes, at + 5, 2))};
        }
        if (length < 2) break;
        at += 2 + length;
    }
    problem = "is a JPEG without a frame header (SOF) phongd can read";
    return std::nullopt;
}

}  // namespace

std::optional<ImageHeader> readImageHeader(std::string_view bytes, std::string& problem) {
    if (bytes.size() >= 8 && bytes.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8)) return pngHeader(bytes, problem);
    if (bytes.size() >= 3 && bytes.substr(0, 3) == std::string_view("\xFF\xD8\xFF", 3)) return jpegHeader(bytes, problem);
    problem = "is neither a PNG nor a JPEG image";
    return std::nullopt;
}

void installImageDecoder(ImageDecoder decoder) { g_decoder.store(decoder); }

ImageDecoder installedImageDecoder() { return g_decoder.load(); }

std::optional<Texture> decodeTexture(std::string_view bytes, const Limits& limits, std::string& problem) {
    if (bytes.size() > limits.maxTextureBytes) {
        problem = "is " + std::to_string(bytes.size()) + " bytes: a texture file may have at most " +
                  std::to_string(limits.maxTextureBytes);
        return std::nullopt;
    }
    const std::optional<ImageHeader> header = readImageHeader(bytes, problem);
    if (!header) return std::nullopt;
    const long long pixels = static_cast<long long>(header->width) * header->height;
    if (header->width <= 0 || header->height <= 0 || pixels > limits.maxTexturePixels) {
        problem = "is an image of " + std::to_string(header->width) + " × " + std::to_string(header->height) +
                  " pixels: a texture may have 1 to " + std::to_string(limits.maxTexturePixels);
        return std::nullopt;
    }
    const ImageDecoder decoder = g_decoder.load();
    if (!decoder) {
        problem = "is an image, and this program has no image decoder installed";
        return std::nullopt;
    }
    std::optional<std::string> pixelChunks;
    if (header->format == ImageFileFormat::Png) {
        pixelChunks = pngPixelChunks(bytes, problem);
        if (!pixelChunks) return std::nullopt;
    }
    DecodedImage image;
    if (!decoder(pixelChunks ? std::string_view(*pixelChunks) : bytes, *header, image, problem)) return std::nullopt;
    // The decoder must give what the header said: the limits were checked on it.
    if (image.width != header->width || image.height != header->height ||
        image.rgb.size() != std::size_t(pixels) * 3) {
        problem = "decodes to another size than its header declares";
        return std::nullopt;
    }
    Texture texture;
    texture.width = image.width;
    texture.height = image.height;
    texture.texels.resize(image.rgb.size());
    for (std::size_t i = 0; i < image.rgb.size(); ++i) texture.texels[i] = srgbToLinear(image.rgb[i]);
    return texture;
}

}  // namespace phongd
