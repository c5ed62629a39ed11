// libphongd_oiio.so: what phongd asks of OpenImageIO, behind OiioPlugin.h's C
// interface. Every entry catches what OpenImageIO or the allocator throws.
#include "OiioPlugin.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

int fail(const std::string& message, char* error, size_t errorSize) {
    if (error && errorSize > 0) std::snprintf(error, errorSize, "%s", message.c_str());
    return 1;
}

// Runs `work`, turning any exception into a status and a message.
template <typename Work>
int guarded(Work&& work, char* error, size_t errorSize) {
    try {
        work();
        return 0;
    } catch (const std::exception& e) {
        return fail(e.what(), error, errorSize);
    } catch (...) {
        return fail("unknown failure in OpenImageIO", error, errorSize);
    }
}

int writeExr(const float* rgba, int width, int height, PhongdOiioSink sink, void* context, char* error,
             size_t errorSize) {
    return guarded(
        [&] {
            std::vector<unsigned char> bytes;
            OIIO::Filesystem::IOVecOutput proxy(bytes);
            auto output = OIIO::ImageOutput::create("exr");
            if (!output) throw std::runtime_error("OpenImageIO has no exr writer");
            OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
            spec.attribute("compression", "zip");
            output->set_ioproxy(&proxy);
            if (!output->open("frame.exr", spec)) throw std::runtime_error("OpenImageIO open: " + output->geterror());
            // RGB out of RGBA rows that are bottom-up: a negative y stride from the
            // last row, so neither the flip nor the alpha drop needs a copy.
            const OIIO::stride_t pixelStride = 4 * sizeof(float);
            const OIIO::stride_t rowStride = OIIO::stride_t(width) * pixelStride;
            const float* lastRow = rgba + std::size_t(height - 1) * width * 4;
            if (!output->write_image(OIIO::TypeDesc::FLOAT, lastRow, pixelStride, -rowStride)) {
                throw std::runtime_error("OpenImageIO write: " + output->geterror());
            }
            if (!output->close()) throw std::runtime_error("OpenImageIO close: " + output->geterror());
            sink(context, bytes.data(), bytes.size());
        },
        error, errorSize);
}

int compare(const float* a, const float* b, int width, int height, float failThreshold, float warnThreshold,
            PhongdOiioCompareResult* result, char* error, size_t errorSize) {
    return guarded(
        [&] {
            const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
            // ImageBuf wraps the caller's pixels without copying; it only reads them.
            const OIIO::ImageBuf bufferA(spec, const_cast<float*>(a));
            const OIIO::ImageBuf bufferB(spec, const_cast<float*>(b));
            const OIIO::ImageBufAlgo::CompareResults r =
                OIIO::ImageBufAlgo::compare(bufferA, bufferB, failThreshold, warnThreshold);
            *result = {r.meanerror, r.rms_error, r.maxerror, r.maxx, r.maxy, (long long)r.nwarn, (long long)r.nfail};
        },
        error, errorSize);
}

int decodeImage(const void* data, size_t size, const char* format, int width, int height, unsigned char* rgb,
                char* error, size_t errorSize) {
    return guarded(
        [&] {
            OIIO::Filesystem::IOMemReader proxy(data, size);
            // The format is named by the file name's extension; nothing is read from disk.
            const std::string name = std::string("texture.") + format;
            OIIO::ImageSpec config;
            OIIO::Filesystem::IOProxy* proxyPointer = &proxy;
            config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxyPointer);
            auto input = OIIO::ImageInput::create(name, false, &config, &proxy);
            if (!input) throw std::runtime_error("OpenImageIO has no reader for " + std::string(format));
            input->set_ioproxy(&proxy);
            OIIO::ImageSpec spec;
            if (!input->open(name, spec, config)) throw std::runtime_error("does not decode: " + input->geterror());
            // The header phongd checked must be the image decoded, or the limits meant nothing.
            if (spec.width != width || spec.height != height || spec.depth > 1 || spec.nchannels < 1) {
                throw std::runtime_error("decodes to another size than its header declares");
            }
            // Read in the file's own layout, every channel, into a buffer of the
            // image's size, then narrowed here. Not read_image: its
            // read_scanlines reads through a scratch buffer of at least 64 MB
            // whatever the image's size, which a text chunk naming
            // "tiff:RowsPerStrip" makes as large as it likes (3 GB for a 3 × 2 PNG
            // of 411 bytes: fuzz/corpus/textures), past every pixel limit.
            const int fileChannels = spec.nchannels;
            if (fileChannels > 4) throw std::runtime_error("has " + std::to_string(fileChannels) + " channels: a texture has 1 to 4");
            const OIIO::TypeDesc native = spec.format;
            if (native != OIIO::TypeDesc::UINT8 && native != OIIO::TypeDesc::UINT16) {
                throw std::runtime_error("has " + std::string(native.c_str()) + " channels: a texture has 8 or 16 bits a channel");
            }
            if (!spec.channelformats.empty()) throw std::runtime_error("has channels of several types");
            const std::size_t count = std::size_t(width) * std::size_t(height);
            std::vector<unsigned char> pixels(count * std::size_t(fileChannels) * native.size());
            if (!input->read_native_scanlines(0, 0, 0, height, 0, pixels.data())) {
                throw std::runtime_error("does not decode: " + input->geterror());
            }
            input->close();
            // RGB(A): its first three channels; grey (with alpha): its first, three times.
            const bool wide = native == OIIO::TypeDesc::UINT16;
            const auto* wideValues = reinterpret_cast<const unsigned short*>(pixels.data());
            for (std::size_t i = 0; i < count; ++i) {
                for (int c = 0; c < 3; ++c) {
                    const std::size_t at = i * std::size_t(fileChannels) + std::size_t(fileChannels >= 3 ? c : 0);
                    // 16 bits to 8 as OpenImageIO rounds: the nearest of 255 steps.
                    rgb[3 * i + std::size_t(c)] =
                        wide ? static_cast<unsigned char>((unsigned(wideValues[at]) * 255u + 32767u) / 65535u) : pixels[at];
                }
            }
        },
        error, errorSize);
}

const PhongdOiioApi kApi = {PHONGD_OIIO_API_VERSION, writeExr, compare, decodeImage};

}  // namespace

extern "C" __attribute__((visibility("default"))) const PhongdOiioApi* phongd_oiio_api(void) { return &kApi; }
