#pragma once
// A glTF metallic-roughness material in the illumination model's terms
// (docs/scene-format.md, "Materials", gives the mapping and its reasons).
#include "Scene.h"
#include "TinyGltf.h"

#include <optional>
#include <string>

namespace phongd {

// The material `index` of the model over phongd's defaults; a problem (plain
// words naming the field, "materials[2].…") where a factor is out of range.
// Textures are not read here (GltfTextures.h).
std::optional<std::string> mapGltfMaterial(const tinygltf::Model& model, int index, Material& material);

}  // namespace phongd
