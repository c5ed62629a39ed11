// The reference ray caster linked alone: this executable links the reference's
// library and what it may link (api, geometry, frame; cmake/LinkRules.cmake)
// and nothing of the planner or the GL path, so a reference that came to call
// either fails to link here. What it renders is checked, not just that it runs.
#include "ReferenceRenderer.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <chrono>
#include <memory>

namespace phongd {
namespace {

using namespace std::chrono_literals;

const char* const kLitSphere = R"({"image": {"width": 32, "height": 32, "background": [0.25, 0.5, 0.75]},
    "objects": [{"type": "sphere", "radius": 1}],
    "lights": [{"type": "point", "position": [2, 3, 5]}]})";

TEST(ReferenceAloneTest, RendersTheSphereOnItsBackground) {
    const Scene scene = test::sceneFrom(kLitSphere);
    const ReferenceFrame frame = renderReference(scene, 1, 1);
    ASSERT_EQ(frame.image.width, 32);
    ASSERT_EQ(frame.image.height, 32);
    // The corner sees the background, exactly; the centre the lit sphere.
    EXPECT_EQ(frame.objectAtCentre.front(), -1);
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(frame.image.at(0, 0, c), float(scene.image.background[c]));
    EXPECT_EQ(frame.objectAtCentre[16 * 32 + 16], 0);
    float centre = 0.0f, background = 0.0f;
    for (int c = 0; c < 3; ++c) {
        centre += frame.image.at(16, 16, c);
        background += frame.image.at(0, 0, c);
    }
    EXPECT_GT(std::abs(centre - background), 0.05f);
}

TEST(ReferenceAloneTest, RefusesTheWorkItsCallerPredictsHopeless) {
    const Scene scene = test::sceneFrom(kLitSphere);
    RenderControl control(RenderControl::Clock::now() + 1s);
    control.chunksDone = std::make_shared<std::atomic<long long>>(0);
    const PredictedWork hopeless{60.0 * kHopelessFloorMs, "/render/reference_samples"};
    try {
        renderReference(scene, 0, 1, control, hopeless);
        ADD_FAILURE() << "rendered";
    } catch (const RenderError& error) {
        EXPECT_EQ(error.kind(), RenderError::Kind::Scene) << error.what();
        EXPECT_EQ(error.pointer(), "/render/reference_samples");
    }
    EXPECT_EQ(control.chunksDone->load(), 0);
    // Work predicted small is drawn, in tiles (no deadline here: a loaded
    // machine must not make this render late).
    RenderControl counted;
    counted.chunksDone = std::make_shared<std::atomic<long long>>(0);
    EXPECT_NO_THROW(renderReference(scene, 0, 1, counted, PredictedWork{1.0, "/image"}));
    EXPECT_GT(counted.chunksDone->load(), 0);
}

}  // namespace
}  // namespace phongd
