#pragma once
// The boundary between phongd and its OpenImageIO plugin (libphongd_oiio.so).
//
// OpenImageIO brings some 250 shared libraries with it (OpenCV, FFmpeg, DCMTK,
// libheif …): loading them costs a process about 0.3 s on this machine, more
// than drawing and encoding a PNG frame, which needs none of them. So phongd
// does not link OpenImageIO; the few jobs that do need it (EXR output, image
// comparison, texture decoding) go through this plugin, which phongd
// loads at their first use (OpenImageIOPlugin.h).
//
// A plain C interface, so that no C++ exception or standard-library type
// crosses the dlopen boundary: errors come back as a status and a message.
#include <stddef.h>

extern "C" {

// Receives output bytes; may be called several times, in order.
typedef void (*PhongdOiioSink)(void* context, const void* data, size_t size);

// OpenImageIO's ImageBufAlgo::CompareResults, as doubles and counts.
struct PhongdOiioCompareResult {
    double meanError;
    double rmsError;
    double maxError;
    int maxX;
    int maxY;
    long long warned;  // values past warnThreshold
    long long failed;  // values past failThreshold
};

// Bumped whenever a member below changes; phongd refuses a plugin of another version.
#define PHONGD_OIIO_API_VERSION 3

struct PhongdOiioApi {
    int version;
    // EXR (zip compression) of an RGBA float frame whose rows are bottom-up;
    // alpha dropped. Returns 0, or non-zero with a message in `error`.
    int (*writeExr)(const float* rgba, int width, int height, PhongdOiioSink sink, void* context, char* error,
                    size_t errorSize);
    // Compares two RGB float images (rows top-down, 3 floats a pixel).
    int (*compare)(const float* a, const float* b, int width, int height, float failThreshold, float warnThreshold,
                   PhongdOiioCompareResult* result, char* error, size_t errorSize);
    // Decodes a PNG or JPEG file (format "png" or "jpeg") of the given size,
    // which the caller read from its header and checked, into rgb: width ×
    // height × 3 bytes, rows top-down, 8-bit as stored (grey repeated into
    // each channel). A file of another size, or that does not decode, fails.
    int (*decodeImage)(const void* data, size_t size, const char* format, int width, int height, unsigned char* rgb,
                       char* error, size_t errorSize);
};

// The one symbol the plugin exports.
const PhongdOiioApi* phongd_oiio_api(void);
typedef const PhongdOiioApi* (*PhongdOiioApiEntry)(void);
}
