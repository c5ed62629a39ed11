// The planner (plan/Planner.h) without rendering: the choices it must
// make on scenes whose answer is known, and how they follow the budget.
#include "ErrorModel.h"
#include "Planner.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

#ifndef PHONGD_BUDGET_DIR
#error "PHONGD_BUDGET_DIR must name tests/budget"
#endif

namespace phongd {
namespace {

using test::sceneFrom;

std::string readScene(const std::string& name) { return test::readSceneFile(PHONGD_BUDGET_DIR, name); }

// A flat face lit by a directional light and seen orthographically has one
// colour: per-vertex shading (flat or Gouraud) at level 1 is exact, and the
// planner must not pay for more triangles or per-fragment lighting.
TEST(PlannerTest, FlatFaceUnderDirectionalLightIsOneCellPerVertex) {
    Scene scene = sceneFrom(R"({
        "camera": {"projection": "orthographic", "position": [0, 3, 0.01], "target": [0, 0, 0]},
        "lights": [{"type": "directional", "direction": [-0.3, -1, -0.5]}],
        "objects": [{"type": "plane", "size": 2, "material": {"ks": 0}}]})");
    const ScenePlan plan = planScene(scene, Limits{});
    ASSERT_EQ(plan.objects.size(), 1u);
    EXPECT_NE(plan.objects[0].method, ShadingMethod::Phong);
    EXPECT_EQ(plan.objects[0].level, 1);
    EXPECT_TRUE(plan.withinBudget);
}

// A tighter budget never buys a coarser object, and a fixed method or level
// is kept as given.
TEST(PlannerTest, TighterBudgetsCostMoreAndFixedChoicesStay) {
    Scene scene = sceneFrom(readScene("shiny_sphere"));
    scene.render.maxError = 8.0 / 255.0;
    const ScenePlan loose = planScene(scene, Limits{});
    scene.render.maxError = 0.5 / 255.0;
    const ScenePlan tight = planScene(scene, Limits{});
    EXPECT_GE(tight.predictedCostMs, loose.predictedCostMs);
    EXPECT_LE(tight.predictedError, 0.5 / 255.0);

    scene.objects[0].shading = ShadingMethod::Gouraud;
    scene.objects[0].tessellation = TessellationLevel{12};
    const ScenePlan fixed = planScene(scene, Limits{});
    EXPECT_EQ(fixed.objects[0].method, ShadingMethod::Gouraud);
    EXPECT_EQ(fixed.objects[0].level, 12);
    EXPECT_FALSE(fixed.objects[0].methodChosen);
    EXPECT_FALSE(fixed.withinBudget) << "a coarse Gouraud sphere cannot meet 0.5/255";
}

// An area light's samples follow the budget: more for a tighter one, within
// the per-light limit.
TEST(PlannerTest, AreaLightSamplesFollowTheBudget) {
    Scene scene = sceneFrom(readScene("area_rect_plane"));
    scene.render.maxError = 8.0 / 255.0;
    const ScenePlan loose = planScene(scene, Limits{});
    scene.render.maxError = 0.5 / 255.0;
    const ScenePlan tight = planScene(scene, Limits{});
    ASSERT_EQ(loose.areaLights.size(), 1u);
    EXPECT_LT(loose.areaLights[0].samples, tight.areaLights[0].samples);
    EXPECT_LE(tight.areaLights[0].samples, Limits{}.maxAreaLightSamples);
}

// An auto area light takes what budget the objects leave: a plane drawn
// Phong at level 1 predicts almost no error of its own, so the light gets
// the fewest points whose error, with the plane's, is within the budget;
// half as many would not be, the plane's choice kept.
TEST(PlannerTest, AreaLightsTakeTheBudgetTheObjectsLeave) {
    for (double budget255 : {2.0, 8.0}) {  // at 0.5/255 the light's most points are not enough
        Scene scene = sceneFrom(readScene("area_rect_plane"));
        scene.render.maxError = budget255 / 255.0;
        const ScenePlan plan = planScene(scene, Limits{});
        ASSERT_EQ(plan.areaLights.size(), 1u);
        ASSERT_TRUE(plan.withinBudget) << budget255;
        EXPECT_LE(plan.predictedError, scene.render.maxError) << budget255;
        const int samples = plan.areaLights[0].samples;
        ASSERT_GE(samples / 2, 4) << budget255 << ": no fewer points to try";
        for (std::size_t o = 0; o < scene.objects.size(); ++o) {
            scene.objects[o].shading = plan.objects[o].method;
            scene.objects[o].tessellation = TessellationLevel{plan.objects[o].level};
        }
        std::get<AreaLight>(scene.lights[std::size_t(plan.areaLights[0].light)]).samples = samples / 2;
        EXPECT_GT(planScene(scene, Limits{}).predictedError, scene.render.maxError)
            << budget255 << "/255: " << samples / 2 << " points would do";
    }
}

// A mesh with its own normals is planned on the largest angle between two
// vertex normals of one triangle: the error terms and the highlight's
// resolution are sized by it, so the prediction must be that angle, not a
// fraction or a multiple of it.
TEST(PlannerTest, AMeshsNormalTurnIsItsLargestVertexNormalAngle) {
    Scene scene = sceneFrom(R"({
        "lights": [{"type": "directional", "direction": [0, 0, -1]}],
        "objects": [{"type": "mesh",
                     "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0],
                     "normals": [0, 0, 1, 0.8660254037844386, 0, 0.5, 0, 0, 1, 0, 0.5, 0.8660254037844386],
                     "indices": [0, 1, 2, 2, 1, 3]}]})");
    ASSERT_EQ(scene.objects.size(), 1u);
    const Object& mesh = scene.objects[0];
    const ObjectAtView view = describeObject(scene, mesh, Limits{}.maxTessellationLevel);
    ASSERT_EQ(view.form, ObjectAtView::Form::Mesh);
    // The normals: n0 = n2 = z, n1 = (sin 60°, 0, cos 60°), n3 = (0, sin 30°, cos 30°).
    // Triangle 0 (0, 1, 2) turns 60°; triangle 1 (2, 1, 3) turns 60° (n2, n1),
    // 30° (n3, n2) and, largest of all, acos(n1·n3) = acos(cos 60° · cos 30°), 64.3°.
    const double expected = std::acos(0.5 * 0.8660254037844386);
    EXPECT_NEAR(view.meshNormalTurn, expected, 1e-6);
    EXPECT_NEAR(highlightResolution(view, mesh, 1).triangleSpan, expected, 1e-6)
        << "the highlight's test sees the same angle";
}

}  // namespace
}  // namespace phongd
