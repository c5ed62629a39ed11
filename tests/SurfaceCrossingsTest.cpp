// Where a curved surface cuts through another object (plan/SurfaceCrossings.h):
// the sampled bound on how far the drawn curve strays per unit of chord
// depth, against the exact angle where it is known in closed form, and the
// term the planner refines the level on.
#include "ChordError.h"
#include "ErrorModel.h"
#include "FrameAnalysis.h"
#include "Planner.h"
#include "SurfaceCrossings.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace phongd {
namespace {

using test::sceneFrom;

// Seen orthographically, 96 pixels over 4 world units: 24 pixels per unit
// everywhere, so the bound is the footprint over sin θ alone.
constexpr double kPixelsPerUnit = 96.0 / 4.0;

std::string sceneWith(const std::string& objects, const std::string& render = R"({"max_error": 0.0314})") {
    return R"({"image": {"width": 128, "height": 96},
        "camera": {"projection": "orthographic", "position": [0, 3, 3], "target": [0, 0, 0], "height": 4},
        "ambient": 0.1, "lights": [{"type": "directional", "direction": [-0.3, -1, -0.4]}],
        "render": )" + render + R"(, "objects": [)" + objects + "]}";
}

std::string sphereAt(double height, double radius = 1.0, double x = 0.0) {
    return R"({"type": "sphere", "center": [)" + std::to_string(x) + ", " + std::to_string(height) + R"(, 0], "radius": )" +
           std::to_string(radius) + R"(, "material": {"color": [0.9, 0.2, 0.2]}})";
}
const std::string kFloor = R"({"type": "plane", "center": [0, 0, 0], "normal": [0, 1, 0], "size": 6,
                                "material": {"color": [0.1, 0.1, 0.8], "ks": 0}})";
// The same floor as a mesh of two triangles: its triangles are its surface.
const std::string kMeshFloor = R"({"type": "mesh", "positions": [-3, 0, -3, 3, 0, -3, 3, 0, 3, -3, 0, 3],
                                   "indices": [0, 2, 1, 0, 3, 2], "material": {"color": [0.1, 0.1, 0.8], "ks": 0}})";

double pixelsPerDepth(const Scene& scene, std::size_t curved, std::size_t other) {
    return sampleCrossing(scene, makeViewTransform(scene.camera, scene.image.width, scene.image.height),
                          scene.objects[curved], scene.objects[other])
        .pixelsPerDepth;
}

// A unit sphere whose centre is c above a floor meets it on a circle where
// the two normals are θ apart, cos θ = c: the curve moves by δ/sin θ. The
// bound holds (never under the exact), and is tight (within a half over it:
// cells are split until their angle is known to a fifth).
TEST(SurfaceCrossingsTest, SphereCuttingAFloorAtTheExactAngle) {
    for (double c : {0.2, 0.6, 0.9, 0.97, 0.995}) {
        for (const std::string& floor : {kFloor, kMeshFloor}) {
            const Scene scene = sceneFrom(sceneWith(sphereAt(c) + "," + floor));
            const double exact = kPixelsPerUnit / std::sqrt(1.0 - c * c);
            const double bound = pixelsPerDepth(scene, 0, 1);
            EXPECT_GE(bound, exact * (1.0 - 1e-9)) << "c = " << c << (floor == kFloor ? ", plane" : ", mesh");
            EXPECT_LE(bound, 1.5 * exact) << "c = " << c << (floor == kFloor ? ", plane" : ", mesh");
        }
    }
}

// Two spheres of radii 1 and 0.8, 1.5 apart, meet where their normals are
// θ apart, cos θ = (1 + 0.64 − 2.25)/1.6 by the law of cosines: from either side.
TEST(SurfaceCrossingsTest, TwoSpheresAtTheirAngle) {
    const Scene scene = sceneFrom(sceneWith(sphereAt(0.0) + "," + sphereAt(0.0, 0.8, 1.5)));
    const double cosine = (1.0 + 0.64 - 2.25) / 1.6;
    const double exact = kPixelsPerUnit / std::sqrt(1.0 - cosine * cosine);
    for (auto [curved, other] : {std::pair{0, 1}, std::pair{1, 0}}) {
        const double bound = pixelsPerDepth(scene, curved, other);
        EXPECT_GE(bound, exact * (1.0 - 1e-9)) << curved;
        EXPECT_LE(bound, 1.5 * exact) << curved;
    }
}

// Surfaces that do not meet have no crossing, though their bounds overlap: a
// sphere just clear of the floor, and one beside the floor's edge.
TEST(SurfaceCrossingsTest, SurfacesApartDoNotCross) {
    EXPECT_EQ(pixelsPerDepth(sceneFrom(sceneWith(sphereAt(1.02) + "," + kFloor)), 0, 1), 0.0);
    EXPECT_EQ(pixelsPerDepth(sceneFrom(sceneWith(sphereAt(0.5, 1.0, 4.2) + "," + kFloor)), 0, 1), 0.0);
    const FrameAnalysis apart = analyseFrame(sceneFrom(sceneWith(sphereAt(1.02) + "," + kFloor)), Limits{});
    EXPECT_TRUE(apart.objects[0].view.crossings.empty());
}

// A shallow cut (θ = acos 0.9, 26°) at a budget the sphere alone meets
// coarsely: there the curve strays past the half pixel, the prediction takes
// the step, and the planner refines the sphere until it stays within it.
TEST(SurfaceCrossingsTest, ShallowCutRefinesTheLevel) {
    const Scene alone = sceneFrom(sceneWith(sphereAt(0.9)));
    const Scene cut = sceneFrom(sceneWith(sphereAt(0.9) + "," + kFloor));
    const ScenePlan alonePlan = planScene(alone, Limits{});
    const ScenePlan cutPlan = planScene(cut, Limits{});
    ASSERT_TRUE(alonePlan.withinBudget);
    ASSERT_TRUE(cutPlan.withinBudget) << cutPlan.header();

    const FrameAnalysis analysis = analyseFrame(cut, Limits{});
    const ObjectAtView& view = analysis.objects[0].view;
    ASSERT_EQ(view.crossings.size(), 1u);
    const SurfaceCrossing& crossing = view.crossings[0];
    EXPECT_EQ(crossing.other, 1);
    EXPECT_FALSE(crossing.otherShares);
    EXPECT_EQ(crossing.otherDepth, 0.0) << "a plane's triangles are its surface";
    EXPECT_TRUE(analysis.objects[1].view.crossings.empty()) << "the floor has no chord of its own";

    // The level the sphere alone would take lets the curve stray: the
    // prediction there is at least the two objects' contrast.
    const int coarse = alonePlan.objects[0].level;
    ASSERT_TRUE(crossingStrays(view, cut.objects[0], crossing, coarse)) << "the scene no longer tests the term";
    EXPECT_GE(predictObjectError(view, cut.objects[0], alonePlan.objects[0].method, coarse), crossing.contrast);
    EXPECT_GT(crossing.contrast, 0.5) << "the red sphere's brightest is well above the budget";

    // The planned level keeps the curve within the half pixel, measured
    // here from the chord's depth alone.
    const int planned = cutPlan.objects[0].level;
    EXPECT_GT(planned, coarse);
    EXPECT_LE(chordDepthWorld(cut.objects[0], planned) * crossing.pixelsPerDepth, terminatorEdgePixels(view));
}

// Two spheres whose levels are both the planner's: each is planned alone,
// so each must keep to half, and together they keep within the half pixel.
TEST(SurfaceCrossingsTest, TwoPlannedSpheresShareTheStray) {
    const Scene scene = sceneFrom(sceneWith(sphereAt(0.0) + "," + sphereAt(0.0, 0.5, 1.45)));
    const FrameAnalysis analysis = analyseFrame(scene, Limits{});
    ASSERT_EQ(analysis.objects[0].view.crossings.size(), 1u);
    ASSERT_EQ(analysis.objects[1].view.crossings.size(), 1u);
    EXPECT_TRUE(analysis.objects[0].view.crossings[0].otherShares);
    const double perDepth = analysis.objects[0].view.crossings[0].pixelsPerDepth;
    const ScenePlan plan = planScene(scene, Limits{});
    ASSERT_TRUE(plan.withinBudget) << plan.header();
    const double together = (chordDepthWorld(scene.objects[0], plan.objects[0].level) +
                             chordDepthWorld(scene.objects[1], plan.objects[1].level)) *
                            perDepth;
    EXPECT_LE(together, terminatorEdgePixels(analysis.objects[0].view)) << plan.header();

    // Where one level is the scene's, the other is planned around its chord.
    Scene forced = scene;
    forced.objects[1].tessellation = TessellationLevel{24};
    const FrameAnalysis forcedAnalysis = analyseFrame(forced, Limits{});
    const SurfaceCrossing& crossing = forcedAnalysis.objects[0].view.crossings[0];
    EXPECT_FALSE(crossing.otherShares);
    EXPECT_DOUBLE_EQ(crossing.otherDepth, chordDepthWorld(forced.objects[1], 24));
}

// Near tangent no level keeps the curve: the plan says so. A sphere of radius
// 1000 whose cap rises through the floor at sin θ = 0.001 has a rim of radius
// 1 (24 pixels), which even level 512's chord (about 0.009 deep) moves by
// hundreds of pixels.
TEST(SurfaceCrossingsTest, NearTangentCutCannotBeMet) {
    const double radius = 1000.0, cosine = std::sqrt(1.0 - 1e-6);
    const Scene scene = sceneFrom(sceneWith(sphereAt(-radius * cosine, radius) + "," + kFloor));
    const ScenePlan plan = planScene(scene, Limits{});
    EXPECT_FALSE(plan.withinBudget) << plan.header();
    EXPECT_EQ(plan.overBudgetObject, 0);
}

// A sphere resting on a floor touches it at a point, or reaches through it
// by a cap under a quarter of a pixel: every pixel the two renderers can
// disagree on lies beside the reference's curve, and no crossing is charged
// (docs/scenes/light-spot.json's sphere rests on its floor).
TEST(SurfaceCrossingsTest, ASphereRestingOnAFloorIsNoCrossing) {
    for (double c : {1.0, 0.99999999}) {
        const Scene scene = sceneFrom(sceneWith(sphereAt(c) + "," + kFloor));
        EXPECT_EQ(pixelsPerDepth(scene, 0, 1), 0.0) << c;
        const ScenePlan plan = planScene(scene, Limits{});
        EXPECT_TRUE(plan.withinBudget) << c << ": " << plan.header();
    }
}

// The cost is bounded: however the surfaces meet, one ordered pair tests at
// most kMostCrossingCells cells (a sphere lying in a floor at its equator,
// whose whole rim is a crossing, a shallow cut, and two that touch it).
TEST(SurfaceCrossingsTest, CellsPerPairAreBounded) {
    for (double c : {0.0, 0.995, 0.99999999, 1.0}) {
        const Scene scene = sceneFrom(sceneWith(sphereAt(c) + "," + kMeshFloor));
        const CrossingSample sample = sampleCrossing(
            scene, makeViewTransform(scene.camera, scene.image.width, scene.image.height), scene.objects[0], scene.objects[1]);
        EXPECT_LE(sample.cells, kMostCrossingCells) << c;
        if (c < 0.999) {
            EXPECT_GT(sample.pixelsPerDepth, 0.0) << c;
        }
    }
}

}  // namespace
}  // namespace phongd
