// The area-light term's calibration sweep: seeded random scenes
// (tests/RandomScenes.h) that have an area light, that light alone, each
// object drawn with Phong shading finely (so that what remains is the
// light's sampling), at M = 4 … 256 points, each object's interior max error
// measured against the reference. Prints one JSON line per object and M with
// the sizes the model scales (describeAreaLight) and its prediction;
// bench/area_light_fit.py fits the term's constants on them.
//
//   build/bench/phongd_area_light_sweep [--scenes 200] [--seed S]
#include "ErrorModel.h"
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "RandomScenes.h"
#include "SceneComparison.h"
#include "SceneParser.h"
#include "ReferenceRenderer.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
    using namespace phongd;
    using Json = nlohmann::ordered_json;
    retainFreedFrameMemory();
    long scenes = 200;
    std::uint64_t firstSeed = 1;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--scenes")) scenes = std::max(1L, std::atol(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--seed")) firstSeed = std::strtoull(argv[i + 1], nullptr, 10);
        else {
            std::fprintf(stderr, "usage: %s [--scenes N] [--seed S]\n", argv[0]);
            return 2;
        }
    }
    GLRenderer renderer(ContextOptions{}, Limits{});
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
        const ParseResult base = parseScene(scene.dump(), Limits{});
        if (!base.ok()) continue;
        const ReferenceFrame reference = renderReference(*base.scene);
        for (int samples : sampleCounts) {
            scene["lights"][0]["samples"] = samples;
            const Scene parsed = *parseScene(scene.dump(), Limits{}).scene;
            Comparison comparison = renderMethodForComparison(renderer, parsed);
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
                            {"lobe_change", at.lobeChange},
                            {"diffuse_change", at.diffuseChange},
                            {"method_error", comparison.plan.objects[o].predictedError - comparison.plan.objects[o].areaLightError},
                            {"predicted", predictAreaLightError(parsed, light, samples, parsed.objects[o])},
                            {"measured", measured}};
                std::printf("%s\n", row.dump().c_str());
            }
        }
        std::fflush(stdout);
    }
    return 0;
}
