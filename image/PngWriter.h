#pragma once
// A PNG writer of its own for the frames phongd serves: RGB, 8 or 16 bits a
// sample, one zlib stream compressed by libdeflate in a single call. It exists
// for speed and size: the general path (OpenImageIO → libpng → zlib) took
// 2.21 ms of CPU for 37.5 kB on the textbook frame, this one 1.40 ms for
// 26.9 kB (docs/scene-format.md).
#include <cstdint>
#include <vector>

namespace phongd {

// The per-row PNG filters this writer offers (PNG's filter type byte); one
// filter serves every row. Average and Paeth are not offered: they were not
// measured, and they take more work per byte than these three.
enum class PngFilter : std::uint8_t { None = 0, Sub = 1, Up = 2 };

// The defaults are what phongd serves: Sub at libdeflate level 2, the fastest
// of all the pairs below and smaller than level 1. Measured on the textbook
// frame (512×512 RGB, 787 kB filtered) with BM_PngWriterSettings in
// bench/RenderBench.cpp, 30 randomly interleaved repetitions, median CPU ms
// (wall-clock medians ran ~1.45× higher: the 2-core machine was shared) / bytes:
//
//   level |  None            |  Sub             |  Up
//     1   | 2.08 ms  47,807  | 2.02 ms  28,484  | 2.17 ms  32,822
//     2   | 1.54 ms  31,395  | 1.42 ms  26,868  | 1.54 ms  28,369
//     3   | 1.57 ms  30,351  | 1.48 ms  26,302  | 1.64 ms  27,700
//     4   | 1.67 ms  27,537  | 1.68 ms  24,092  | 1.90 ms  25,999
//     5   | 1.86 ms  27,142  | 1.87 ms  23,855  | 2.14 ms  25,562
//     6   | 2.37 ms  25,705  | 3.04 ms  22,480  | 3.54 ms  24,807
//
// Sub is the smallest at every level, the fastest at levels 1-3 and level
// with None at 4-5. libdeflate's level 1 loses to its level 2 on both time
// and bytes on these frames, so 1 is no "fastest" here. Level 3 saves 2 % of
// the bytes for 4 % more time, level 4 10 % for 18 %; a frame's draw costs
// ~5 ms, so the encode is kept at the fast end. Of the 1.42 ms, 0.25-0.3 ms
// is the flip, alpha drop, filter and checksums (level 0, stored, takes that
// long).
// What the samples mean, told to decoders by the file's colour chunks, so
// that a viewer shows a linear file as linear instead of taking it for sRGB:
// both carry cHRM with the sRGB (Rec. 709) primaries and D65 white, phongd's
// RGB; Linear adds gAMA 1.0, Srgb adds the sRGB chunk and its gAMA 1/2.2.
enum class PngColourSpace { Linear, Srgb };

struct PngSettings {
    PngFilter filter = PngFilter::Sub;
    int level = 2;  // libdeflate's level, 0 (stored) to 12
    PngColourSpace colourSpace = PngColourSpace::Linear;
};

// Writes an RGB PNG from an RGBA buffer whose rows are bottom-up, as GL reads
// them back: the last row of the buffer becomes the first row of the file and
// alpha is dropped (every pixel phongd renders is opaque). The buffer holds
// width × height × 4 samples. Safe to call from any thread: each thread keeps
// its own compressor. Throws std::invalid_argument for an empty image or a
// level outside [0, 12], std::length_error for an image too large for one PNG
// chunk, std::bad_alloc when libdeflate cannot allocate.
std::vector<std::uint8_t> writePng(const std::uint8_t* rgba, int width, int height, const PngSettings& settings = {});
std::vector<std::uint8_t> writePng(const std::uint16_t* rgba, int width, int height,
                                   const PngSettings& settings = {});

}  // namespace phongd
