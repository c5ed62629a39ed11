#include "MaterialMapping.h"

#include <algorithm>
#include <cmath>

namespace phongd {

namespace {

// Dielectrics reflect about 4 % at normal incidence (glTF's BRDF, η = 1.5).
constexpr double kDielectricF0 = 0.04;

// A factor of KHR_materials_specular, or its default when absent.
std::optional<std::string> extensionNumber(const tinygltf::Value& extension, const char* key, const std::string& where,
                                           double& value) {
    if (!extension.Has(key)) return std::nullopt;
    const tinygltf::Value& v = extension.Get(key);
    if (!v.IsNumber()) return where + "." + key + " must be a number";
    value = v.GetNumberAsDouble();
    if (!(value >= 0.0 && value <= 1.0)) return where + "." + key + " must be in [0, 1]";
    return std::nullopt;
}

}  // namespace

std::optional<std::string> mapGltfMaterial(const tinygltf::Model& model, int index, Material& material) {
    const std::string where = "materials[" + std::to_string(index) + "]";
    const tinygltf::Material& source = model.materials[std::size_t(index)];
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() != 4) return where + ".pbrMetallicRoughness.baseColorFactor must have 4 numbers";
    Color base;
    for (int c = 0; c < 3; ++c) {
        if (!(pbr.baseColorFactor[c] >= 0.0 && pbr.baseColorFactor[c] <= 1.0)) {
            return where + ".pbrMetallicRoughness.baseColorFactor must be in [0, 1]";
        }
        base[c] = pbr.baseColorFactor[c];
    }
    const double metallic = pbr.metallicFactor, roughness = pbr.roughnessFactor;
    if (!(metallic >= 0.0 && metallic <= 1.0)) return where + ".pbrMetallicRoughness.metallicFactor must be in [0, 1]";
    if (!(roughness >= 0.0 && roughness <= 1.0)) return where + ".pbrMetallicRoughness.roughnessFactor must be in [0, 1]";

    // KHR_materials_specular scales the dielectric's F0 (colour, then strength).
    double specularFactor = 1.0;
    Color specularColorFactor(1.0);
    if (const auto found = source.extensions.find("KHR_materials_specular"); found != source.extensions.end()) {
        const std::string ext = where + ".extensions.KHR_materials_specular";
        if (auto bad = extensionNumber(found->second, "specularFactor", ext, specularFactor)) return bad;
        if (found->second.Has("specularColorFactor")) {
            const tinygltf::Value& colour = found->second.Get("specularColorFactor");
            if (!colour.IsArray() || colour.ArrayLen() != 3) return ext + ".specularColorFactor must have 3 numbers";
            for (int c = 0; c < 3; ++c) {
                const tinygltf::Value& channel = colour.Get(c);
                if (!channel.IsNumber()) return ext + ".specularColorFactor must have 3 numbers";
                specularColorFactor[c] = channel.GetNumberAsDouble();
                // Above 1 is allowed by the extension; the model's Os stops at 1 (below).
                if (!(specularColorFactor[c] >= 0.0 && std::isfinite(specularColorFactor[c]))) {
                    return ext + ".specularColorFactor must be finite numbers >= 0";
                }
            }
        }
    }

    // Diffuse: glTF's diffuse lobe is (1 − metallic)·baseColor/π; the model's
    // kd·Od·(N·L) is the same with the 1/π folded into the light (Il = π·E).
    material.color = base;
    material.kd = 1.0 - metallic;
    // Specular: F0 blends from the dielectric's towards the base colour with
    // metallic. glTF's α = roughness²; the Blinn exponent of the same lobe
    // width is n = 2/α² − 2 (Walter et al. 2007); the energy-normalised
    // Blinn-Phong lobe's peak, under the same π, is F0·(n + 8)/8.
    const Color dielectric = glm::min(kDielectricF0 * specularColorFactor, Color(1.0)) * specularFactor;
    const Color f0 = glm::mix(dielectric, base, metallic);
    const double alpha = std::max(roughness * roughness, 0.02);  // a mirror: n stops near 5000, not at ∞
    material.shininess = std::max(2.0 / (alpha * alpha) - 2.0, 0.0);
    const double peak = std::max({f0.r, f0.g, f0.b});
    material.ks = std::min(1.0, peak * (material.shininess + 8.0) / 8.0);
    material.specularColor = peak > 0.0 ? f0 / peak : Color(1.0);
    // glTF has no ambient term (its ambient is image-based light): ka keeps
    // phongd's default, and the alpha, emission and occlusion have no term.
    return std::nullopt;
}

}  // namespace phongd
