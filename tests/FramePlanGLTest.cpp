// One frame, one plan: a renderer whose limits are smaller than the defaults
// draws the plan its own limits allow, and a comparison admits, draws and
// chunks its reference on that same plan and its cost, never on a plan made
// with the default limits.
#include "FrameAnalysis.h"
#include "GLTestSupport.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace phongd {
namespace {

using test::sceneFrom;

// A shiny sphere filling a 128² image at a budget of 0.5/255: with the
// default limits the planner tessellates it finely (tens of thousands of
// triangles); with 3,000 triangles allowed it must stay coarser.
const char* kShinySphere = R"({"image": {"width": 128, "height": 128},
    "camera": {"position": [0, 0, 3], "target": [0, 0, 0], "fov_y": 45},
    "lights": [{"type": "point", "position": [2, 2, 3]}],
    "objects": [{"type": "sphere", "material": {"ks": 0.5, "shininess": 40}}]})";

constexpr long long kSmallTriangleLimit = 3000;

class FramePlanGLTest : public testing::TestWithParam<Backend> {
protected:
    static Limits smallLimits() {
        Limits limits;
        limits.maxTriangles = kSmallTriangleLimit;
        return limits;
    }
};

TEST_P(FramePlanGLTest, TheDefaultLimitsWouldPlanMoreTrianglesThanTheRendererAllows) {
    // The premise of the tests below: the limits change the plan.
    const Scene scene = sceneFrom(kShinySphere);
    const PlannedFrame unlimited = planFrame(scene, Limits{});
    EXPECT_GT(unlimited.cost.triangles, kSmallTriangleLimit) << unlimited.plan.header();
}

TEST_P(FramePlanGLTest, ARendererDrawsAndCostsThePlanOfItsOwnLimits) {
    ContextOptions options;
    options.backend = GetParam();
    GLRenderer renderer(options, smallLimits(), GLRendererOptions::oneFrame());
    const Scene scene = sceneFrom(kShinySphere);
    FrameTimings timings;
    renderer.render(scene, Readback::Float, &timings);
    const PlannedFrame planned = planFrame(scene, smallLimits());
    EXPECT_EQ(renderer.lastPlan().header(), planned.plan.header());
    EXPECT_LE(timings.triangles, kSmallTriangleLimit);
    EXPECT_EQ(planned.cost.triangles, timings.triangles) << "the cost counts the triangles drawn";
}

TEST_P(FramePlanGLTest, AComparisonAdmitsDrawsAndChunksOnTheRenderersPlan) {
    ContextOptions options;
    options.backend = GetParam();
    GLRenderer renderer(options, smallLimits(), GLRendererOptions::oneFrame());
    const Scene scene = sceneFrom(kShinySphere);
    const Comparison comparison = compareWithReference(renderer, scene);
    ASSERT_TRUE(comparison.frame);
    EXPECT_EQ(comparison.frame->analysis.limits.maxTriangles, kSmallTriangleLimit);
    EXPECT_EQ(comparison.plan.header(), comparison.frame->plan.header()) << "the GL half drew the admitted plan";
    EXPECT_LE(comparison.frame->cost.triangles, kSmallTriangleLimit);
    EXPECT_EQ(comparison.plan.header(), planFrame(scene, smallLimits()).plan.header());
}

INSTANTIATE_TEST_SUITE_P(Backends, FramePlanGLTest, testing::Values(Backend::Egl, Backend::OsMesa), test::backendName);

}  // namespace
}  // namespace phongd
