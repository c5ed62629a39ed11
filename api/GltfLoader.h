#pragma once
// A glTF 2.0 asset (.glb, or .gltf JSON whose buffers are data: URIs) → one
// triangle mesh: every mesh node of the default scene, with its node
// transform applied, through tinygltf (Debian's libtinygltf-dev). Every count
// is checked against the limits before anything of that size is allocated.
#include "Limits.h"
#include "MeshFile.h"

#include <string_view>

namespace phongd {

// What one glTF JSON may cost to read (tinygltf's DOM and its own records),
// estimated before it is read: some 30,000 JSON objects, far more than any
// asset's scene description needs (its bulk is in buffers, which cost their size).
constexpr std::size_t kMaxGltfDescriptionBytes = std::size_t(64) << 20;

LoadedMesh loadGltf(std::string_view bytes, const Limits& limits);

}  // namespace phongd
