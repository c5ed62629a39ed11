#include "Texture.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace phongd {

int wrapTexelIndex(long long i, int n, TextureWrap wrap) {
    const long long size = n;
    auto modulo = [](long long a, long long m) { return ((a % m) + m) % m; };
    switch (wrap) {
    case TextureWrap::Repeat: return int(modulo(i, size));
    case TextureWrap::ClampToEdge: return int(std::clamp(i, 0LL, size - 1));
    default: {
        const long long a = modulo(i, 2 * size) - size;
        const long long mirror = a >= 0 ? a : -(1 + a);
        return int(size - 1 - mirror);
    }
    }
}

glm::dvec3 sampleTexture(const Texture& texture, glm::dvec2 uv) {
    const int w = texture.width, h = texture.height;
    auto texel = [&](long long i, long long j) {
        const std::size_t at =
            3 * (std::size_t(wrapTexelIndex(j, h, texture.wrapV)) * std::size_t(w) + std::size_t(wrapTexelIndex(i, w, texture.wrapU)));
        return glm::dvec3(texture.texels[at], texture.texels[at + 1], texture.texels[at + 2]);
    };
    // A coordinate past ±2⁶⁰ texels has no meaningful texel; it stays an integer.
    auto index = [](double x) { return static_cast<long long>(std::clamp(std::floor(x), -1e18, 1e18)); };
    if (texture.filter == TextureFilter::Nearest) return texel(index(uv.x * w), index(uv.y * h));
    const double x = uv.x * w - 0.5, y = uv.y * h - 0.5;
    const long long i = index(x), j = index(y);
    const double fx = x - std::floor(x), fy = y - std::floor(y);
    return (1.0 - fy) * ((1.0 - fx) * texel(i, j) + fx * texel(i + 1, j)) +
           fy * ((1.0 - fx) * texel(i, j + 1) + fx * texel(i + 1, j + 1));
}

float srgbToLinear(std::uint8_t value) {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const double c = i / 255.0;
            t[std::size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
        }
        return t;
    }();
    return table[value];
}

}  // namespace phongd
