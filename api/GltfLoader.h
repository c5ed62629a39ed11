#pragma once
// A glTF 2.0 asset (.glb, or .gltf JSON) → one triangle mesh: every mesh node
// of the default scene, with its node transform applied, through tinygltf
// (Debian's libtinygltf-dev). Every count is checked against the limits before
// anything of that size is allocated. A buffer or image uri is a data: URI or
// names a file of the scene's file set (FileSet.h), never one on disk.
#include "FileSet.h"
#include "Limits.h"
#include "MeshFile.h"

#include <string_view>

namespace phongd {

// What one glTF JSON may cost to read (tinygltf's DOM and its own records),
// estimated before it is read: some 30,000 JSON objects, far more than any
// asset's scene description needs (its bulk is in buffers, which cost their size).
constexpr std::size_t kMaxGltfDescriptionBytes = std::size_t(64) << 20;

// name: the asset's own name in `files` (its uris are relative to its folder).
LoadedMesh loadGltf(std::string_view bytes, const FileSet& files, std::string_view name, const Limits& limits);

// An asset alone: every uri must be a data: URI.
LoadedMesh loadGltf(std::string_view bytes, const Limits& limits);

}  // namespace phongd
