#pragma once
// Decodes PNG or EXR bytes with OpenImageIO, for tests that check what a
// client would receive.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <string>
#include <vector>

namespace phongd::test {

struct DecodedImage {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;  // rows top-down, spec.nchannels per pixel, in [0, 1] for integer formats
    bool ok = false;

    float at(int x, int row, int channel) const {
        return pixels[(static_cast<std::size_t>(row) * spec.width + x) * spec.nchannels + channel];
    }
};

inline DecodedImage decodeImage(const void* data, std::size_t size, const std::string& extension) {
    DecodedImage decoded;
    OIIO::Filesystem::IOMemReader reader(const_cast<void*>(data), size);
    auto input = OIIO::ImageInput::open("image." + extension, nullptr, &reader);
    if (!input) return decoded;
    decoded.spec = input->spec();
    decoded.pixels.resize(decoded.spec.image_pixels() * decoded.spec.nchannels);
    decoded.ok = input->read_image(0, 0, 0, decoded.spec.nchannels, OIIO::TypeDesc::FLOAT, decoded.pixels.data());
    return decoded;
}

}  // namespace phongd::test
