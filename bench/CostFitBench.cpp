// The GL cost model's calibration frames: seeded random scenes
// (tests/RandomScenes.h, inline meshes, every light kind and area lights
// among them) at three image sizes, each drawn as auto plans it and at fixed
// methods, levels and area samples, so that pixels, fragments, triangles,
// vertices and light evaluations vary apart. One JSON line a frame: the work
// the estimate counts (GlWork, plan/CostEstimate.h), the estimate and the
// measured draw and readback, the median of --repeats frames after one that
// uploads its meshes.
//
// Scene files named after the flags (bench/cost_scenes.py writes the heavy
// ones: full-image planes under many lights, a million-triangle sphere, stacked
// meshes) are drawn too, as written and in each method at their own levels:
// the random scenes' images are small, and these hold the model to large frames.
//
//   build/bench/phongd_cost_fit_bench [--scenes 40] [--seed S] [--repeats 5] [scene.json ...] > frames.jsonl
//   bench/cost_fit.py frames.jsonl [--write]
//
// cost_fit.py fits plan/GlCostConstants.h's constants on these lines.
#include "CostEstimate.h"
#include "FixedSetting.h"
#include "FrameAnalysis.h"
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "RandomScenes.h"
#include "RenderError.h"
#include "SceneParser.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using namespace phongd;
using Json = nlohmann::ordered_json;

struct Setting {
    std::string name;
    ShadingMethod method = ShadingMethod::Auto;
    int level = 0;    // 0: the plan's
    int samples = 0;  // an area light's; 0: the plan's
};

// Auto's own frame, and fixed ones around it: each method at a coarse and a
// fine level, Phong finer still, and the area lights at few and many points.
std::vector<Setting> settings() {
    std::vector<Setting> all = {{"auto"}};
    for (ShadingMethod method : {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong}) {
        for (int level : {4, 32, 128}) {
            for (int samples : {8, 64}) {
                all.push_back({std::string(toString(method)) + "/" + std::to_string(level) + " x" + std::to_string(samples),
                               method, level, samples});
            }
        }
    }
    return all;
}

Scene withSetting(const Scene& scene, const Setting& setting) {
    if (setting.method == ShadingMethod::Auto) return scene;
    return bench::withFixedSetting(scene, setting.method, setting.level, setting.samples);
}

double medianOf(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

Json workJson(const GlWork& work) {
    return {{"frames", work.frames},       {"pixels", work.pixels},
            {"draws", work.draws},         {"fragments", work.fragments},
            {"fragment_light_evaluations", work.fragmentLightEvaluations},
            {"triangle_light_evaluations", work.triangleLightEvaluations},
            {"triangles", work.triangles}, {"vertices", work.vertices},
            {"vertex_light_evaluations", work.vertexLightEvaluations}};
}

}  // namespace

int main(int argc, char** argv) {
    retainFreedFrameMemory();
    long scenes = 40;
    int repeats = 5;
    std::uint64_t firstSeed = 1;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const bool valued = i + 1 < argc;
        if (valued && !std::strcmp(argv[i], "--scenes")) scenes = std::max(0L, std::atol(argv[++i]));
        else if (valued && !std::strcmp(argv[i], "--seed")) firstSeed = std::strtoull(argv[++i], nullptr, 10);
        else if (valued && !std::strcmp(argv[i], "--repeats")) repeats = std::max(1, std::atoi(argv[++i]));
        else if (argv[i][0] != '-') files.emplace_back(argv[i]);
        else {
            std::fprintf(stderr, "usage: %s [--scenes N] [--seed S] [--repeats N] [scene.json ...]\n", argv[0]);
            return 2;
        }
    }
    const Limits limits;
    GLRenderer renderer(ContextOptions{}, limits);
    // One frame's line: its work, its estimate, its median time (none where it is over a limit).
    auto measure = [&](const Scene& scene, Json line) {
        const PlannedFrame frame = planFrame(scene, limits);
        std::vector<double> times;
        try {
            for (int r = 0; r <= repeats; ++r) {
                FrameTimings timings;
                renderer.render(scene, frame, Readback::ForOutput, &timings);
                if (r > 0) times.push_back(timings.drawMs + timings.readbackMs);
            }
        } catch (const RenderError&) {
            return;
        }
        line["plan"] = frame.plan.header();
        line["measured_ms"] = medianOf(times);
        line["estimate_ms"] = frame.cost.glMs;
        line["parts_ms"] = frame.cost.glPartMs;
        line["work"] = workJson(frame.cost.work);
        std::printf("%s\n", line.dump().c_str());
        std::fflush(stdout);
    };
    for (const std::string& path : files) {
        std::ifstream file(path);
        const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        const ParseResult parsed = parseScene(text, limits);
        if (!parsed.ok()) {
            std::fprintf(stderr, "%s does not parse\n", path.c_str());
            return 1;
        }
        for (ShadingMethod method : {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong}) {
            Scene scene = *parsed.scene;
            scene.render.shading = method;
            for (Object& o : scene.objects) o.shading.reset();
            measure(scene, {{"seed", path}, {"size", "file"}, {"setting", toString(method)}});
        }
    }
    const test::RandomSceneOptions sizes[] = {{64, 48}, {320, 240}, {800, 600}};
    for (long i = 0; i < scenes; ++i) {
        const std::uint64_t seed = firstSeed + std::uint64_t(i);
        const test::RandomSceneOptions& size = sizes[i % 3];
        const ParseResult parsed = parseScene(test::randomScene(seed, size).json, limits);
        if (!parsed.ok()) continue;
        const bool areaLit = std::any_of(parsed.scene->lights.begin(), parsed.scene->lights.end(),
                                         [](const Light& l) { return std::holds_alternative<AreaLight>(l); });
        for (const Setting& setting : settings()) {
            if (!areaLit && setting.samples > 8) continue;  // the same frame as at 8
            measure(withSetting(*parsed.scene, setting),
                    {{"seed", seed}, {"size", std::to_string(size.width) + "x" + std::to_string(size.height)},
                     {"setting", setting.name}});
        }
    }
    return 0;
}
