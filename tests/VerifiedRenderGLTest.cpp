// render.verify "full" (compare/VerifiedRender.h): a frame whose prediction
// is wrong is measured against the reference and escalated until it meets
// its budget; one the plan gets right is drawn once.
#include "GLTestSupport.h"
#include "ImageCompare.h"
#include "RandomScenes.h"
#include "SceneRenderer.h"
#include "TestSupport.h"
#include "VerifiedRender.h"

#include <gtest/gtest.h>

namespace phongd {
namespace {

using test::rendererFor;

class VerifiedRenderGLTest : public testing::TestWithParam<Backend> {};

// A frame over its budget: a shiny sphere whose shading and level the scene
// forces (Gouraud at level 6, its highlight narrower than a triangle: 90/255
// against 8/255). The loop measures, not predicts, so it raises what the
// measurement finds over the budget whoever chose it, until the frame meets it.
// (The loop's premise was once a frame the model gets wrong. The last such
// scene of the generator, 500003267, a sphere's outline just outside the
// image's bottom row, is now left out of the interior as a silhouette;
// 6,000 random cases on two fresh seeds found none other.)
std::string overItsBudget() {
    return R"({"image": {"width": 64, "height": 48}, "camera": {"position": [0, 0, 3]},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"type": "sphere", "shading": "gouraud", "tessellation": 6, "material": {"ks": 0.6, "shininess": 40}}],
        "render": {"max_error": 0.0314}})";
}

TEST_P(VerifiedRenderGLTest, AFrameOverItsBudgetIsEscalatedUntilItMeetsIt) {
    Scene scene = test::sceneFrom(overItsBudget());
    const double budget = scene.render.maxError;
    const ReferenceFrame reference = renderReference(scene);
    const std::vector<bool> mask = reference.notInteriorMask();
    GLRenderer& renderer = rendererFor(GetParam());

    // Unverified, the frame is over the budget, or this scene tests nothing.
    const double unverified = compareImages(renderer.render(scene, Readback::Float), reference.image, &mask).maxError;
    ASSERT_GT(unverified, 2.0 * budget) << renderer.lastPlan().header();
    const std::string unverifiedPlan = renderer.lastPlan().header();

    scene.render.verify = true;
    const VerifiedFrame frame = renderVerified(renderer, scene, Limits{});
    std::printf("[ verify   ] %s: %d frames, GL %.2f ms, reference %.1f ms, measured %.3g/255 (unverified %.3g/255), plan %s\n",
                toString(GetParam()), frame.frames, frame.glMs, frame.referenceMs, frame.measuredError * 255.0,
                unverified * 255.0, frame.plan.header().c_str());
    EXPECT_TRUE(frame.met);
    EXPECT_GE(frame.frames, 2) << "the first frame was over the budget";
    EXPECT_LE(frame.measuredError, budget);
    // Measured again here, independently of the loop's own figure.
    EXPECT_LE(compareImages(frame.image, reference.image, &mask).maxError, budget);
    EXPECT_NE(frame.plan.header(), unverifiedPlan) << "the loop changed nothing";
}

TEST_P(VerifiedRenderGLTest, AFrameWithinItsBudgetIsDrawnOnce) {
    Scene scene = test::sceneFrom(R"({"image": {"width": 64, "height": 48}, "camera": {"position": [0, 0, 3]},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"type": "sphere", "material": {"ks": 0}}], "render": {"verify": "full", "max_error": 0.0314}})");
    ASSERT_TRUE(scene.render.verify);
    const VerifiedFrame frame = renderVerified(rendererFor(GetParam()), scene, Limits{});
    EXPECT_TRUE(frame.met);
    EXPECT_EQ(frame.frames, 1);
    EXPECT_GT(frame.referenceMs, 0.0);
}

// Through SceneRenderer, the entry point of the CLI and the service: the
// header line says what was measured, and an unverified render has none.
TEST_P(VerifiedRenderGLTest, TheSceneRendererReportsTheMeasuredError) {
    ContextOptions options;
    options.backend = GetParam();
    SceneRenderer renderer(options, Limits{});
    Scene scene = test::sceneFrom(test::spotOverMeshQuadScene());
    renderer.render(scene);
    EXPECT_EQ(renderer.lastVerifiedHeader(), "");
    scene.render.verify = true;
    const Image image = renderer.render(scene);
    EXPECT_EQ(image.width, 64);
    EXPECT_NE(renderer.lastVerifiedHeader().find("met=true"), std::string::npos) << renderer.lastVerifiedHeader();
}

// What `phongd compare` reports for a verified scene: the comparison of the
// frame the loop ends on, so its interior max is the loop's measured error,
// within the budget, and its plan is the escalated one, not the first. The
// scene is the one over its budget above.
TEST_P(VerifiedRenderGLTest, TheComparisonIsTheLastFramesAgainstTheReference) {
    Scene scene = test::sceneFrom(overItsBudget());
    scene.render.verify = true;
    GLRenderer& renderer = rendererFor(GetParam());
    const std::string firstPlan = renderMethodForComparison(renderer, scene).plan.header();
    const VerifiedComparison verified = compareVerified(renderer, scene, Limits{});
    EXPECT_GE(verified.frame.frames, 2);
    EXPECT_TRUE(verified.frame.met);
    EXPECT_EQ(verified.comparison.interior.maxError, verified.frame.measuredError);
    EXPECT_LE(verified.comparison.interior.maxError, scene.render.maxError);
    EXPECT_EQ(verified.comparison.plan.header(), verified.frame.plan.header());
    EXPECT_NE(verified.comparison.plan.header(), firstPlan);
    EXPECT_EQ(verified.comparison.referenceImage.width, scene.image.width);
    EXPECT_GT(verified.comparison.referenceMs, 0.0);
    EXPECT_NE(verifiedHeader(verified.frame, scene.render.maxError).find("met=true"), std::string::npos);
}

TEST(VerifiedRenderParseGLTest, VerifyIsNoneOrFull) {
    EXPECT_FALSE(test::sceneFrom(R"({"objects": [{"type": "sphere"}]})").render.verify);
    EXPECT_TRUE(test::sceneFrom(R"({"objects": [{"type": "sphere"}], "render": {"verify": "full"}})").render.verify);
    const ParseResult bad = parseScene(R"({"objects": [{"type": "sphere"}], "render": {"verify": "yes"}})", Limits{});
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.problems.at(0).pointer, "/render/verify");
}

INSTANTIATE_TEST_SUITE_P(Backends, VerifiedRenderGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
