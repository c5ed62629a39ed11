// The error model's planar terms on a scene where one of them alone decides:
// the kink of the lobe max(R·V, 0)^n at n = 1. Where R·V crosses 0 inside a
// cell, per-vertex shading interpolates across the kink and misses its slope
// to first order; the h²/4 cell bound sees only the lobe's curvature, which
// falls with h²: without the kink's term the floor below is predicted
// 0.45/255 at level 8 and measures 2.5/255 (with it, 12.9/255). The
// prediction for a floor drawn Gouraud must cover the measurement, and "auto"
// must keep its promise on it (the planar_lobe_kink_dropped case of scripts/mutate.py).
#include "GLTestSupport.h"
#include "PromiseChecks.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace phongd {
namespace {

using test::rendererFor;
using test::sceneFrom;

// A 2 × 2 floor seen from above and behind, under a directional light that
// travels along +x, 27° below the horizon: R = (0.894, 0.447, 0) is the same
// everywhere, and V turns across the floor, so R·V = 0 on the line x = 1
// (the camera 2 above the floor: R·V ∝ 0.894 (1 − x)). The floor spans x in
// 0.17 … 2.17 so that the line crosses its cells: on a floor centred at
// x = 1 it would run along a row of vertices at every even level. The light
// being directional, the diffuse term is constant on the floor: the highlight
// is all that varies.
std::string kinkedFloor(const std::string& render) {
    return R"({"image": {"width": 128, "height": 96},
        "camera": {"position": [0, 2, 3], "target": [1, 0, 0], "fov_y": 50}, "ambient": 0.1,
        "lights": [{"type": "directional", "direction": [0.894, -0.447, 0]}],
        "render": )" + render + R"(,
        "objects": [{"type": "plane", "center": [1.17, 0, 0.1], "size": [2, 2],
                     "material": {"ka": 0.2, "kd": 0.4, "ks": 0.6, "shininess": 1}}]})";
}

class PlanarTermsGLTest : public testing::TestWithParam<Backend> {};

TEST_P(PlanarTermsGLTest, LobeKinkAtShininessOneIsForeseen) {
    GLRenderer& renderer = rendererFor(GetParam());
    // The reference draws the exact plane whatever the method or the level: one frame for all.
    const ReferenceFrame reference = renderReference(sceneFrom(kinkedFloor(R"({"shading": "gouraud"})")));

    auto gouraudAt = [&](int level) {
        const Scene scene = sceneFrom(kinkedFloor(R"({"shading": "gouraud", "tessellation": )" + std::to_string(level) + "}"));
        Comparison comparison = renderMethodForComparison(renderer, scene);
        measureAgainstReference(comparison, reference);
        return comparison;
    };
    const Comparison at8 = gouraudAt(8);
    const Comparison at16 = gouraudAt(16);
    // About 1600 interior pixels of the floor, lit (0.26 … 0.6).
    ASSERT_GT(at8.interior.pixels, 1000);
    float peak = 0.0f;
    for (float value : reference.image.floats) peak = std::max(peak, value);
    ASSERT_GT(peak, 0.4f) << "the floor's highlight must be in the reference";
    // The scene is what it says: a first-order error, halving when the cell
    // halves (2.5/255 at level 8, 1.3/255 at 16), where the lobe's curvature
    // alone would fall to a quarter. (0.35 lies between the two.)
    EXPECT_GT(at8.interior.maxError, 1.0 / 255.0) << "the kink should be visible at level 8";
    EXPECT_GT(at16.interior.maxError, 0.35 * at8.interior.maxError)
        << "the error should fall as the cell, not as its square: measured " << at8.interior.maxError * 255.0
        << "/255 at level 8, " << at16.interior.maxError * 255.0 << "/255 at 16";
    for (const Comparison* forced : {&at8, &at16}) {
        EXPECT_GE(forced->plan.predictedError, forced->interior.maxError)
            << "predicted " << forced->plan.predictedError * 255.0 << "/255, measured "
            << forced->interior.maxError * 255.0 << "/255; plan " << forced->plan.header();
    }

    // On auto, a plan that promises the budget must meet it: a cell bound
    // blind to the kink promises Gouraud at a coarse level (level 4 at
    // 2/255, which measures 5.2/255).
    for (double steps : {0.5, 2.0}) {
        SCOPED_TRACE("max_error " + std::to_string(steps) + "/255");
        const Scene scene =
            sceneFrom(kinkedFloor(R"({"shading": "auto", "tessellation": "auto", "max_error": )" + std::to_string(steps / 255.0) + "}"));
        Comparison comparison = renderMethodForComparison(renderer, scene);
        measureAgainstReference(comparison, reference);
        test::expectKeptIfPromised(comparison, scene.render.maxError);
    }
}

// A point light nearer than a cell is wide (near_light_bound_dropped in
// scripts/mutate.py): 1 above a 2.4 × 2.4 floor drawn Gouraud at level 6, cells
// of 0.4, the light over a cell's centre. Its f_rad = min(1, 1/r²) is clamped at
// 1 at the nearest point, so the Taylor terms see only L turning (the planar
// bound R²/2 · 2/d² · kd·Il = h²/4 · 2 · 0.8 = 0.064), but beyond the clamp
// the lit intensity falls as (d/r)³: the cell's centre, lit 0.8, is
// interpolated from corners at r² = 1.08 lit 0.8 · 1.08^−1.5 = 0.71, some
// 0.087 short. The cell (0.4) is over a quarter of the light's distance:
// the light's whole contribution bounds it. Finer, under that quarter, the
// Taylor terms alone decide (the next test).
std::string floorNearALight(const std::string& render) {
    return R"({"image": {"width": 128, "height": 96},
        "camera": {"position": [0, 2.2, 1.6], "target": [0, 0, 0], "fov_y": 60}, "ambient": 0.1,
        "lights": [{"type": "point", "position": [0.2, 1, 0.2], "attenuation": [0, 0, 1]}],
        "render": )" + render + R"(,
        "objects": [{"type": "plane", "size": [2.4, 2.4], "material": {"ka": 0.2, "kd": 0.8, "ks": 0}}]})";
}

TEST_P(PlanarTermsGLTest, ALightNearerThanACellIsBoundedByItsWholeContribution) {
    const Scene scene = sceneFrom(floorNearALight(R"({"shading": "gouraud", "tessellation": 6})"));
    const Comparison comparison = compareWithReference(rendererFor(GetParam()), scene);
    const double taylorBound = 0.4 * 0.4 / 4.0 * 2.0 * 0.8;
    // The scene is what it says: more is lost than the Taylor terms bound.
    ASSERT_GT(comparison.interior.maxError, taylorBound)
        << "measured " << comparison.interior.maxError * 255.0 << "/255; plan " << comparison.plan.header();
    EXPECT_GE(comparison.plan.predictedError, comparison.interior.maxError)
        << "predicted " << comparison.plan.predictedError * 255.0 << "/255, measured "
        << comparison.interior.maxError * 255.0 << "/255; plan " << comparison.plan.header();
}

// f_rad's rate where it is clamped at the nearest point (attenuation_rate_zero_where_clamped
// in scripts/mutate.py): at level 10, cells of 0.24, under a quarter of the
// light's distance, the Taylor terms decide. With f_rad's rate taken as 0
// where it is clamped at 1 (at the light's foot, r = 1), they saw L turn alone
// and predicted 5.9/255 where 7.7/255 is measured: beyond the foot f_rad falls
// as 1/r² from its first step.
TEST_P(PlanarTermsGLTest, FRadFallingPastItsClampIsCountedWhereItIsClampedNearest) {
    const Scene scene = sceneFrom(floorNearALight(R"({"shading": "gouraud", "tessellation": 10})"));
    const Comparison comparison = compareWithReference(rendererFor(GetParam()), scene);
    EXPECT_GE(comparison.plan.predictedError, comparison.interior.maxError)
        << "predicted " << comparison.plan.predictedError * 255.0 << "/255, measured "
        << comparison.interior.maxError * 255.0 << "/255; plan " << comparison.plan.header();
}

// f_rad's clamp released inside the floor (attenuation_kink_dropped): with
// attenuation [0, 0, 0.04] a light 4 above an 8 × 8 floor gives f_rad = 1 out
// to r = 5, 3 from its foot, and 25/r² beyond, its slope jumping from 0 to
// 2/5 of f_rad per unit on that circle, which Gouraud's cells (8/24 = 0.33,
// a twelfth of the light's distance) cut. A kink is missed to first order in
// the cell: f_rad's rate beyond the release alone (its Taylor terms, second
// order) predicted 1.89/255 where 2.73/255 is measured; with neither (f_rad
// seen as flat wherever it is clamped nearest), 0.5/255.
TEST_P(PlanarTermsGLTest, FRadReleasedFromItsClampOnTheFaceIsAKink) {
    const std::string json = R"({"image": {"width": 128, "height": 96},
        "camera": {"position": [0, 9, 7], "target": [0, 0, 0], "fov_y": 60}, "ambient": 0.1,
        "lights": [{"type": "point", "position": [0.3, 4, 0.2], "attenuation": [0, 0, 0.04]}],
        "render": {"shading": "gouraud", "tessellation": 24},
        "objects": [{"type": "plane", "size": [8, 8], "material": {"ka": 0.2, "kd": 0.6, "ks": 0}}]})";
    const Scene scene = sceneFrom(json);
    const Comparison comparison = compareWithReference(rendererFor(GetParam()), scene);
    EXPECT_GE(comparison.plan.predictedError, comparison.interior.maxError)
        << "predicted " << comparison.plan.predictedError * 255.0 << "/255, measured "
        << comparison.interior.maxError * 255.0 << "/255; plan " << comparison.plan.header();
}

INSTANTIATE_TEST_SUITE_P(Backends, PlanarTermsGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
