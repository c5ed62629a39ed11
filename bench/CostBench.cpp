// The cost estimate against the time it predicts: for each scene file given,
// the predicted GL (and, with --reference, reference) time beside the measured
// one, median of --repeat frames after one warm frame. The constants of
// renderer/CostEstimate.cpp were fitted from this table (docs/programs.md).
//   build/bench/phongd_cost_bench [--reference] [--repeat N] scene.json ...
#include "CostEstimate.h"
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "reference/ReferenceRenderer.h"
#include "SceneParser.h"

#include <algorithm>
#include <chrono>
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
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--reference")) reference = true;
        else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else files.emplace_back(argv[i]);
    }
    const Limits limits;
    GLRenderer renderer(ContextOptions{}, limits, GLRendererOptions::oneFrame());
    std::printf("%-44s %10s %10s %10s %6s %12s %12s %6s\n", "scene", "fragments", "triangles", "GL pred ms",
                "", "GL ms", "ref pred ms", "");
    for (const std::string& path : files) {
        std::ifstream file(path);
        const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        const ParseResult parsed = parseScene(text, limits);
        if (!parsed.ok()) {
            std::printf("%-44s does not parse\n", path.c_str());
            continue;
        }
        Scene scene = *parsed.scene;
        if (scene.render.shading == ShadingMethod::Reference) scene.render.shading = ShadingMethod::Phong;
        const CostEstimate cost = estimateCost(scene, limits);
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
