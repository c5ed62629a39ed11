// The area-light term's lobe factor (plan/ErrorModel.cpp,
// predictAreaLightError): a highlight lobe wider than the light changes
// across it by at most its steepest slope times the light's angular size, so
// its sampling error is that share of a highlight that rises and falls within
// the light; but only where no point of the object sees the light cross its
// horizon, where the dropped highlight is a step. Both on both backends.
#include "ErrorModel.h"
#include "GLTestSupport.h"
#include "PromiseChecks.h"
#include "RandomScenes.h"
#include "ReferenceRenderer.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>
#include <variant>

namespace phongd {
namespace {

using test::rendererFor;

// A broad highlight (n = 2) on a flat floor under a small square light wholly
// above it, at 0.5/255. The area term without the lobe factor predicts
// 0.75/255 at its 256 points and warns "cannot be met"; with it the plan
// predicts 0.46/255, and auto's frame measures within 0.1/255.
const char* const kShinyFloorUnderSmallLight = R"({
  "image": {"width": 128, "height": 96},
  "camera": {"position": [0, 3, 4], "target": [0, 0, 0], "fov_y": 45},
  "ambient": 0.2,
  "lights": [{"type": "area", "shape": "rect", "center": [0, 3, 0], "u": [0.35, 0, 0], "v": [0, 0, 0.35],
              "intensity": 1.0}],
  "objects": [{"type": "plane", "center": [0, 0, 0], "normal": [0, 1, 0], "size": 4,
               "material": {"color": 0.9, "ka": 0.1, "kd": 0.6, "ks": 0.4, "shininess": 2}}],
  "render": {"max_error": 0.00196}
})";

class AreaLightLobeGLTest : public testing::TestWithParam<Backend> {};

TEST_P(AreaLightLobeGLTest, BroadHighlightUnderASmallLightIsPromisedAndKept) {
    const Scene scene = test::sceneFrom(kShinyFloorUnderSmallLight);
    Comparison comparison = renderMethodForComparison(rendererFor(GetParam()), scene);
    const ReferenceFrame reference = renderReference(scene);
    measureAgainstReference(comparison, reference);
    // Not a black case: the light's diffuse and highlight are on the floor.
    float peak = 0.0f;
    for (float value : reference.image.floats) peak = std::max(peak, value);
    ASSERT_GT(peak, 0.1f);
    test::expectPromisedAndKept(comparison, scene.render.maxError);
}

// Where the horizon crosses the light the factor must not apply. Seed 700283
// of the sweep (bench/AreaLightSweep.cpp): a broad highlight (n = 1) on an OBJ
// mesh under a rect light a tenth of a radian across, that light alone, Phong
// at level 128, 4 points: measured 3.3/255, where the lobe factor applied to
// it would predict 1.9/255.
TEST_P(AreaLightLobeGLTest, TermBoundsTheSamplingWhereTheHorizonCrossesTheLight) {
    using Json = nlohmann::json;
    Json json = Json::parse(test::randomScene(700283).json);
    Json area;
    for (const Json& light : json["lights"]) {
        if (light["type"] == "area") area = light;
    }
    ASSERT_FALSE(area.is_null()) << "seed 700283 should have an area light";
    area["samples"] = 4;
    json["lights"] = Json::array({area});
    json["render"]["shading"] = "phong";
    json["render"]["tessellation"] = 128;
    json["render"]["max_error"] = 1.0;
    const Scene scene = test::sceneFrom(json.dump());
    Comparison comparison = renderMethodForComparison(rendererFor(GetParam()), scene);
    measureAgainstReference(comparison, renderReference(scene));
    const AreaLight& light = std::get<AreaLight>(scene.lights[0]);
    double worst = 0.0;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const double measured = comparison.objectInteriorMax[o];
        if (measured < 0.0 || !comparison.plan.objects[o].visible) continue;
        worst = std::max(worst, measured);
        // The object's own term (Phong at level 128) and the light's.
        const double predicted = comparison.plan.objects[o].predictedError;
        EXPECT_GE(predicted, measured) << "/objects/" << o << ": predicted " << predicted * 255.0 << "/255 (area "
                                       << predictAreaLightError(scene, light, 4, scene.objects[o]) * 255.0
                                       << "/255), measured " << measured * 255.0 << "/255";
    }
    // The case this guards: sampling error well above Phong's own.
    EXPECT_GT(worst, 2.0 / 255.0);
}

INSTANTIATE_TEST_SUITE_P(Backends, AreaLightLobeGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
