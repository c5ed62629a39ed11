// libFuzzer target: any bytes through the scene parser, and every scene it
// accepts through what the renderers do with a scene before drawing it (the
// planner, which chooses methods, levels and samples from the error model,
// and the cost estimate of its plan). The same bytes also go straight to the
// mesh-file loaders, as the decoded glTF asset (.glb or .gltf) and as OBJ
// text, so that mutations reach the files' structure, not only the scene's.
// Built with clang, ASan and UBSan by fuzz/CMakeLists.txt; run by ctest as
// SceneParserLibFuzzer for a bounded time (fuzz/run_fuzzer.sh).
#include "CostEstimate.h"
#include "FrameAnalysis.h"
#include "GltfLoader.h"
#include "ObjLoader.h"
#include "SceneParser.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const phongd::Limits limits;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    for (const phongd::LoadedMesh& loaded : {phongd::loadGltf(bytes, limits), phongd::loadObj(bytes, std::nullopt, limits)}) {
        // A mesh that loads is whole: indices within its vertices, normals all or none.
        const std::size_t vertices = loaded.mesh.positions.size() / 3;
        for (std::uint32_t index : loaded.mesh.indices) {
            if (index >= vertices) __builtin_trap();
        }
        if (!loaded.mesh.normals.empty() && loaded.mesh.normals.size() != loaded.mesh.positions.size()) __builtin_trap();
        if (loaded.ok() && loaded.mesh.indices.empty()) __builtin_trap();
    }
    const phongd::ParseResult result = phongd::parseScene(bytes, limits);
    if (result.ok()) {
        const phongd::PlannedFrame frame = phongd::planFrame(*result.scene, limits);
        const phongd::ScenePlan& plan = frame.plan;
        if (!(plan.predictedError >= 0.0)) __builtin_trap();  // NaN or negative
        for (const phongd::ObjectPlan& object : plan.objects) {
            if (object.level < 1 || object.level > limits.maxTessellationLevel) __builtin_trap();
        }
        const phongd::CostEstimate cost = phongd::estimateCost(*result.scene, frame.analysis, plan, 2, 0);
        if (!(cost.glMs >= 0.0) || !(cost.referenceMs >= 0.0)) __builtin_trap();  // NaN or negative
    }
    return 0;
}
