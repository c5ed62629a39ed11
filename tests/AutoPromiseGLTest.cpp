// "auto" keeps its promise (docs/error-budget.md) on scenes nobody tuned the
// model to: seeded random scenes (tests/RandomScenes.h) with every object
// kind and light type, budgets 0.5, 2 and 8 per 255, everything on auto, half
// of the cases on each backend. No case whose plan raises no warning may
// measure over its budget, and no object predicted within the budget may
// measure over it; "cannot be met" warnings the measurement does not confirm
// (false alarms) are counted and printed. Every failing case is reported in
// one line: seed, kinds, predicted, measured, the worst object's pointer, the plan.
//
//   PHONGD_PROPERTY_CASES  cases over both backends (default below)
//   PHONGD_PROPERTY_SEED   the first seed (default 1); a case is re-run alone
//                          with PHONGD_PROPERTY_SEED=<its seed> PHONGD_PROPERTY_CASES=2
//   PHONGD_PROPERTY_VERBOSE=1  print every case's line, not only the failing ones
//   PHONGD_PROPERTY_DUMP=dir   write each failing case's scene there as seed-<n>.json
//                              (with PHONGD_PROPERTY_VERBOSE, every case's)
//                              (`phongd compare dir/seed-<n>.json` measures it alone)
//
// The big run (thousands of cases, a fresh seed) is bench/AutoPromiseBench.cpp.
#include "AutoPromiseCase.h"
#include "ImageCompare.h"
#include "GLTestSupport.h"
#include "PromiseChecks.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <vector>

namespace phongd {
namespace {

using test::PromiseCase;
using test::rendererFor;

// On llvmpipe at 64 × 48 a case costs about 0.1 s (the GL frame 25 ms, the
// reference 60 ms, most of it area lights): the issue's 300 cases, half on
// each backend, are some 15 s a backend on a loaded 2-core machine.
constexpr long kDefaultCases = 300;

long environmentNumber(const char* name, long fallback) {
    const char* text = std::getenv(name);
    return text && *text ? std::strtol(text, nullptr, 10) : fallback;
}

class AutoPromiseGLTest : public testing::TestWithParam<Backend> {};

TEST_P(AutoPromiseGLTest, NoPromisedCaseMeasuresOverItsBudget) {
    const long cases = std::max(2L, environmentNumber("PHONGD_PROPERTY_CASES", kDefaultCases));
    const long firstSeed = environmentNumber("PHONGD_PROPERTY_SEED", 1);
    // The first half of the seeds on EGL, the second on OSMesa: each half is
    // consecutive, so that (RandomScenes.h) it holds every object × light pair once it has 50.
    const long half = cases / 2;
    const long begin = firstSeed + (GetParam() == Backend::Egl ? 0 : half);
    const long end = GetParam() == Backend::Egl ? firstSeed + half : firstSeed + cases;
    GLRenderer& renderer = rendererFor(GetParam());

    std::string broken, objectBroken, falseAlarms;
    int brokenCount = 0, objectBrokenCount = 0, falseAlarmCount = 0, promisedCount = 0, darkCount = 0;
    double planningMs = 0.0, frameMs = 0.0, referenceMs = 0.0;
    const bool verbose = environmentNumber("PHONGD_PROPERTY_VERBOSE", 0) != 0;
    std::set<std::string> objectKinds, lightKinds;
    for (long seed = begin; seed < end; ++seed) {
        const PromiseCase result = runPromiseCase(renderer, test::randomScene(std::uint64_t(seed)));
        ASSERT_TRUE(result.parsed) << "the generator made an invalid scene: " << result.line();
        objectKinds.insert(result.scene.objectKinds.begin(), result.scene.objectKinds.end());
        lightKinds.insert(result.scene.lightKinds.begin(), result.scene.lightKinds.end());
        // A case with almost no lit interior would meet any budget trivially
        // (a small object far off keeps a few dozen interior pixels of 3072).
        // A scene shows what is lit beside a terminator too, measured or not.
        if (result.interiorPixels + result.lightEdgePixels < 30 || result.referencePeak < 0.05) ++darkCount;
        promisedCount += result.promised;
        planningMs += result.planningMs;
        frameMs += result.frameMs;
        referenceMs += result.referenceMs;
        if (verbose) {
            std::printf("[ case     ] %s; interior %lld px, peak %.2f; plan %.2f ms, frame %.2f ms, reference %.1f ms\n",
                        result.line().c_str(), result.interiorPixels, result.referencePeak, result.planningMs,
                        result.frameMs, result.referenceMs);
        }
        const bool failing = result.brokenPromise() || result.objectOverPromise >= 0;
        if ((failing || verbose) && std::getenv("PHONGD_PROPERTY_DUMP")) {
            std::ofstream(std::string(std::getenv("PHONGD_PROPERTY_DUMP")) + "/seed-" + std::to_string(seed) + ".json")
                << result.scene.json;
        }
        if (result.brokenPromise()) {
            ++brokenCount;
            broken += "  " + result.line() + "\n";
        } else if (result.objectOverPromise >= 0) {
            ++objectBrokenCount;
            objectBroken += "  " + result.line() + " — /objects/" + std::to_string(result.objectOverPromise) +
                            " was predicted within the budget\n";
        }
        if (result.falseAlarm()) {
            ++falseAlarmCount;
            falseAlarms += "  " + result.line() + "\n";
        }
    }
    const long ran = end - begin;
    std::printf("[ property ] %s: %ld cases (seeds %ld…%ld), %d promised, %d broken promises, %d objects over a "
                "promise in warned scenes, %d false \"cannot be met\", %d dark or empty\n",
                toString(GetParam()), ran, begin, end - 1, promisedCount, brokenCount, objectBrokenCount,
                falseAlarmCount, darkCount);
    std::printf("[ property ] per case: planning %.3f ms, GL frame %.2f ms, reference %.1f ms\n", planningMs / double(ran),
                frameMs / double(ran), referenceMs / double(ran));
    if (falseAlarmCount) std::printf("[ property ] false alarms (warned, measured within the budget):\n%s", falseAlarms.c_str());

    // The generator's own promise: every kind is drawn, and the scenes show something.
    if (ran >= 50) {
        EXPECT_EQ(objectKinds.size(), test::kRandomObjectKinds.size());
        EXPECT_EQ(lightKinds.size(), test::kRandomLightKinds.size());
    }
    EXPECT_LE(darkCount, ran / 10) << "too many cases with almost nothing lit to measure";

    EXPECT_EQ(brokenCount, 0) << "promised (no warning) and measured over the budget:\n" << broken;
    EXPECT_EQ(objectBrokenCount, 0) << "an object predicted within the budget measured over it:\n" << objectBroken;
}

INSTANTIATE_TEST_SUITE_P(Backends, AutoPromiseGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

// Seeds of the generator that once broke a promise, each the case that
// catches one bound of the model when it is planted wrong (scripts/mutate.py):
//   999172604  a floor under a point light drawn Gouraud at 5 cells: the cell's
//              h²/4 (planar_cell_bound_fitted: 0.093·h² promises 8/255, measures 9.4)
//   424500     a shiny sphere lit from behind, its highlight's flank at the
//              grazing rim: the chord's bound at the most grazing interior
//              pixel (the fitted grazing law it replaced promised 7.3/255 at
//              level 17, measured 9.0; the bound's own parts are planted in
//              tests/ChordErrorTest.cpp's terms)
//   424323     a torus wholly outside a spot's cone, drawn flat: its outline's
//              level counts the outer circle's chord with the tube's
//              (torus_outline_tube_only: level 7, predicted 0, measured 16/255)
//   179506850  a sphere of shininess 1 lit from the side: the highlight's step
//              at the terminator as large as anywhere on it
//              (terminator_step_at_centre: promised at level 20, measured 12.5/255)
//   777216     an inline UV sphere without normals, seen from above its pole:
//              the pole's points, computed each over its own face, met in a fan
//              of normals a step apart (faces_of_no_area_claim_edges: measured
//              10.4/255 where 2/255 was promised)
//   778808     a .glb UV sphere without normals: its seam's two columns of
//              points are 1e-16 apart, not equal, and took a normal each
//              (weld_cells_sided_at_round_numbers: measured 3.7/255 of 2/255)
//   1766301529 a sphere at phong/9 beside the image's right edge, its outline
//              just outside it, and 1766302530, one above its top row: the border
//              pixels kept in the interior measured 15.9/255 and 21.6/255 where
//              8/255 was promised (silhouette_beyond_frame_ignored)
//   374549726  a sphere at phong/10 cutting through a mesh UV sphere, and
//   1797882000 one at phong/21 through an OBJ mesh: the curve where they meet
//              moved by the sphere's chord over sin θ (measured 9.8/255 and
//              14.7/255 where 8/255 was promised; crossing_step_dropped)
using SeedParam = std::tuple<long, Backend>;
class AutoPromiseSeedGLTest : public testing::TestWithParam<SeedParam> {};

TEST_P(AutoPromiseSeedGLTest, KeepsThePromise) {
    const auto& [seed, backend] = GetParam();
    const PromiseCase result = runPromiseCase(rendererFor(backend), test::randomScene(std::uint64_t(seed)));
    ASSERT_TRUE(result.parsed) << result.line();
    EXPECT_FALSE(result.brokenPromise()) << result.line();
    EXPECT_LT(result.objectOverPromise, 0) << result.line();
}

INSTANTIATE_TEST_SUITE_P(Seeds, AutoPromiseSeedGLTest,
                         testing::Combine(testing::Values(999172604L, 424500L, 424323L, 179506850L, 777216L, 778808L, 1766301529L,
                                                          1766302530L, 374549726L, 1797882000L),
                                          testing::Values(Backend::Egl, Backend::OsMesa)),
                         [](const testing::TestParamInfo<SeedParam>& p) {
                             return std::to_string(std::get<0>(p.param)) + "_" + toString(std::get<1>(p.param));
                         });

// Named regressions: a spot whose cone falls between the vertices of a
// surface. Over a two-triangle mesh quad no vertex is lit, so per-vertex
// shading loses the lit disc entirely; over a plane the planner tessellates.
using NamedParam = std::tuple<std::string, Backend>;
class AutoPromiseNamedGLTest : public testing::TestWithParam<NamedParam> {};

TEST_P(AutoPromiseNamedGLTest, SpotConeBetweenVerticesKeepsThePromise) {
    const auto& [name, backend] = GetParam();
    const test::RandomSceneOptions size{128, 96};
    const std::string json = name == "spot_over_mesh_quad" ? test::spotOverMeshQuadScene(size) : test::spotOverPlaneScene(size);
    Scene scene = test::sceneFrom(json);
    Comparison comparison = renderMethodForComparison(rendererFor(backend), scene);
    const ReferenceFrame reference = renderReference(scene);
    measureAgainstReference(comparison, reference);
    // The lit disc is in the reference: kd·f_ang·Il reaches 0.8 at its centre,
    // against 0.9·0.1·0.2 of ambient outside it.
    float peak = 0.0f;
    for (float value : reference.image.floats) peak = std::max(peak, value);
    ASSERT_GT(peak, 0.5f) << "the spot's disc should be in the reference";
    const ScenePlan& plan = comparison.plan;
    if (plan.withinBudget) {
        EXPECT_LE(comparison.interior.maxError, scene.render.maxError)
            << "promised " << plan.predictedError * 255.0 << "/255, measured " << comparison.interior.maxError * 255.0
            << "/255 at (" << comparison.interior.worstX << ", " << comparison.interior.worstRow << "); plan "
            << plan.header();
    } else {
        // "Cannot be met" must be true: Phong shading (exact normals on a flat
        // floor) is measured, and must not meet the budget either.
        Scene phong = scene;
        phong.render.shading = ShadingMethod::Phong;
        Comparison forced = renderMethodForComparison(rendererFor(backend), phong);
        measureAgainstReference(forced, reference);
        EXPECT_GT(forced.interior.maxError, scene.render.maxError)
            << "warned \"cannot be met\" (predicted " << plan.predictedError * 255.0 << "/255; plan " << plan.header()
            << "), but Phong shading measures " << forced.interior.maxError * 255.0 << "/255";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, AutoPromiseNamedGLTest,
                         testing::Combine(testing::Values("spot_over_mesh_quad", "spot_over_plane"),
                                          testing::Values(Backend::Egl, Backend::OsMesa)),
                         [](const testing::TestParamInfo<NamedParam>& p) {
                             return std::get<0>(p.param) + "_" + toString(std::get<1>(p.param));
                         });

// The highlight's step at the terminator (docs/error-budget.md): both
// renderers drop the specular term where N·L ≤ 0, so a broad highlight lit
// from behind ends in a step where N·L = 0. There R = −L, R·V = −L·V, and the
// step is ks · Il · (−L·V)^n: a unit sphere seen from +z, a directional light
// from behind and to the right, L = (1, 0, −1)/√2, −L·V = 1/√2, n = 1, ks 0.8:
// 0.8/√2 = 0.566. A chord that moves the terminator across a pixel's centre
// flips that pixel by the step; at level 16 some pixels flip, and an
// error model blind to the step promises 8/255 there (with the step: 151.7/255,
// measured 170.7/255 at the rim, where the chord's grazing terms fall short
// of what it moves; not asserted here).
std::string litFromBehind(const std::string& render) {
    return R"({"image": {"width": 128, "height": 96},
        "camera": {"position": [0, 0, 4], "target": [0, 0, 0], "fov_y": 40}, "ambient": 0.1,
        "lights": [{"type": "directional", "direction": [-1, 0, 1]}],
        "render": )" + render + R"(,
        "objects": [{"type": "sphere", "radius": 1, "material": {"ka": 0.2, "kd": 0.2, "ks": 0.8, "shininess": 1}}]})";
}

class TerminatorStepGLTest : public testing::TestWithParam<Backend> {};

// The highlight's step where N·L crosses 0 is a discontinuity of the
// equation: the comparison leaves the pixels beside it out of the interior
// (ReferenceFrame::lightEdgeMask) and counts them. The step is there, on
// those pixels; the model never predicts less than the interior measures at
// any level; and once the chord moves the terminator by under half a pixel
// the step is not charged, so auto promises the budgets a fine level meets.
TEST_P(TerminatorStepGLTest, TheHighlightsStepAtTheTerminatorIsALightEdge) {
    GLRenderer& renderer = rendererFor(GetParam());
    // The reference draws the exact sphere whatever the method or the level: one frame for all.
    const ReferenceFrame reference = renderReference(test::sceneFrom(litFromBehind(R"({"shading": "phong"})")));
    const double step = 0.8 * std::pow(1.0 / std::sqrt(2.0), 1.0);

    // Everything but the light's edge: where the step must be.
    std::vector<bool> allButTheEdge = reference.lightEdgeMask();
    const std::vector<bool> silhouette = reference.silhouetteMask();
    for (std::size_t i = 0; i < allButTheEdge.size(); ++i) allButTheEdge[i] = !allButTheEdge[i] || silhouette[i];
    for (int level : {16, 24, 32, 64}) {
        SCOPED_TRACE("level " + std::to_string(level));
        Comparison fixed = renderMethodForComparison(
            renderer, test::sceneFrom(litFromBehind(R"({"shading": "phong", "tessellation": )" + std::to_string(level) + "}")));
        measureAgainstReference(fixed, reference);
        EXPECT_GT(fixed.lightEdgePixels, 50) << "the terminator under the highlight should be a light edge";
        if (level == 16) {
            // The scene is what it says: pixels beside the terminator flip by the step.
            EXPECT_GT(compareImages(fixed.methodImage, reference.image, &allButTheEdge).maxError, 0.9 * step);
        }
        EXPECT_GE(fixed.plan.predictedError, fixed.interior.maxError)
            << "predicted " << fixed.plan.predictedError * 255.0 << "/255, measured " << fixed.interior.maxError * 255.0
            << "/255; plan " << fixed.plan.header();
        if (level >= 32) {
            EXPECT_LT(fixed.plan.predictedError, 0.25 * step) << "the step charged at a fine level";
        }
    }

    // On auto, a plan that promises the budget must meet it; the coarser
    // budgets are met at a fine level, and promised.
    for (double steps : {0.5, 2.0, 8.0}) {
        SCOPED_TRACE("max_error " + std::to_string(steps) + "/255");
        const Scene scene = test::sceneFrom(litFromBehind(R"({"shading": "auto", "tessellation": "auto", "max_error": )" +
                                                          std::to_string(steps / 255.0) + "}"));
        Comparison comparison = renderMethodForComparison(renderer, scene);
        measureAgainstReference(comparison, reference);
        if (steps >= 2.0) test::expectPromisedAndKept(comparison, scene.render.maxError);
        else test::expectKeptIfPromised(comparison, scene.render.maxError);
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, TerminatorStepGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

// A curved surface cutting through another object (docs/error-budget.md):
// the GL path draws the curve where the two meet where the triangles meet.
// Here a sphere of radius 10 lies 9.95 below a floor, its cap through it: the
// two normals meet at acos 0.995 (5.7°) on the cap's rim, a circle of radius
// 1 in front of the eye, and the sphere's chord moves the rim by δ/sin θ,
// ten times its depth. Planned on the sphere's own terms (phong/37 before the
// crossing was modelled) it promised 8/255 and measured 118/255, the red cap
// against the blue floor in a ring of pixels inside the rim; the plan must
// now refine the sphere until the rim stays within the pixel left out.
std::string sphereCapThroughFloor() {
    return R"({"image": {"width": 128, "height": 96},
        "camera": {"position": [0, 2.2, 3.2], "target": [0, 0.3, 0], "fov_y": 45},
        "ambient": 0.1, "lights": [{"type": "directional", "direction": [-0.3, -1, -0.4]}],
        "render": {"max_error": 0.0314},
        "objects": [{"type": "sphere", "center": [0, -9.95, 0], "radius": 10, "material": {"color": [0.9, 0.3, 0.2], "ks": 0.3}},
                    {"type": "plane", "center": [0, 0, 0], "normal": [0, 1, 0], "size": 6,
                     "material": {"color": [0.2, 0.3, 0.9], "ks": 0}}]})";
}

class SurfaceCrossingGLTest : public testing::TestWithParam<Backend> {};

TEST_P(SurfaceCrossingGLTest, ASphereCapThroughAFloorKeepsThePromise) {
    GLRenderer& renderer = rendererFor(GetParam());
    const Scene scene = test::sceneFrom(sphereCapThroughFloor());
    const ReferenceFrame reference = renderReference(scene);
    Comparison comparison = renderMethodForComparison(renderer, scene);
    measureAgainstReference(comparison, reference);
    test::expectPromisedAndKept(comparison, scene.render.maxError);
    for (std::size_t o = 0; o < comparison.objectInteriorMax.size(); ++o) {
        EXPECT_LE(comparison.objectInteriorMax[o], comparison.plan.objects[o].predictedError)
            << "/objects/" << o << "; plan " << comparison.plan.header();
    }

    // The scene is what it says: at the level the sphere alone needs, the
    // rim strays and the ring between shows the floor.
    Scene coarse = scene;
    coarse.objects[0].tessellation = TessellationLevel{37};
    coarse.objects[0].shading = ShadingMethod::Phong;
    Comparison fixed = renderMethodForComparison(renderer, coarse);
    measureAgainstReference(fixed, reference);
    EXPECT_GT(fixed.interior.maxError, 0.2) << "the rim should stray at phong/37";
    EXPECT_GE(fixed.plan.predictedError, fixed.interior.maxError) << fixed.plan.header();
}

INSTANTIATE_TEST_SUITE_P(Backends, SurfaceCrossingGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
