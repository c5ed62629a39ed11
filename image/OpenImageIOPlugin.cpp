#include "OpenImageIOPlugin.h"

#include "TextureDecoding.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <stdexcept>

#ifndef PHONGD_BUILD_OIIO_PLUGIN
#error "PHONGD_BUILD_OIIO_PLUGIN must name the plugin in the build tree"
#endif

namespace phongd {

namespace {

constexpr const char* kPluginFile = "libphongd_oiio.so";

std::string executableDirectory() {
    char path[PATH_MAX];
    const ssize_t length = readlink("/proc/self/exe", path, sizeof path - 1);
    if (length <= 0) return {};
    const std::string executable(path, std::size_t(length));
    return executable.substr(0, executable.find_last_of('/'));
}

std::vector<std::string> candidates() {
    std::vector<std::string> paths;
    if (const char* named = std::getenv("PHONGD_OIIO_PLUGIN"); named && *named) paths.emplace_back(named);
    const std::string directory = executableDirectory();
    if (!directory.empty()) {
        paths.push_back(directory + "/" + kPluginFile);
        paths.push_back(directory + "/../lib/phongd/" + kPluginFile);
    }
    paths.emplace_back(PHONGD_BUILD_OIIO_PLUGIN);
    return paths;
}

// The plugin's table, loaded once; never unloaded (OpenImageIO keeps threads
// and caches that outlive any one call).
const PhongdOiioApi& plugin() {
    static const PhongdOiioApi* const api = [] {
        std::string tried;
        for (const std::string& path : candidates()) {
            void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!handle) {
                tried += "\n  " + path + ": " + dlerror();
                continue;
            }
            auto entry = reinterpret_cast<PhongdOiioApiEntry>(dlsym(handle, "phongd_oiio_api"));
            const PhongdOiioApi* table = entry ? entry() : nullptr;
            if (table && table->version == PHONGD_OIIO_API_VERSION) return table;
            tried += "\n  " + path + ": not a phongd OpenImageIO plugin of version " +
                     std::to_string(PHONGD_OIIO_API_VERSION);
            dlclose(handle);
        }
        // Not cached as a failure: nothing here changes between calls, but a
        // throwing initialiser is simply tried again by the next call.
        throw std::runtime_error(std::string("cannot load ") + kPluginFile + " (EXR output and image comparison need it):" +
                                 tried);
    }();
    return *api;
}

void appendToVector(void* context, const void* data, size_t size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

void check(int status, const char* error) {
    if (status != 0) throw std::runtime_error(error);
}

// api/TextureDecoding.h's ImageDecoder: answers, never throws.
bool decodeImage(std::string_view bytes, const ImageHeader& header, DecodedImage& image, std::string& problem) {
    try {
        image.width = header.width;
        image.height = header.height;
        image.rgb.assign(std::size_t(header.width) * std::size_t(header.height) * 3, 0);
        char error[512] = {};
        const char* format = header.format == ImageFileFormat::Png ? "png" : "jpeg";
        if (plugin().decodeImage(bytes.data(), bytes.size(), format, header.width, header.height, image.rgb.data(),
                                 error, sizeof error) != 0) {
            problem = std::string("is an image that ") + error;
            return false;
        }
        return true;
    } catch (const std::exception&) {
        problem = "is an image, and this program cannot decode images (its OpenImageIO plugin is missing)";
        return false;
    }
}

}  // namespace

void installTextureDecoder() { installImageDecoder(&decodeImage); }

std::vector<std::uint8_t> writeExrWithOpenImageIO(const float* rgba, int width, int height) {
    std::vector<std::uint8_t> bytes;
    char error[512] = {};
    check(plugin().writeExr(rgba, width, height, appendToVector, &bytes, error, sizeof error), error);
    return bytes;
}

PhongdOiioCompareResult compareWithOpenImageIO(const float* a, const float* b, int width, int height,
                                               float failThreshold, float warnThreshold) {
    PhongdOiioCompareResult result{};
    char error[512] = {};
    check(plugin().compare(a, b, width, height, failThreshold, warnThreshold, &result, error, sizeof error), error);
    return result;
}

}  // namespace phongd
