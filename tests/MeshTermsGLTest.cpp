// The error model's mesh terms, each on a scene where it alone decides: a
// floor of two triangles whose vertices lie outside what lights it. Per-vertex
// shading would lose the lit shape whole; auto must see that, choose per-fragment
// shading (or say the budget cannot be met), and the measurement must agree.
#include "GLTestSupport.h"
#include "PromiseChecks.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

namespace phongd {
namespace {

using test::rendererFor;
using test::sceneFrom;

// A 4 × 4 floor in y = 0 as one quad: vertices at (±2, 0, ±2), normals up.
const char* kQuadFloor = R"({"type": "mesh", "positions": [-2, 0, -2, 2, 0, -2, 2, 0, 2, -2, 0, 2],
    "normals": [0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0], "indices": [0, 2, 1, 0, 3, 2],
    "material": {"ka": 0.1, "kd": 0.8, "ks": 0.6, "shininess": 200}})";

std::string floorUnder(const std::string& light) {
    return R"({"image": {"width": 96, "height": 72},
        "camera": {"position": [0, 3, 3], "target": [0, 0, 0], "fov_y": 50}, "ambient": 0.2,
        "lights": [)" + light + R"(], "objects": [)" + kQuadFloor + "]}";
}

// A narrow spot of steep falloff: its cone's edge is dark ((cos 30°)^60 ≈ 2e-4
// of its peak), so the edge's step alone does not foresee what is lost; the
// disc, 0.9 across, lies between vertices 4 apart.
const std::string kSteepSpot = R"({"type": "spot", "position": [0.3, 1.5, 0.2], "direction": [0, -1, 0],
    "cutoff": 30, "exponent": 60})";
// A far, narrow, hard-edged spot (no falloff) over a small matte quad: L
// turns by under 0.1 rad across it, so the smooth terms are within the
// budget, and only the step at the cone's edge says what per-vertex shading
// loses: the disc, 0.7 across, between corners 0.5 from its centre.
const char* kHardSpotScene = R"({"image": {"width": 96, "height": 72},
    "camera": {"position": [0, 0.9, 0.9], "target": [0, 0, 0], "fov_y": 50}, "ambient": 0.2,
    "lights": [{"type": "spot", "position": [0.03, 10, 0.02], "direction": [0, -1, 0], "cutoff": 2, "exponent": 0}],
    "objects": [{"type": "mesh", "positions": [-0.35, 0, -0.35, 0.35, 0, -0.35, 0.35, 0, 0.35, -0.35, 0, 0.35],
        "normals": [0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0], "indices": [0, 2, 1, 0, 3, 2],
        "material": {"ka": 0.1, "kd": 0.8, "ks": 0}}]})";
// A far spot of steep falloff over a matte quad: f_ang = cos^250 α falls to
// exp(−250 · 0.094² / 2) ≈ 0.33 of its peak at the corners (α = atan(2.83 / 30)),
// the disc's peak of 0.8 · 1 between them. The light is 27.2 from the quad's
// bound, its diagonal 5.66 (5.66 / 27.2 = 0.21, under the 0.25 at which the
// near-light bound would take over); the cone, 20° from its axis, holds the
// whole quad (6° from the light), so no edge crosses it; the floor is matte.
// Only the falloff's curvature across the triangles, e · (1/d)² per world
// unit squared, says what per-vertex shading loses.
const char* kFarSteepSpotScene = R"({"image": {"width": 96, "height": 72},
    "camera": {"position": [0, 3, 3], "target": [0, 0, 0], "fov_y": 50}, "ambient": 0.2,
    "lights": [{"type": "spot", "position": [0.3, 30, 0.2], "direction": [0, -1, 0], "cutoff": 20, "exponent": 250}],
    "objects": [{"type": "mesh", "positions": [-2, 0, -2, 2, 0, -2, 2, 0, 2, -2, 0, 2],
        "normals": [0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0], "indices": [0, 2, 1, 0, 3, 2],
        "material": {"ka": 0.1, "kd": 0.8, "ks": 0}}]})";
// A highlight of shininess 200 from a directional light, seen where R·V peaks
// in the middle of the floor: about 0.17 rad wide at half height, against a
// floor whose L and V turn by over a radian between its vertices.
const std::string kHighlight = R"({"type": "point", "position": [0, 3, -3], "attenuation": [1, 0, 0]})";

using TermsParam = std::tuple<std::string, Backend>;
class MeshTermsGLTest : public testing::TestWithParam<TermsParam> {};

TEST_P(MeshTermsGLTest, AutoKeepsWhatLiesBetweenTheVertices) {
    const auto& [name, backend] = GetParam();
    const Scene scene = sceneFrom(name == "hard_spot"         ? std::string(kHardSpotScene)
                                  : name == "far_steep_spot" ? std::string(kFarSteepSpotScene)
                                                             : floorUnder(name == "steep_spot" ? kSteepSpot : kHighlight));
    const Comparison comparison = compareWithReference(rendererFor(backend), scene);
    float peak = 0.0f;
    for (float value : comparison.referenceImage.floats) peak = std::max(peak, value);
    ASSERT_GT(peak, 0.4f) << "the lit shape must be in the reference";
    const ScenePlan& plan = comparison.plan;
    ASSERT_EQ(plan.objects.size(), 1u);
    EXPECT_NE(plan.objects[0].method, ShadingMethod::Gouraud) << plan.header();
    EXPECT_NE(plan.objects[0].method, ShadingMethod::Flat) << plan.header();
    test::expectKeptIfPromised(comparison, scene.render.maxError);
    // Forced per vertex, the floor loses it: the model must say so too.
    Scene gouraud = scene;
    gouraud.render.shading = ShadingMethod::Gouraud;
    const Comparison forced = compareWithReference(rendererFor(backend), gouraud);
    EXPECT_GT(forced.interior.maxError, 0.1) << "per-vertex shading should lose the lit shape";
    EXPECT_GE(forced.plan.predictedError, forced.interior.maxError)
        << "gouraud predicted " << forced.plan.predictedError * 255.0 << "/255, measured "
        << forced.interior.maxError * 255.0 << "/255";
}

INSTANTIATE_TEST_SUITE_P(Lights, MeshTermsGLTest,
                         testing::Combine(testing::Values("steep_spot", "hard_spot", "far_steep_spot", "highlight"),
                                          testing::Values(Backend::Egl, Backend::OsMesa)),
                         [](const testing::TestParamInfo<TermsParam>& p) {
                             return std::get<0>(p.param) + "_" + toString(std::get<1>(p.param));
                         });

}  // namespace
}  // namespace phongd
