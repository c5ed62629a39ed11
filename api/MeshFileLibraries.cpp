// The implementations of the two header libraries that read mesh files,
// compiled once, into phongd itself, from Debian's headers (libtinygltf-dev,
// libtinyobjloader-dev), instead of linking Debian's prebuilt libtinygltf.so
// and libtinyobjloader.so:
// - the prebuilt tinygltf reads files named by a "uri" and decodes images
//   with stb_image; built here, it can do neither (TinyGltf.h);
// - built from source, the libFuzzer target instruments both parsers with
//   ASan and UBSan, and tests, fuzzer and service run the same code.
// A Debian update of either header takes a rebuild of phongd.
#define TINYGLTF_IMPLEMENTATION
#include "TinyGltf.h"

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
