#include "PngWriter.h"

#include <libdeflate.h>

#include <array>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace phongd {

namespace {

constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::uint8_t kColorTypeRgb = 2;
constexpr int kMaxLevel = 12;  // libdeflate's slowest level
// PNG limits a chunk's length, and an image's width and height, to 2^31 − 1.
constexpr std::size_t kMaxChunkLength = 0x7fffffff;

// Scratch memory that the writer overwrites entirely: new[] without (), so no
// megabyte-sized zero fill precedes the real writes.
using ScratchBytes = std::unique_ptr<std::uint8_t[]>;
ScratchBytes allocateScratch(std::size_t size) { return ScratchBytes(new std::uint8_t[size]); }

void storeBigEndian32(std::uint8_t* at, std::uint32_t value) {
    at[0] = static_cast<std::uint8_t>(value >> 24);
    at[1] = static_cast<std::uint8_t>(value >> 16);
    at[2] = static_cast<std::uint8_t>(value >> 8);
    at[3] = static_cast<std::uint8_t>(value);
}

void appendBigEndian32(std::vector<std::uint8_t>& out, std::uint32_t value) {
    std::uint8_t bytes[4];
    storeBigEndian32(bytes, value);
    out.insert(out.end(), bytes, bytes + 4);
}

// One chunk: length, four-letter type, data, and the CRC-32 of type and data.
void appendChunk(std::vector<std::uint8_t>& png, const char* type, const std::uint8_t* data, std::size_t length);

// cHRM, gAMA and (for sRGB) sRGB, before IDAT as PNG requires (PNG §11.3).
// Values are ×100000: gAMA is the file's encoding exponent (1/2.2 for sRGB,
// as the PNG spec asks beside an sRGB chunk, 1.0 for linear).
void appendColourChunks(std::vector<std::uint8_t>& png, PngColourSpace colourSpace) {
    const std::uint32_t chromaticities[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
    std::uint8_t chrm[32];
    for (int i = 0; i < 8; ++i) storeBigEndian32(chrm + 4 * i, chromaticities[i]);
    std::uint8_t gama[4];
    storeBigEndian32(gama, colourSpace == PngColourSpace::Srgb ? 45455u : 100000u);
    if (colourSpace == PngColourSpace::Srgb) {
        const std::uint8_t renderingIntent = 0;  // perceptual
        appendChunk(png, "sRGB", &renderingIntent, 1);
    }
    appendChunk(png, "gAMA", gama, sizeof gama);
    appendChunk(png, "cHRM", chrm, sizeof chrm);
}

void appendChunk(std::vector<std::uint8_t>& out, const char* type, const std::uint8_t* data, std::size_t length) {
    appendBigEndian32(out, static_cast<std::uint32_t>(length));
    const std::size_t typeStart = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + length);
    appendBigEndian32(out, libdeflate_crc32(0, out.data() + typeStart, 4 + length));
}

// libdeflate compressors, one per level, allocated on a thread's first use of
// that level and kept until the thread ends. Allocating one costs more than
// compressing a small frame (it sets up hash tables of several hundred kB),
// and one compressor must not be shared between threads: the server encodes
// on every render worker at once.
class ThreadCompressors {
public:
    ThreadCompressors() = default;
    ThreadCompressors(const ThreadCompressors&) = delete;
    ThreadCompressors& operator=(const ThreadCompressors&) = delete;
    ~ThreadCompressors() {
        for (libdeflate_compressor* compressor : m_byLevel) libdeflate_free_compressor(compressor);
    }

    libdeflate_compressor* forLevel(int level) {
        libdeflate_compressor*& slot = m_byLevel[static_cast<std::size_t>(level)];
        if (!slot) slot = libdeflate_alloc_compressor(level);
        if (!slot) throw std::bad_alloc();
        return slot;
    }

private:
    std::array<libdeflate_compressor*, kMaxLevel + 1> m_byLevel{};
};

libdeflate_compressor* threadCompressor(int level) {
    thread_local ThreadCompressors compressors;
    return compressors.forLevel(level);
}

// One row of RGB samples as PNG stores them (big-endian, alpha dropped).
void unpackRow(const std::uint8_t* rgba, int width, std::uint8_t* rgb) {
    for (int x = 0; x < width; ++x, rgba += 4, rgb += 3) {
        rgb[0] = rgba[0];
        rgb[1] = rgba[1];
        rgb[2] = rgba[2];
    }
}

void unpackRow(const std::uint16_t* rgba, int width, std::uint8_t* rgb) {
    for (int x = 0; x < width; ++x, rgba += 4, rgb += 6) {
        for (int channel = 0; channel < 3; ++channel) {
            rgb[2 * channel] = static_cast<std::uint8_t>(rgba[channel] >> 8);
            rgb[2 * channel + 1] = static_cast<std::uint8_t>(rgba[channel] & 0xff);
        }
    }
}

// PNG's filters work on bytes, whatever the bit depth: Sub subtracts the byte
// one pixel to the left, Up the byte above (zero left of the first pixel and
// above the first row), both modulo 256.
void filterRow(PngFilter filter, const std::uint8_t* row, const std::uint8_t* rowAbove, std::size_t length,
               std::size_t bytesPerPixel, std::uint8_t* filtered) {
    switch (filter) {
        case PngFilter::None:
            std::memcpy(filtered, row, length);
            return;
        case PngFilter::Sub:
            std::memcpy(filtered, row, bytesPerPixel);
            for (std::size_t i = bytesPerPixel; i < length; ++i) {
                filtered[i] = static_cast<std::uint8_t>(row[i] - row[i - bytesPerPixel]);
            }
            return;
        case PngFilter::Up:
            for (std::size_t i = 0; i < length; ++i) filtered[i] = static_cast<std::uint8_t>(row[i] - rowAbove[i]);
            return;
    }
    throw std::invalid_argument("unknown PNG filter " + std::to_string(int(filter)));
}

template <typename Sample>
std::vector<std::uint8_t> writeRgbPng(const Sample* rgba, int width, int height, const PngSettings& settings) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("a PNG needs at least one pixel");
    if (settings.level < 0 || settings.level > kMaxLevel) {
        throw std::invalid_argument("libdeflate level " + std::to_string(settings.level) + " is outside [0, 12]");
    }
    constexpr std::size_t bytesPerSample = sizeof(Sample);
    constexpr std::size_t bytesPerPixel = 3 * bytesPerSample;
    const std::size_t rowLength = std::size_t(width) * bytesPerPixel;
    const std::size_t filteredRowLength = 1 + rowLength;  // the filter type byte first
    const std::size_t filteredLength = filteredRowLength * std::size_t(height);

    // Filtered scanlines, top row first. Two unfiltered rows are kept so that
    // Up can see the row above; they start as zeros, which PNG assumes above
    // the first row.
    ScratchBytes filtered = allocateScratch(filteredLength);
    std::vector<std::uint8_t> row(rowLength, 0);
    std::vector<std::uint8_t> rowAbove(rowLength, 0);
    for (int y = 0; y < height; ++y) {
        const Sample* source = rgba + std::size_t(height - 1 - y) * std::size_t(width) * 4;  // bottom-up buffer
        std::uint8_t* target = filtered.get() + std::size_t(y) * filteredRowLength;
        unpackRow(source, width, row.data());
        target[0] = static_cast<std::uint8_t>(settings.filter);
        filterRow(settings.filter, row.data(), rowAbove.data(), rowLength, bytesPerPixel, target + 1);
        std::swap(row, rowAbove);
    }

    libdeflate_compressor* compressor = threadCompressor(settings.level);
    const std::size_t bound = libdeflate_zlib_compress_bound(compressor, filteredLength);
    ScratchBytes zlibStream = allocateScratch(bound);
    const std::size_t zlibLength =
        libdeflate_zlib_compress(compressor, filtered.get(), filteredLength, zlibStream.get(), bound);
    // The bound is libdeflate's own worst case, so 0 ("did not fit") would be its bug.
    if (zlibLength == 0) throw std::logic_error("libdeflate overran its own bound");
    if (zlibLength > kMaxChunkLength) throw std::length_error("the frame does not fit one PNG IDAT chunk");

    std::uint8_t header[13];
    storeBigEndian32(header, static_cast<std::uint32_t>(width));
    storeBigEndian32(header + 4, static_cast<std::uint32_t>(height));
    header[8] = static_cast<std::uint8_t>(8 * bytesPerSample);  // bit depth
    header[9] = kColorTypeRgb;
    header[10] = 0;  // compression method: zlib
    header[11] = 0;  // filter method: the five per-row filters
    header[12] = 0;  // no interlace

    // Each chunk adds 12 bytes (length, type, CRC) around its data.
    std::vector<std::uint8_t> png;
    png.reserve(sizeof kPngSignature + (12 + sizeof header) + (12 + zlibLength) + 12);
    png.insert(png.end(), kPngSignature, kPngSignature + sizeof kPngSignature);
    appendChunk(png, "IHDR", header, sizeof header);
    appendColourChunks(png, settings.colourSpace);
    appendChunk(png, "IDAT", zlibStream.get(), zlibLength);
    appendChunk(png, "IEND", nullptr, 0);
    return png;
}

}  // namespace

std::vector<std::uint8_t> writePng(const std::uint8_t* rgba, int width, int height, const PngSettings& settings) {
    return writeRgbPng(rgba, width, height, settings);
}

std::vector<std::uint8_t> writePng(const std::uint16_t* rgba, int width, int height, const PngSettings& settings) {
    return writeRgbPng(rgba, width, height, settings);
}

}  // namespace phongd
