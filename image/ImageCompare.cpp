#include "ImageCompare.h"

#include "OpenImageIOPlugin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace phongd {

namespace {

// RGB floats, rows top-down, from either kind of frame.
std::vector<float> topDownRgb(const Image& image) {
    std::vector<float> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
    for (int row = 0; row < image.height; ++row) {
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                rgb[(static_cast<std::size_t>(row) * image.width + x) * 3 + c] = image.at(x, row, c);
            }
        }
    }
    return rgb;
}

}  // namespace

CompareMetrics compareImages(const Image& test, const Image& reference, const std::vector<bool>* excluded) {
    if (test.width != reference.width || test.height != reference.height) {
        throw std::invalid_argument("compareImages: the images differ in size");
    }
    std::vector<float> a = topDownRgb(test);
    const std::vector<float> b = topDownRgb(reference);
    const long long total = static_cast<long long>(test.width) * test.height;
    long long compared = total;
    if (excluded) {
        // An excluded pixel takes the reference's value: it adds no error, and
        // the sums are rescaled to the pixels that remain.
        for (long long i = 0; i < total; ++i) {
            if ((*excluded)[static_cast<std::size_t>(i)]) {
                for (int c = 0; c < 3; ++c) a[static_cast<std::size_t>(i) * 3 + c] = b[static_cast<std::size_t>(i) * 3 + c];
                --compared;
            }
        }
    }
    // Warn past 1/255, fail past 4/255: one pass counts both (a failure is a warning too).
    const PhongdOiioCompareResult r =
        compareWithOpenImageIO(a.data(), b.data(), test.width, test.height, 4.0f / 255.0f, 1.0f / 255.0f);

    CompareMetrics m;
    m.pixels = compared;
    if (compared == 0) return m;
    const double scale = double(total) / double(compared);
    m.maxError = r.maxError;
    m.meanError = r.meanError * scale;
    m.rmsError = std::sqrt(r.rmsError * r.rmsError * scale);
    m.psnr = m.rmsError > 0.0 ? 20.0 * std::log10(1.0 / m.rmsError) : std::numeric_limits<double>::infinity();
    m.fractionOver1 = double(r.warned) / double(compared);
    m.fractionOver4 = double(r.failed) / double(compared);
    m.worstX = r.maxX;
    m.worstRow = r.maxY;
    return m;
}

Image errorHeatmap(const Image& test, const Image& reference, double fullScale) {
    Image map;
    map.width = test.width;
    map.height = test.height;
    map.pixels = Image::Pixels::Rgba8;
    map.bytes.resize(static_cast<std::size_t>(map.width) * map.height * 4);
    for (int row = 0; row < map.height; ++row) {
        for (int x = 0; x < map.width; ++x) {
            double error = 0.0;
            for (int c = 0; c < 3; ++c) error = std::max(error, double(std::fabs(test.at(x, row, c) - reference.at(x, row, c))));
            // Black → red → yellow → white over [0, fullScale].
            const double v = std::clamp(error / fullScale, 0.0, 1.0) * 3.0;
            const double rgb[3] = {std::min(v, 1.0), std::clamp(v - 1.0, 0.0, 1.0), std::clamp(v - 2.0, 0.0, 1.0)};
            std::uint8_t* p = &map.bytes[(static_cast<std::size_t>(map.height - 1 - row) * map.width + x) * 4];
            for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(std::lround(255.0 * rgb[c]));
            p[3] = 255;
        }
    }
    return map;
}

}  // namespace phongd
