// The reading of one large mesh, no GL: its JSON text by nlohmann alone (the
// baseline: parseCompactJson(text, false)) and with the long number arrays
// read ahead (FastArrays.h), the whole parseScene of that scene, and
// loadGltf of the same mesh as a .glb. The process's CPU time (every thread's:
// the read-ahead reads large arrays on helper threads too), median of
// --repeats, so that a busy machine's waits for a core are not counted; each read's
// MB/s, and the read-ahead's speed-up over the baseline, measured in the same run.
// Then the planning of a frame of a larger mesh (planFrame: the analysis, the
// plan and its cost), the mesh not seen before (its facts measured,
// MeshFacts.h) and seen before (its facts kept).
//   build/bench/phongd_mesh_parse_bench [--repeats 11] [--stacks 95] [--plan-stacks 158]
// The mesh is a UV sphere with its normals, --stacks × 2·stacks quads (95:
// 36,100 triangles, 158: 99,856; the JSON numbers written with 9 significant digits).
#include "CompactJson.h"
#include "FrameAnalysis.h"
#include "GltfLoader.h"
#include "MeshFileWriters.h"
#include "SceneParser.h"

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace phongd;

double processCpuMs() {
    timespec now;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return double(now.tv_sec) * 1e3 + double(now.tv_nsec) / 1e6;
}

template <typename Read>
double medianMs(int repeats, Read read) {
    std::vector<double> times;
    for (int r = 0; r <= repeats; ++r) {  // r = 0: a warm-up, not counted
        const double start = processCpuMs();
        if (!read()) {
            std::fprintf(stderr, "a read failed\n");
            std::exit(1);
        }
        if (r > 0) times.push_back(processCpuMs() - start);
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    int repeats = 11;
    int stacks = 95;
    int planStacks = 158;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--stacks") && i + 1 < argc) stacks = std::max(2, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--plan-stacks") && i + 1 < argc) planStacks = std::max(2, std::atoi(argv[++i]));
    }
    auto sceneOf = [](const test::MeshGeometry& mesh) {
        return R"({"objects": [{"type": "mesh", "positions": [)" + test::jsonNumbers(mesh.positions) + "], \"normals\": [" +
               test::jsonNumbers(mesh.normals) + "], \"indices\": [" + test::jsonNumbers(mesh.indices) + "]}]}";
    };
    const test::MeshGeometry sphere = test::uvSphere(stacks);
    const std::string scene = sceneOf(sphere);
    const std::string glb = test::glbOf(test::gltfModel(sphere));
    const Limits limits;

    const double plain = medianMs(repeats, [&] { return parseCompactJson(scene, false).document.has_value(); });
    const double ahead = medianMs(repeats, [&] { return parseCompactJson(scene, true).document.has_value(); });
    const double whole = medianMs(repeats, [&] { return parseScene(scene, limits).ok(); });
    const double binary = medianMs(repeats, [&] { return loadGltf(glb, limits).ok(); });
    auto rate = [](std::size_t bytes, double ms) { return double(bytes) / 1e3 / ms; };

    std::printf("%zu triangles, %zu vertices; CPU time of all its threads, median of %d\n\n", sphere.indices.size() / 3,
                sphere.positions.size() / 3, repeats);
    std::printf("| read | bytes | CPU time | MB/s | ÷ nlohmann alone |\n|---|---|---|---|---|\n");
    std::printf("| inline JSON, nlohmann alone | %zu | %.2f ms | %.0f | 1 |\n", scene.size(), plain,
                rate(scene.size(), plain));
    std::printf("| inline JSON, number arrays read ahead | %zu | %.2f ms | %.0f | %.2f× faster |\n", scene.size(),
                ahead, rate(scene.size(), ahead), plain / ahead);
    std::printf("| the whole parseScene of it (digests included) | %zu | %.2f ms | %.0f | |\n", scene.size(), whole,
                rate(scene.size(), whole));
    std::printf("| the same mesh as a .glb, loadGltf | %zu | %.2f ms | %.0f | |\n", glb.size(), binary,
                rate(glb.size(), binary));

    // Each "not seen before" frame names its mesh by a digest of its own, so
    // that its facts are measured; "seen before" names the parsed mesh's.
    const ParseResult parsed = parseScene(sceneOf(test::uvSphere(planStacks)), limits);
    if (!parsed.ok()) return 1;
    Scene fresh = *parsed.scene;
    TriangleMesh& freshMesh = std::get<TriangleMesh>(fresh.objects[0].shape);
    int frame = 0;
    const double unseen = medianMs(repeats, [&] {
        freshMesh.contentDigest = "not seen before " + std::to_string(frame++);
        return planFrame(fresh, limits).analysis.objects[0].visible;
    });
    const double seen = medianMs(repeats, [&] { return planFrame(*parsed.scene, limits).analysis.objects[0].visible; });
    std::printf("\n| planFrame of %zu triangles | CPU time |\n|---|---|\n", freshMesh.indices.size() / 3);
    std::printf("| the mesh not seen before | %.2f ms |\n| the mesh seen before | %.2f ms |\n", unseen, seen);
    return 0;
}
