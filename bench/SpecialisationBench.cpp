// What specialised programs and culling buy: draw + readback of the textbook
// sphere's variations (more point lights, a directional light only, a matte
// material, an area light), each with the specialised programs and with the
// general program (nothing culled) that phongd drew every scene with before.
// The ratio of each pair, measured in one run, is the figure to read.
//   build/bench/phongd_specialisation_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "TextbookScene.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <functional>
#include <map>
#include <string>

namespace {

using namespace phongd;

GLRenderer& renderer(bool specialise) {
    // Kept for the whole run and never destroyed (Mesa's exit handlers run
    // before static destructors).
    static std::map<bool, GLRenderer*> renderers;
    GLRenderer*& slot = renderers[specialise];
    if (!slot) {
        ContextOptions options;
        if (const char* name = std::getenv("PHONGD_BACKEND")) options.backend = parseBackend(name).value_or(Backend::Auto);
        GLRendererOptions rendererOptions;
        rendererOptions.specialise = specialise;
        slot = new GLRenderer(options, Limits{}, rendererOptions);
    }
    return *slot;
}

Scene withPointLights(int n) {
    Scene scene = bench::loadTextbookScene();
    scene.lights.clear();
    for (const PointLight& light : bench::ringOfPointLights(n)) scene.lights.push_back(light);
    return scene;
}

const std::map<std::string, std::function<Scene()>>& scenes() {
    static const std::map<std::string, std::function<Scene()>> all = {
        {"textbook", [] { return bench::loadTextbookScene(); }},
        {"point_lights_1", [] { return withPointLights(1); }},
        {"point_lights_4", [] { return withPointLights(4); }},
        {"point_lights_16", [] { return withPointLights(16); }},
        {"directional_only",
         [] {
             Scene scene = bench::loadTextbookScene();
             scene.lights = {DirectionalLight{}};
             return scene;
         }},
        {"matte_ks0",
         [] {
             Scene scene = bench::loadTextbookScene();
             scene.objects[0].material.ks = 0.0;
             return scene;
         }},
        {"area_rect_16",
         [] {
             Scene scene = bench::loadTextbookScene();
             AreaLight area;
             area.center = glm::dvec3(1.5, 2.0, 1.5);
             area.samples = 16;
             scene.lights = {area};
             return scene;
         }},
    };
    return all;
}

void BM_DrawReadback(benchmark::State& state, const std::string& name, bool specialise) {
    GLRenderer& gl = renderer(specialise);
    const Scene scene = scenes().at(name)();
    gl.render(scene);  // the variant's first draw compiles it: not timed
    for (auto _ : state) {
        Image image = gl.render(scene);
        benchmark::DoNotOptimize(image.bytes.data());
    }
}

}  // namespace

int main(int argc, char** argv) {
    phongd::retainFreedFrameMemory();  // as phongd itself runs
    for (const auto& [name, make] : scenes()) {
        for (bool specialise : {false, true}) {
            benchmark::RegisterBenchmark(((specialise ? "specialised/" : "general/") + name).c_str(),
                                         [name = name, specialise](benchmark::State& state) {
                                             BM_DrawReadback(state, name, specialise);
                                         })
                ->Unit(benchmark::kMillisecond)
                ->MinTime(0.5);
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
