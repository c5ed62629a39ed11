#pragma once
// Image files made by the tests: PNG and JPEG bytes, encoded by OpenImageIO
// (what phongd decodes with, through its plugin).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace phongd::test {

// pixels: width × height × channels values of `type`, rows top-down; format
// "png" or "jpeg"; each text attribute is written as the format keeps it (a
// PNG: a tEXt chunk).
inline std::string encodeRawImage(const void* pixels, int width, int height, int channels, OIIO::TypeDesc type,
                                  const char* format,
                                  const std::vector<std::pair<std::string, std::string>>& text = {}) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput proxy(bytes);
    const std::string name = std::string("texture.") + format;
    auto output = OIIO::ImageOutput::create(name);
    OIIO::ImageSpec spec(width, height, channels, type);
    if (std::string(format) == "jpeg") spec.attribute("Compression", "jpeg:100");
    for (const auto& [key, value] : text) spec.attribute(key, value);
    output->set_ioproxy(&proxy);
    output->open(name, spec);
    output->write_image(type, pixels);
    output->close();
    return std::string(bytes.begin(), bytes.end());
}

// rgb: width × height × 3 bytes, rows top-down; format "png" or "jpeg".
inline std::string encodeImage(const std::vector<std::uint8_t>& rgb, int width, int height, const char* format = "png",
                               const std::vector<std::pair<std::string, std::string>>& text = {}) {
    return encodeRawImage(rgb.data(), width, height, 3, OIIO::TypeDesc::UINT8, format, text);
}

// A 4 × 4 texture of 16 distinct colours: texel (i, j) is (60·i + 10, 60·j + 10, 200 − 40·(i ^ j)).
inline std::vector<std::uint8_t> distinctTexels() {
    std::vector<std::uint8_t> rgb;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            rgb.push_back(std::uint8_t(60 * i + 10));
            rgb.push_back(std::uint8_t(60 * j + 10));
            rgb.push_back(std::uint8_t(200 - 40 * (i ^ j)));
        }
    }
    return rgb;
}

}  // namespace phongd::test
