// libFuzzer target of the mesh-file loaders alone, at the sizes a request
// may really carry: any bytes as a glTF asset (.glb or .gltf) and as OBJ
// text with, from the same bytes' second half, an MTL. Run with -max_len of
// megabytes and a per-input time limit of seconds (fuzz/run_fuzzer.sh
// --mesh), so that work quadratic in a file's counts (one face of many
// corners, a glTF of many references) trips the limit instead of passing
// unseen under a 64 KiB input.
// Built with clang, ASan and UBSan by fuzz/CMakeLists.txt; run by ctest as
// MeshFileLibFuzzer.
#include "GltfLoader.h"
#include "ObjLoader.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

// A mesh that loads is whole: indices within its vertices, normals all or
// none, some faces; one that is refused is empty.
void checkWhole(const phongd::LoadedMesh& loaded) {
    const std::size_t vertices = loaded.mesh.positions.size() / 3;
    for (std::uint32_t index : loaded.mesh.indices) {
        if (index >= vertices) __builtin_trap();
    }
    if (!loaded.mesh.normals.empty() && loaded.mesh.normals.size() != loaded.mesh.positions.size()) __builtin_trap();
    if (loaded.ok() && loaded.mesh.indices.empty()) __builtin_trap();
    if (!loaded.ok() && !loaded.mesh.positions.empty()) __builtin_trap();
    for (float value : loaded.mesh.positions) {
        if (!(value == value) || value - value != 0.0f) __builtin_trap();  // NaN or infinite
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const phongd::Limits limits;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    checkWhole(phongd::loadGltf(bytes, limits));
    checkWhole(phongd::loadObj(bytes, std::nullopt, limits));
    // The same bytes split at a form feed, if any: an OBJ and its MTL.
    const std::size_t split = bytes.find('\f');
    if (split != std::string_view::npos) {
        checkWhole(phongd::loadObj(bytes.substr(0, split), bytes.substr(split + 1), limits));
    }
    return 0;
}
