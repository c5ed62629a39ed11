// Triangles stacked on one another cost every layer they draw. The cost
// estimate counts those layers from the triangles themselves, so a frame of
// them is drawn in chunks and stops within one of its cancellation. No test
// asserts a wall time: each counts layers or chunks.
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

// `count` triangles that each cover the whole image (the default camera sees
// about ±1.25 at z = 0), from the back forward: every fragment of every one
// passes the depth test and is shaded.
std::string stackedTriangles(int count, int size) {
    std::string positions, indices;
    for (int i = 0; i < count; ++i) {
        const std::string z = std::to_string(-0.5 + 0.5 * i / count);
        positions += std::string(i ? "," : "") + "-6,-6," + z + ", 6,-6," + z + ", 0,9," + z;
        indices += std::string(i ? "," : "") + std::to_string(3 * i) + "," + std::to_string(3 * i + 1) + "," +
                   std::to_string(3 * i + 2);
    }
    return R"({"image": {"width": )" + std::to_string(size) + R"(, "height": )" + std::to_string(size) +
           R"(}, "objects": [{"type": "mesh", "positions": [)" + positions + R"(], "indices": [)" + indices +
           R"(]}], "render": {"shading": "phong"}})";
}

TEST(OverdrawGLTest, TheEstimateCountsEveryStackedLayer) {
    const Scene scene = test::sceneFrom(stackedTriangles(2000, 256));
    const CostEstimate cost = estimateCost(scene, Limits{});
    // Each triangle covers the image: 2,000 layers, halved for the back faces
    // a closed mesh would cull (the estimate errs low, never high).
    EXPECT_GE(cost.fragments, 1000.0 * 256 * 256 * 0.99);
    EXPECT_LE(cost.fragments, 2000.0 * 256 * 256);
    // One triangle is one layer at most.
    const CostEstimate one = estimateCost(test::sceneFrom(stackedTriangles(1, 256)), Limits{});
    EXPECT_LE(one.fragments, 256.0 * 256 * 1.01);
}

TEST(OverdrawGLTest, AStackOfTrianglesStopsWithinAChunkOfItsCancellation) {
    GLRenderer& renderer = test::rendererFor(Backend::Auto);
    // About 1.5 s of fragments on llvmpipe, drawn in one call before the estimate saw the layers.
    const Scene scene = test::sceneFrom(stackedTriangles(2000, 256));
    const double plannedChunks = estimateCost(scene, Limits{}).glMs / kChunkMs;
    ASSERT_GT(plannedChunks, 12.0);
    auto flag = std::make_shared<std::atomic<bool>>(false);
    RenderControl control;
    control.cancelled = flag;
    control.chunksDone = std::make_shared<std::atomic<long long>>(0);
    std::atomic<bool> done{false};
    std::thread watcher([&] {
        while (!done && control.chunksDone->load() < 2) std::this_thread::sleep_for(1ms);
        flag->store(true);
    });
    try {
        renderer.render(scene, Readback::ForOutput, nullptr, control);
        ADD_FAILURE() << "the frame was drawn whole after its cancellation";
    } catch (const RenderError& error) {
        EXPECT_EQ(error.kind(), RenderError::Kind::Cancelled) << error.what();
    }
    done = true;
    watcher.join();
    EXPECT_GE(control.chunksDone->load(), 2);
    EXPECT_LT(double(control.chunksDone->load()), plannedChunks / 3) << "of " << plannedChunks << " planned";
}

}  // namespace
}  // namespace phongd
