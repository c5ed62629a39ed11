#pragma once
// tiny_gltf.h as phongd builds it, for every file that includes it: the
// configuration macros change its inline code, so they must be the same in
// every translation unit (MeshFileLibraries.cpp compiles its implementation).
//
// - No file system (TINYGLTF_NO_FS): a "uri" naming a file must not read the
//   server's disk; GltfLoader.cpp gives tinygltf callbacks that read the
//   scene's file set (FileSet.h) instead, a buffer's and an image's alike.
// - No image decoding by tinygltf (TINYGLTF_NO_STB_IMAGE, _WRITE): stb_image,
//   a large attack surface, is left out; tinygltf hands an image's bytes to
//   phongd's own image loader.
// - JSON through the system's nlohmann json, which tiny_gltf.h includes itself.
#define TINYGLTF_NO_FS
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE

// tiny_gltf.h 2.7.0 uses std::ofstream in its writer without including
// <fstream> when TINYGLTF_NO_FS is set.
#include <fstream>

#include <tiny_gltf.h>
