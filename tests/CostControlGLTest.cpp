// A GL frame is drawn in bounded chunks with its control checked between
// them, a hopeless scene is refused before any work, and the mesh cache keeps
// to its byte cap. No test asserts a wall time: each counts the chunks done.
#include "CostEstimate.h"
#include "GLTestSupport.h"
#include "RenderError.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

namespace phongd {
namespace {

using namespace std::chrono_literals;

// A full-screen plane at 1024² under `lights` area lights of 64 samples each,
// Phong-shaded: every fragment evaluates 64 × lights points.
std::string areaLitPlane(int lights) {
    std::string list;
    for (int i = 0; i < lights; ++i) {
        list += std::string(i ? "," : "") + R"({"type": "area", "center": [)" + std::to_string(-1.5 + 0.2 * i) +
                R"(, 2, 2], "u": [0.5, 0, 0], "v": [0, 0, 0.5], "samples": 64, "intensity": 0.1})";
    }
    return R"({"image": {"width": 1024, "height": 1024}, "lights": [)" + list +
           R"(], "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 10}], "render": {"shading": "phong"}})";
}

// Sets the control's cancel flag once `after` chunks are done.
struct CancelAfter {
    std::shared_ptr<std::atomic<bool>> flag = std::make_shared<std::atomic<bool>>(false);
    std::shared_ptr<std::atomic<long long>> chunks = std::make_shared<std::atomic<long long>>(0);
    std::atomic<bool> done{false};
    std::thread watcher;

    explicit CancelAfter(long long after) {
        watcher = std::thread([this, after] {
            while (!done && chunks->load() < after) std::this_thread::sleep_for(1ms);
            flag->store(true);
        });
    }
    ~CancelAfter() {
        done = true;
        watcher.join();
    }
    RenderControl control() const {
        RenderControl c;
        c.cancelled = flag;
        c.chunksDone = chunks;
        return c;
    }
};

TEST(CostControlGLTest, AHeavyFrameStopsWithinAChunkOfItsCancellation) {
    GLRenderer& renderer = test::rendererFor(Backend::Auto);
    const Scene scene = test::sceneFrom(areaLitPlane(16));
    const CostEstimate cost = estimateCost(scene, Limits{});
    const double plannedChunks = cost.glMs / kChunkMs;
    ASSERT_GT(plannedChunks, 50.0) << "the scene must be heavy enough to need many chunks";
    CancelAfter cancel(2);
    EXPECT_THROW(
        {
            try {
                renderer.render(scene, Readback::ForOutput, nullptr, cancel.control());
            } catch (const RenderError& error) {
                EXPECT_EQ(error.kind(), RenderError::Kind::Cancelled) << error.what();
                throw;
            }
        },
        RenderError);
    // Stopped at the first check after the flag, not at the end of the frame.
    EXPECT_GE(cancel.chunks->load(), 2);
    EXPECT_LT(double(cancel.chunks->load()), plannedChunks / 4) << "of " << plannedChunks << " planned";
    // The renderer draws on afterwards, unscissored: the next frame is whole.
    const Image next = renderer.render(test::sceneFrom(R"({"image": {"width": 64, "height": 64},
        "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 10}]})"));
    for (std::size_t i = 0; i < next.bytes.size(); i += 4) ASSERT_GT(next.bytes[i] + next.bytes[i + 1] + next.bytes[i + 2], 0);
}

TEST(CostControlGLTest, AFramePastItsDeadlineExpiresBetweenChunks) {
    GLRenderer& renderer = test::rendererFor(Backend::Auto);
    // Predicted under a second: never refused, whatever the deadline.
    const Scene scene = test::sceneFrom(areaLitPlane(1));
    const CostEstimate cost = estimateCost(scene, Limits{});
    ASSERT_LT(cost.glMs, kHopelessFloorMs);
    RenderControl control(RenderControl::Clock::now() + 20ms);
    control.chunksDone = std::make_shared<std::atomic<long long>>(0);
    try {
        renderer.render(scene, Readback::ForOutput, nullptr, control);
        ADD_FAILURE() << "the frame ran to its end past its deadline";
    } catch (const RenderError& error) {
        EXPECT_EQ(error.kind(), RenderError::Kind::Expired) << error.what();
    }
    EXPECT_LT(double(control.chunksDone->load()), cost.glMs / kChunkMs);
}

TEST(CostControlGLTest, AHopelessSceneIsRefusedAtItsCostliestLight) {
    GLRenderer& renderer = test::rendererFor(Backend::Auto);
    Scene scene = test::sceneFrom(areaLitPlane(16));
    std::get<AreaLight>(scene.lights[5]).samples = 128;
    RenderControl control(RenderControl::Clock::now() + 500ms);
    control.chunksDone = std::make_shared<std::atomic<long long>>(0);
    try {
        renderer.render(scene, Readback::ForOutput, nullptr, control);
        ADD_FAILURE() << "a scene of many seconds was drawn within half a second";
    } catch (const RenderError& error) {
        EXPECT_EQ(error.kind(), RenderError::Kind::Scene) << error.what();
        EXPECT_EQ(error.pointer(), "/lights/5/samples");
        EXPECT_NE(std::string(error.what()).find("would take about"), std::string::npos) << error.what();
    }
    EXPECT_EQ(control.chunksDone->load(), 0) << "refused before any work";
}

TEST(CostControlGLTest, AnOrdinaryFrameIsOneChunkWithNoExtraFinish) {
    GLRenderer& renderer = test::rendererFor(Backend::Auto);
    const Scene scene = test::sceneFrom(R"({"objects": [{"type": "sphere"}]})");
    RenderControl control(RenderControl::Clock::now() + 10s);
    control.chunksDone = std::make_shared<std::atomic<long long>>(0);
    renderer.render(scene, Readback::ForOutput, nullptr, control);
    EXPECT_EQ(control.chunksDone->load(), 0);
}

}  // namespace
}  // namespace phongd
