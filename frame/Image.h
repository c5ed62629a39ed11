#pragma once
// A rendered frame as read back from GL: rows bottom-up (GL's order), four
// channels, either 8-bit (already round(255·I), the fast path for 8-bit linear
// PNG) or float (clamped linear I, for every other output and for comparisons).
#include <cstdint>
#include <vector>

namespace phongd {

struct Image {
    enum class Pixels { Rgba8, RgbaFloat };

    int width = 0;
    int height = 0;
    Pixels pixels = Pixels::Rgba8;
    std::vector<std::uint8_t> bytes;  // Rgba8
    std::vector<float> floats;        // RgbaFloat

    // Channel c of pixel (x, row) with row 0 at the TOP, as a linear value in [0, 1].
    float at(int x, int rowFromTop, int channel) const {
        const std::size_t index =
            (static_cast<std::size_t>(height - 1 - rowFromTop) * width + x) * 4 + channel;
        return pixels == Pixels::Rgba8 ? bytes[index] / 255.0f : floats[index];
    }
};

}  // namespace phongd
