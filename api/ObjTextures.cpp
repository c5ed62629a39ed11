#include "ObjTextures.h"

#include "TextureDecoding.h"

namespace phongd {

std::shared_ptr<const Texture> ObjTextures::texture(const std::string& name, std::string_view bytes,
                                                    std::string& problem) {
    if (const auto found = m_decoded.find(name); found != m_decoded.end()) return found->second;
    std::string why;
    std::optional<Texture> decoded = decodeTexture(bytes, m_limits, why);
    if (!decoded) {
        problem = why;
        return nullptr;
    }
    m_pixels += static_cast<long long>(decoded->width) * decoded->height;
    if (m_pixels > m_limits.maxTexturePixelsTotal) {
        problem = "takes the OBJ's textures past " + std::to_string(m_limits.maxTexturePixelsTotal) +
                  " pixels, the most one file's textures may have";
        return nullptr;
    }
    decoded->wrapU = decoded->wrapV = TextureWrap::Repeat;
    decoded->filter = TextureFilter::Linear;
    auto texture = std::make_shared<const Texture>(std::move(*decoded));
    m_decoded.emplace(name, texture);
    return texture;
}

}  // namespace phongd
