// The area-light term's diffuse factor (plan/ErrorModel.cpp,
// predictAreaLightError): on a flat face with the light wholly in front of
// its plane, N·L, the emitter's cosine and f_rad change across the light by
// at most what the angle the light spans and its depth allow, so the diffuse
// part's sampling error is that share of the integrand's whole height. Both
// backends.
#include "ErrorModel.h"
#include "GLTestSupport.h"
#include "PromiseChecks.h"
#include "ReferenceRenderer.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <variant>

namespace phongd {
namespace {

using test::rendererFor;

// A matte floor under a small square light wholly above it, at 0.25/255. The
// diffuse part charged in full predicts about 0.29/255 at the light's 256
// points, more than the budget ("cannot be met"); charged what N·L, the
// emitter's cosine and f_rad can change across the light, it is promised.
const char* const kMatteFloorUnderSmallLight = R"({
  "image": {"width": 128, "height": 96},
  "camera": {"position": [0, 3, 4], "target": [0, 0, 0], "fov_y": 45},
  "ambient": 0.1,
  "lights": [{"type": "area", "shape": "rect", "center": [0, 2, 0], "u": [0.3, 0, 0], "v": [0, 0, 0.3],
              "intensity": 1.0, "attenuation": [1, 0.05, 0]}],
  "objects": [{"type": "plane", "center": [0, 0, 0], "normal": [0, 1, 0], "size": 4,
               "material": {"color": 1.0, "ka": 0.1, "kd": 0.9, "ks": 0.0}}],
  "render": {"max_error": 0.00098}
})";

class AreaLightDiffuseGLTest : public testing::TestWithParam<Backend> {};

TEST_P(AreaLightDiffuseGLTest, MatteFloorUnderASmallLightIsPromisedAndKept) {
    const Scene scene = test::sceneFrom(kMatteFloorUnderSmallLight);
    const AreaLight& light = std::get<AreaLight>(scene.lights[0]);
    const Object& floor = scene.objects[0];
    // The case this guards: the diffuse part charged in full is over the
    // budget at the most points a light may have.
    const AreaLightAtObject at = describeAreaLight(scene, light, floor);
    ASSERT_LT(at.diffuseChange, 1.0);
    EXPECT_GT(predictAreaLightError(scene, light, 256, floor) / at.diffuseChange, scene.render.maxError);

    Comparison comparison = renderMethodForComparison(rendererFor(GetParam()), scene);
    const ReferenceFrame reference = renderReference(scene);
    measureAgainstReference(comparison, reference);
    // Not a black case: the light's pool is on the floor.
    float peak = 0.0f;
    for (float value : reference.image.floats) peak = std::max(peak, value);
    ASSERT_GT(peak, 0.5f);
    test::expectPromisedAndKept(comparison, scene.render.maxError);
}

// Where the face's plane cuts the light, its points see the light cross
// their horizon, where N·L's clamp is a kink inside the light and its far
// part drops out: the factor must not apply. A tilted square light half
// below a matte floor's plane, 4 points, Phong shading: the diffuse part is
// charged in full and bounds what the points miss.
const char* const kMatteFloorCuttingALight = R"({
  "image": {"width": 128, "height": 96},
  "camera": {"position": [0, 3, 4], "target": [0, 0, 0], "fov_y": 45},
  "ambient": 0.1,
  "lights": [{"type": "area", "shape": "rect", "center": [0, 0.3, 0], "u": [0.8, 0.8, 0], "v": [0, 0, 0.8],
              "intensity": 1.0, "samples": 4}],
  "objects": [{"type": "plane", "center": [0, 0, 0], "normal": [0, 1, 0], "size": 4,
               "material": {"color": 1.0, "ka": 0.1, "kd": 0.9, "ks": 0.0}}],
  "render": {"shading": "phong", "max_error": 1.0}
})";

TEST_P(AreaLightDiffuseGLTest, TermBoundsTheSamplingWhereTheFacePlaneCutsTheLight) {
    const Scene scene = test::sceneFrom(kMatteFloorCuttingALight);
    const AreaLight& light = std::get<AreaLight>(scene.lights[0]);
    EXPECT_EQ(describeAreaLight(scene, light, scene.objects[0]).diffuseChange, 1.0);
    Comparison comparison = renderMethodForComparison(rendererFor(GetParam()), scene);
    measureAgainstReference(comparison, renderReference(scene));
    const double measured = comparison.objectInteriorMax[0];
    // The case this guards: sampling error well above Phong's own.
    ASSERT_GT(measured, 2.0 / 255.0);
    const double predicted = comparison.plan.objects[0].predictedError;
    EXPECT_GE(predicted, measured) << "predicted " << predicted * 255.0 << "/255 (area "
                                   << predictAreaLightError(scene, light, 4, scene.objects[0]) * 255.0
                                   << "/255), measured " << measured * 255.0 << "/255";
}

INSTANTIATE_TEST_SUITE_P(Backends, AreaLightDiffuseGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
