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
            const int channels = spec.nchannels >= 3 ? 3 : 1;  // RGB(A), or grey (with alpha)
            std::vector<unsigned char> pixels(std::size_t(width) * std::size_t(height) * std::size_t(channels));
            if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) {
                throw std::runtime_error("does not decode: " + input->geterror());
            }
            input->close();
            const std::size_t count = std::size_t(width) * std::size_t(height);
            for (std::size_t i = 0; i < count; ++i) {
                for (int c = 0; c < 3; ++c) rgb[3 * i + std::size_t(c)] = pixels[i * std::size_t(channels) + std::size_t(channels == 3 ? c : 0)];
            }
        },
        error, errorSize);
}

const PhongdOiioApi kApi = {PHONGD_OIIO_API_VERSION, writeExr, compare, decodeImage};

}  // namespace

extern "C" __attribute__((visibility("default"))) const PhongdOiioApi* phongd_oiio_api(void) { return &kApi; }
