// The area-light term's calibration sweep: seeded random scenes
// (tests/RandomScenes.h) that have an area light, that light alone, each
// object drawn with Phong shading finely (so that what remains is the
// light's sampling), at M = 4 … 256 points, each object's interior max error
// measured against the reference. Prints one JSON line per object and M with
// the sizes the model scales (describeAreaLight) and its prediction;
// bench/area_light_fit.py fits the term's constants on them.
//
//   build/bench/phongd_area_light_sweep [--scenes 200] [--seed S] [--dump DIR]
//
// --dump DIR writes each swept scene (its area light alone, Phong at level
// 128, "samples" left for `phongd compare` to be given) there as seed-<n>.json.
#include "ErrorModel.h"
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "ObjectMaterials.h"
#include "RandomScenes.h"
#include "SceneComparison.h"
#include "SceneParser.h"
#include "ReferenceRenderer.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
    using namespace phongd;
    using Json = nlohmann::ordered_json;
    retainFreedFrameMemory();
    long scenes = 200;
    std::uint64_t firstSeed = 1;
    std::string dumpDirectory;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--scenes")) scenes = std::max(1L, std::atol(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--seed")) firstSeed = std::strtoull(argv[i + 1], nullptr, 10);
        else if (!std::strcmp(argv[i], "--dump")) dumpDirectory = argv[i + 1];
        else {
            std::fprintf(stderr, "usage: %s [--scenes N] [--seed S] [--dump DIR]\n", argv[0]);
            return 2;
        }
    }
    // The densest pattern the shaders hold, as the sampling's yardstick.
    Limits dense;
    dense.maxAreaLightSamples = dense.maxAreaSamplesTotal;
    GLRenderer renderer(ContextOptions{}, dense);
    const int sampleCounts[] = {4, 8, 16, 32, 64, 128, 256};
    long done = 0;
    for (std::uint64_t seed = firstSeed; done < scenes; ++seed) {
        const test::RandomScene random = test::randomScene(seed);
        Json scene = Json::parse(random.json);
        Json area;
        for (const Json& light : scene["lights"]) {
            if (light["type"] == "area") {
                area = light;
                break;
            }
        }
        if (area.is_null()) continue;
        ++done;
        scene["lights"] = Json::array({area});
        scene["render"]["shading"] = "phong";
        // Fine enough that Phong's own error is a small part of the sampling's.
        scene["render"]["tessellation"] = 128;
        scene["render"]["max_error"] = 1.0;
        if (!dumpDirectory.empty()) std::ofstream(dumpDirectory + "/seed-" + std::to_string(seed) + ".json") << scene.dump(2);
        const ParseResult base = parseScene(scene.dump(), Limits{});
        if (!base.ok()) continue;
        const ReferenceFrame reference = renderReference(*base.scene);
        // The same frame at the densest pattern, with the reference's masks:
        // against it a frame's difference is its points' alone, without
        // Phong's own error at level 128, which hides the small sampling
        // errors of many points (about 0.3/255 on a curved surface).
        scene["lights"][0]["samples"] = dense.maxAreaLightSamples;
        ReferenceFrame densest = reference;
        densest.image = renderMethodForComparison(renderer, *parseScene(scene.dump(), dense).scene).methodImage;
        for (int samples : sampleCounts) {
            scene["lights"][0]["samples"] = samples;
            const Scene parsed = *parseScene(scene.dump(), Limits{}).scene;
            Comparison comparison = renderMethodForComparison(renderer, parsed);
            Comparison againstDensest = comparison;
            measureAgainstReference(againstDensest, densest);
            measureAgainstReference(comparison, reference);
            const AreaLight& light = std::get<AreaLight>(parsed.lights[0]);
            for (std::size_t o = 0; o < parsed.objects.size(); ++o) {
                const double measured = comparison.objectInteriorMax[o];
                if (measured < 0.0 || !comparison.plan.objects[o].visible) continue;
                const AreaLightAtObject at = describeAreaLight(parsed, light, parsed.objects[o]);
                Json row = {{"seed", seed},
                            {"object", o},
                            {"kind", random.objectKinds[o]},
                            {"shape", area["shape"]},
                            {"samples", samples},
                            {"diffuse", at.diffuse},
                            {"specular", at.specular},
                            {"whole", at.whole},
                            {"spread", at.spread},
                            {"lobe_width", at.lobeWidth},
                            {"highlight_peak", at.highlightPeak},
                            {"nearest", at.nearest},
                            {"across", at.across},
                            {"shininess", envelopeMaterial(parsed.objects[o]).shininess},
                            {"blinn", parsed.render.specular == SpecularModel::Blinn},
                            {"horizon_step", at.horizonStep},
                            {"lobe_change", at.lobeChange},
                            {"diffuse_change", at.diffuseChange},
                            {"method_error", comparison.plan.objects[o].predictedError - comparison.plan.objects[o].areaLightError},
                            {"predicted", predictAreaLightError(parsed, light, samples, parsed.objects[o])},
                            {"measured", measured},
                            {"sampling", std::max(againstDensest.objectInteriorMax[o], 0.0)},
                            {"densest_samples", dense.maxAreaLightSamples}};
                std::printf("%s\n", row.dump().c_str());
            }
        }
        std::fflush(stdout);
    }
    return 0;
}
