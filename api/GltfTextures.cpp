#include "GltfTextures.h"

#include "TextureDecoding.h"

namespace phongd {

namespace {

TextureWrap wrapOf(int mode) {
    switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrap::MirroredRepeat;
    default: return TextureWrap::Repeat;
    }
}

}  // namespace

bool keepImageBytes(tinygltf::Image*, const int index, std::string*, std::string*, int, int, const unsigned char* data,
                    int size, void* bytes) {
    auto& images = *static_cast<GltfImageBytes*>(bytes);
    images[index].assign(reinterpret_cast<const char*>(data), static_cast<std::size_t>(std::max(size, 0)));
    return true;
}

std::shared_ptr<const Texture> GltfTextures::texture(int index, std::string& problem) {
    const std::string where = "textures[" + std::to_string(index) + "]";
    if (index < 0 || static_cast<std::size_t>(index) >= m_model.textures.size()) {
        problem = "texture " + std::to_string(index) + " does not exist";
        return nullptr;
    }
    if (const auto found = m_decoded.find(index); found != m_decoded.end()) return found->second;
    const tinygltf::Texture& source = m_model.textures[std::size_t(index)];
    if (source.source < 0 || static_cast<std::size_t>(source.source) >= m_model.images.size()) {
        problem = where + " has no image phongd can read (its source is missing, or in an extension)";
        return nullptr;
    }
    const std::string image = "images[" + std::to_string(source.source) + "]";
    const auto bytes = m_images.find(source.source);
    if (bytes == m_images.end() || bytes->second.empty()) {
        problem = image + " has no bytes";
        return nullptr;
    }
    std::string why;
    std::optional<Texture> decoded = decodeTexture(bytes->second, m_limits, why);
    if (!decoded) {
        problem = image + " " + why;
        return nullptr;
    }
    m_pixels += static_cast<long long>(decoded->width) * decoded->height;
    if (m_pixels > m_limits.maxTexturePixelsTotal) {
        problem = image + " takes the asset's textures past " + std::to_string(m_limits.maxTexturePixelsTotal) +
                  " pixels, the most one file's textures may have";
        return nullptr;
    }
    if (source.sampler >= 0) {
        if (static_cast<std::size_t>(source.sampler) >= m_model.samplers.size()) {
            problem = where + ": sampler " + std::to_string(source.sampler) + " does not exist";
            return nullptr;
        }
        const tinygltf::Sampler& sampler = m_model.samplers[std::size_t(source.sampler)];
        decoded->wrapU = wrapOf(sampler.wrapS);
        decoded->wrapV = wrapOf(sampler.wrapT);
        // Base level only (Texture.h): the magnification filter decides, linear where unset.
        decoded->filter = sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? TextureFilter::Nearest
                                                                                : TextureFilter::Linear;
    }
    auto texture = std::make_shared<const Texture>(std::move(*decoded));
    m_decoded.emplace(index, texture);
    return texture;
}

}  // namespace phongd
