// libFuzzer target: any bytes as a texture file (api/TextureDecoding.h): the
// header reader, the limits checked from it, and OpenImageIO's PNG and JPEG
// readers behind phongd's decoder interface, with the checks phongd makes of
// what they return. Built with clang, ASan and UBSan by fuzz/CMakeLists.txt
// (OpenImageIO itself is Debian's, not instrumented); run by ctest as
// TextureDecodingLibFuzzer for a bounded time (fuzz/run_fuzzer.sh).
#include "TextureDecoding.h"
#include "oiio/OiioPlugin.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

// The plugin's entry, linked in directly: the same code phongd dlopens.
extern "C" const PhongdOiioApi* phongd_oiio_api(void);

namespace {

bool decode(std::string_view bytes, const phongd::ImageHeader& header, phongd::DecodedImage& image,
            std::string& problem) {
    image.width = header.width;
    image.height = header.height;
    image.rgb.assign(std::size_t(header.width) * std::size_t(header.height) * 3, 0);
    char error[512] = {};
    const char* format = header.format == phongd::ImageFileFormat::Png ? "png" : "jpeg";
    if (phongd_oiio_api()->decodeImage(bytes.data(), bytes.size(), format, header.width, header.height,
                                       image.rgb.data(), error, sizeof error) != 0) {
        problem = error;
        return false;
    }
    return true;
}

}  // namespace

// Leak checking off for this target only: OpenImageIO 2.4 leaks a few dozen
// bytes (a std::string, inside its PNG reader) on PNGs whose text chunks the
// fuzzer has mutated, in Debian's uninstrumented library, which phongd cannot
// fix; every other finding (ASan, UBSan, the traps below) still fails the run.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    phongd::installImageDecoder(&decode);
    phongd::Limits limits;
    limits.maxTexturePixels = 1 << 20;  // a fuzzer's header may ask for anything: keep each decode small
    std::string problem;
    const std::optional<phongd::Texture> texture =
        phongd::decodeTexture(std::string_view(reinterpret_cast<const char*>(data), size), limits, problem);
    if (texture) {
        // A texture that decodes is whole: its declared size, linear texels in [0, 1].
        if (texture->width <= 0 || texture->height <= 0 ||
            texture->texels.size() != std::size_t(texture->width) * std::size_t(texture->height) * 3) {
            __builtin_trap();
        }
        for (float t : texture->texels) {
            if (!(t >= 0.0f && t <= 1.0f)) __builtin_trap();
        }
    } else if (problem.empty()) {
        __builtin_trap();  // a refusal always says why
    }
    return 0;
}
