#pragma once
// tiny_gltf.h as phongd builds it, for every file that includes it: the
// configuration macros change its inline code, so they must be the same in
// every translation unit (MeshFileLibraries.cpp compiles its implementation).
//
// - No file system (TINYGLTF_NO_FS): a scene's asset is one field of one
//   request; a "uri" naming a file must not read the server's disk.
// - No image decoding (TINYGLTF_NO_STB_IMAGE, _WRITE, NO_EXTERNAL_IMAGE): the
//   illumination model has no textures, so stb_image, a large attack surface,
//   is left out; images are skipped by a loader that keeps nothing.
// - JSON through the system's nlohmann json, which tiny_gltf.h includes itself.
#define TINYGLTF_NO_FS
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE

// tiny_gltf.h 2.7.0 uses std::ofstream in its writer without including
// <fstream> when TINYGLTF_NO_FS is set.
#include <fstream>

#include <tiny_gltf.h>
