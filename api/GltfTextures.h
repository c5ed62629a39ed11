#pragma once
// A glTF asset's base-colour textures: its images' bytes as tinygltf found
// them (kept, not decoded, by keepImageBytes), decoded only where a material
// uses them, each glTF texture once, its sampler mapped to Texture.h's rules.
#include "Limits.h"
#include "Texture.h"
#include "TinyGltf.h"

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace phongd {

// images[i]'s encoded bytes, by i.
using GltfImageBytes = std::map<int, std::string>;

// tinygltf's image loader: keeps each image's bytes in the GltfImageBytes
// that `bytes` points to; decodes nothing.
bool keepImageBytes(tinygltf::Image* image, const int index, std::string* error, std::string* warning, int, int,
                    const unsigned char* data, int size, void* bytes);

class GltfTextures {
public:
    GltfTextures(const tinygltf::Model& model, const GltfImageBytes& images, const Limits& limits)
        : m_model(model), m_images(images), m_limits(limits) {}

    // textures[index] as a Texture; nullptr with `problem` set (plain words,
    // naming the texture or image) where it cannot be read.
    std::shared_ptr<const Texture> texture(int index, std::string& problem);

private:
    const tinygltf::Model& m_model;
    const GltfImageBytes& m_images;
    const Limits& m_limits;
    std::map<int, std::shared_ptr<const Texture>> m_decoded;
    long long m_pixels = 0;  // over every texture decoded from the asset
};

}  // namespace phongd
