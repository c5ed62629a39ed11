// The cost estimate against the time it predicts: for each scene file given,
// the predicted GL (and, with --reference, reference) time beside the measured
// one, median of --repeat frames after one warm frame. The constants of
// plan/CostEstimate.cpp were fitted from this table (docs/programs.md).
//   build/bench/phongd_cost_bench [--reference] [--repeat N] scene.json ...
// A scene's mesh files are read from its folder (as `phongd render` does).
// With --cancel-after-ms N, each scene is instead rendered (GL, or the
// reference with --reference) with its cancel flag set N ms in: it prints how
// long the render went on after the flag, and how many chunks it had done.
//   build/bench/phongd_cost_bench --reference --cancel-after-ms 3000 scene.json
#include "CostEstimate.h"
#include "FolderFileSet.h"
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "RenderError.h"
#include "ReferenceRenderer.h"
#include "SceneParser.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using namespace phongd;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    retainFreedFrameMemory();
    bool reference = false;
    int repeat = 3;
    int cancelAfterMs = -1;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--reference")) reference = true;
        else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--cancel-after-ms") && i + 1 < argc) cancelAfterMs = std::atoi(argv[++i]);
        else files.emplace_back(argv[i]);
    }
    const Limits limits;
    GLRenderer renderer(ContextOptions{}, limits, GLRendererOptions::oneFrame());
    std::printf("%-44s %10s %10s %10s %6s %12s %12s %6s\n", "scene", "fragments", "triangles", "GL pred ms",
                "", "GL ms", "ref pred ms", "");
    for (const std::string& path : files) {
        std::ifstream file(path);
        const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        // A mesh's "file" (and its textures) resolve in the scene file's folder, as for `phongd render`.
        const std::string folder = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
        const FolderFileSet sceneFiles(folder, limits);
        const ParseResult parsed = parseScene(text, limits, {}, sceneFiles);
        if (!parsed.ok()) {
            std::printf("%-44s does not parse\n", path.c_str());
            continue;
        }
        Scene scene = *parsed.scene;
        if (scene.render.shading == ShadingMethod::Reference) scene.render.shading = ShadingMethod::Phong;
        const CostEstimate cost = estimateCost(scene, limits);
        if (cancelAfterMs >= 0) {
            auto flag = std::make_shared<std::atomic<bool>>(false);
            RenderControl control;
            control.cancelled = flag;
            control.chunksDone = std::make_shared<std::atomic<long long>>(0);
            const auto start = std::chrono::steady_clock::now();
            std::chrono::steady_clock::time_point cancelledAt;
            std::thread canceller([&] {
                std::this_thread::sleep_for(std::chrono::milliseconds(cancelAfterMs));
                cancelledAt = std::chrono::steady_clock::now();
                flag->store(true);
            });
            const char* outcome = "finished";
            try {
                if (reference) renderReference(scene, 0, 0, control, referenceWork(estimateCost(scene, Limits{})));
                else renderer.render(scene, Readback::ForOutput, nullptr, control);
            } catch (const RenderError& error) {
                outcome = error.kind() == RenderError::Kind::Cancelled ? "cancelled" : error.what();
            }
            const auto end = std::chrono::steady_clock::now();
            canceller.join();
            const double ms = std::chrono::duration<double, std::milli>(end - start).count();
            std::printf("%-44s %s after %.0f ms, %.1f ms after the flag; %lld chunks; predicted %.0f ms\n", path.c_str(),
                        outcome, ms, std::chrono::duration<double, std::milli>(end - cancelledAt).count(),
                        control.chunksDone->load(), reference ? cost.referenceMs : cost.glMs);
            continue;
        }
        std::vector<double> gl;
        for (int r = 0; r <= repeat; ++r) {
            FrameTimings timings;
            renderer.render(scene, Readback::ForOutput, &timings);
            if (r > 0) gl.push_back(timings.drawMs + timings.readbackMs);
        }
        const double glMs = median(gl);
        std::printf("%-44s %10.3g %10lld %10.1f %6.2f %12.1f", path.c_str(), cost.fragments, cost.triangles,
                    cost.glMs, glMs / cost.glMs, glMs);
        if (reference) {
            const ReferenceFrame frame = renderReference(scene);
            std::printf(" %12.1f %6.2f (%.1f ms)", cost.referenceMs, frame.renderMs / cost.referenceMs, frame.renderMs);
        }
        std::printf("\n");
    }
    return 0;
}
