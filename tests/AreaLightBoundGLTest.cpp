// The area-light term (plan/ErrorModel.cpp, predictAreaLightError) as a
// property: on seeded random area-lit scenes (tests/RandomScenes.h), each
// light alone, each object drawn with Phong shading at level 128 at a few
// sample counts as bench/AreaLightSweep.cpp draws them, the plan's prediction
// for every visible object (its own terms and the light's) is at least what
// it measures against the reference. The sweep holds curved surfaces and
// meshes, whose terms are scaled by what the integrand can change across the
// light, by the highlight's step where the light crosses a point's horizon
// and by the highest the highlight can be on the object: a term that
// charged too little there would fall under the measurement. Both backends.
#include "ErrorModel.h"
#include "GLTestSupport.h"
#include "RandomScenes.h"
#include "ReferenceRenderer.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace phongd {
namespace {

using test::rendererFor;
using Json = nlohmann::json;

// The first area-lit scenes from kFirstSeed, and named seeds of the fit's
// sweep (`phongd_area_light_sweep --scenes 1500 --seed 300000`) where a term
// carries the bound: 301248 and 302149, meshes lit from behind with a broad
// highlight, whose sampling error is the horizon's step (measured 2.6× and
// 2.4× what the plan would predict without it); 300643, a smooth mesh under
// a small far disk, where the diffuse change is a fifth and its measurement
// within 1.5× of the plan; 700681, 700246 and 301561, a box, a cylinder and
// a faceted cube mesh whose highlight can't reach its height toward the eye
// (HighlightPeak.h: 0.2, 0 and 0.01 of it).
constexpr std::uint64_t kFirstSeed = 910000;
constexpr int kSweptScenes = 24;
const std::uint64_t kNamedSeeds[] = {301248, 302149, 300643, 700681, 700246, 301561};
const int kSampleCounts[] = {4, 16, 64, 256};

// The random scene's first area light alone, drawn as the sweep draws it;
// null where the scene has none.
Json sweptScene(std::uint64_t seed) {
    Json scene = Json::parse(test::randomScene(seed).json);
    Json area;
    for (const Json& light : scene["lights"]) {
        if (light["type"] == "area") {
            area = light;
            break;
        }
    }
    if (area.is_null()) return nullptr;
    scene["lights"] = Json::array({area});
    scene["render"]["shading"] = "phong";
    scene["render"]["tessellation"] = 128;
    scene["render"]["max_error"] = 1.0;
    return scene;
}

class AreaLightBoundGLTest : public testing::TestWithParam<Backend> {};

TEST_P(AreaLightBoundGLTest, TermBoundsEveryObjectOnASeededSweep) {
    std::vector<std::uint64_t> seeds(std::begin(kNamedSeeds), std::end(kNamedSeeds));
    for (std::uint64_t seed = kFirstSeed; int(seeds.size()) < kSweptScenes + int(std::size(kNamedSeeds)); ++seed) {
        if (!sweptScene(seed).is_null()) seeds.push_back(seed);
    }
    int measuredCases = 0, scaledCases = 0, nearItsMeasurement = 0, belowItsPeak = 0;
    for (std::uint64_t seed : seeds) {
        Json json = sweptScene(seed);
        ASSERT_FALSE(json.is_null()) << "seed " << seed << " should have an area light";
        const Scene base = test::sceneFrom(json.dump());
        const ReferenceFrame reference = renderReference(base);
        for (int samples : kSampleCounts) {
            json["lights"][0]["samples"] = samples;
            const Scene scene = test::sceneFrom(json.dump());
            Comparison comparison = renderMethodForComparison(rendererFor(GetParam()), scene);
            measureAgainstReference(comparison, reference);
            const AreaLight& light = std::get<AreaLight>(scene.lights[0]);
            for (std::size_t o = 0; o < scene.objects.size(); ++o) {
                const double measured = comparison.objectInteriorMax[o];
                if (measured < 0.0 || !comparison.plan.objects[o].visible) continue;
                ++measuredCases;
                const ObjectPlan& entry = comparison.plan.objects[o];
                const AreaLightAtObject at = describeAreaLight(scene, light, scene.objects[o]);
                const bool curvedOrMesh = shapeForm(scene.objects[o].shape) != ShapeForm::Planar;
                scaledCases += curvedOrMesh && (at.lobeChange < 1.0 || at.diffuseChange < 1.0);
                belowItsPeak += at.highlightPeak < 0.6 && at.specular > 0.0;
                nearItsMeasurement += measured > 0.5 * entry.predictedError && measured > 1.0 / 255.0;
                EXPECT_GE(entry.predictedError, measured)
                    << "seed " << seed << " /objects/" << o << " M=" << samples << ": predicted "
                    << entry.predictedError * 255.0 << "/255 (area " << entry.areaLightError * 255.0
                    << "/255, lobe change " << at.lobeChange << ", horizon step " << at.horizonStep
                    << ", diffuse change " << at.diffuseChange << ", highlight peak " << at.highlightPeak << "), measured "
                    << measured * 255.0 << "/255";
            }
        }
    }
    // Not a vacuous sweep: curved surfaces and meshes whose terms the
    // changes scale, objects whose highlight the peak bounds well below its
    // height, and cases within 2× of their prediction, where a term that
    // charged too little would show.
    EXPECT_GT(measuredCases, 150);
    EXPECT_GT(scaledCases, 10);
    EXPECT_GE(belowItsPeak, 12);
    EXPECT_GE(nearItsMeasurement, 4);
}

INSTANTIATE_TEST_SUITE_P(Backends, AreaLightBoundGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
