#pragma once
// A base-colour texture, and how a renderer reads it: the specification both
// renderers follow. The GL path sets its sampler to these rules
// (gl/GpuTexture.cpp); the reference calls sampleTexture(). A test
// draws one against the other (tests/TextureGLTest.cpp).
//
// The rules are GL's, for the base level alone (no mipmaps):
// - texel (i, j) covers u in [i/w, (i+1)/w), v in [j/h, (j+1)/h); its centre is
//   ((i + ½)/w, (j + ½)/h); row j = 0 is the image's first (top) row, at v = 0;
// - Nearest: the texel (⌊u·w⌋, ⌊v·h⌋), each index wrapped;
// - Linear: x = u·w − ½, y = v·h − ½; the four texels (⌊x⌋ or ⌊x⌋+1, ⌊y⌋ or
//   ⌊y⌋+1), each index wrapped, weighted bilinearly by the fractions of x, y;
// - an index i of a size n wraps by Repeat: i mod n; ClampToEdge: clamp to
//   [0, n−1]; MirroredRepeat: (n−1) − mirror((i mod 2n) − n), where
//   mirror(a) = a for a ≥ 0, −(1 + a) otherwise.
// Texels are linear RGB (the files' 8-bit sRGB values through the sRGB curve),
// so filtering and the illumination equation both work in linear intensity.
#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace phongd {

enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter { Nearest, Linear };

struct Texture {
    int width = 0;
    int height = 0;
    std::vector<float> texels;  // linear R, G, B per texel, row by row from v = 0
    TextureWrap wrapU = TextureWrap::Repeat;
    TextureWrap wrapV = TextureWrap::Repeat;
    TextureFilter filter = TextureFilter::Linear;
};

// The texel index i of a size n, wrapped by the rule.
int wrapTexelIndex(long long i, int n, TextureWrap wrap);

// The texture's linear RGB at (u, v) by the rules above.
glm::dvec3 sampleTexture(const Texture& texture, glm::dvec2 uv);

// An 8-bit sRGB value in linear intensity (IEC 61966-2-1's exact curve).
float srgbToLinear(std::uint8_t value);

}  // namespace phongd
