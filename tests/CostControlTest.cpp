// The reference ray caster checks its control per tile, and refuses a scene
// its estimate says is hopeless; the cost estimate names what to reduce.
// No test asserts a wall time: each counts the tiles done.
#include "CostEstimate.h"
#include "RenderError.h"
#include "TestSupport.h"
#include "ReferenceRenderer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

namespace phongd {
namespace {

using namespace std::chrono_literals;

TEST(CostControlTest, TheReferenceStopsWithinATileOfItsCancellation) {
    // 512² pixels × 16² rays: seconds of work in 1024 tiles of 16×16.
    const Scene scene = test::sceneFrom(R"({"objects": [{"type": "sphere"}],
        "render": {"shading": "reference", "reference_samples": 16}})");
    auto cancelled = std::make_shared<std::atomic<bool>>(false);
    RenderControl control;
    control.cancelled = cancelled;
    control.chunksDone = std::make_shared<std::atomic<long long>>(0);
    const int threads = 2;
    std::thread watcher([&] {
        while (control.chunksDone->load() < 3) std::this_thread::sleep_for(100us);
        cancelled->store(true);
    });
    try {
        renderReference(scene, 0, threads, control, referenceWork(estimateCost(scene, Limits{}, threads)));
        ADD_FAILURE() << "the reference rendered every tile after its cancellation";
    } catch (const RenderError& error) {
        EXPECT_EQ(error.kind(), RenderError::Kind::Cancelled) << error.what();
    }
    watcher.join();
    // Each thread finishes the tile it is in, and may start one more before
    // it sees the flag; far from the 1024 of the frame.
    EXPECT_LE(control.chunksDone->load(), 3 + 3 * threads);
}

TEST(CostControlTest, TheReferenceRefusesAHopelessSceneAtItsSamples) {
    // 67 million rays, each hit integrating an area light: many minutes.
    const Scene scene = test::sceneFrom(R"({"objects": [{"type": "sphere"}], "lights": [{"type": "area"}],
        "render": {"shading": "reference", "reference_samples": 16}})");
    RenderControl control(RenderControl::Clock::now() + 2s);
    control.chunksDone = std::make_shared<std::atomic<long long>>(0);
    try {
        renderReference(scene, 0, 0, control, referenceWork(estimateCost(scene, Limits{})));
        ADD_FAILURE() << "rendered";
    } catch (const RenderError& error) {
        EXPECT_EQ(error.kind(), RenderError::Kind::Scene) << error.what();
        EXPECT_EQ(error.pointer(), "/render/reference_samples");
    }
    EXPECT_EQ(control.chunksDone->load(), 0);
}

TEST(CostControlTest, NoDeadlineNoRefusal) {
    RenderControl none;
    EXPECT_NO_THROW(refuseIfHopeless(1e12, "/image", none, "the render"));
    RenderControl near(RenderControl::Clock::now() + 1ms);
    EXPECT_NO_THROW(refuseIfHopeless(kHopelessFloorMs, "/image", near, "the render"));
    EXPECT_THROW(refuseIfHopeless(kHopelessFloorMs + 1.0, "/image", near, "the render"), RenderError);
}

TEST(CostControlTest, TheEstimateGrowsWithPixelsLightsAndTriangles) {
    // One method and level throughout, so that only the pixels, the lights or
    // the triangles change (the planner would choose finer levels for more pixels).
    const Scene small = test::sceneFrom(R"({"image": {"width": 256, "height": 256}, "objects": [{"type": "sphere"}],
        "render": {"shading": "phong", "tessellation": 32}})");
    const Scene large = test::sceneFrom(R"({"image": {"width": 2048, "height": 2048}, "objects": [{"type": "sphere"}],
        "render": {"shading": "phong", "tessellation": 32}})");
    const Scene lit = test::sceneFrom(R"({"image": {"width": 256, "height": 256}, "objects": [{"type": "sphere"}],
        "lights": [{"type": "area", "samples": 256}], "render": {"shading": "phong", "tessellation": 32}})");
    const Scene fine = test::sceneFrom(R"({"image": {"width": 256, "height": 256}, "objects": [{"type": "sphere"}],
        "render": {"tessellation": 512, "shading": "gouraud"}})");
    const Limits limits;
    const CostEstimate base = estimateCost(small, limits);
    // 64 times the pixels; the frame's fixed part and the sphere's 2,048
    // triangles, which do not grow with the image, are about half of the
    // small frame (plan/GlCostConstants.h), so over 16 times, not 64.
    EXPECT_GT(estimateCost(large, limits).glMs, 16 * base.glMs);
    EXPECT_GT(estimateCost(lit, limits).glMs, 10 * base.glMs);
    EXPECT_EQ(estimateCost(lit, limits).glPointer, "/lights/0/samples");
    EXPECT_GT(estimateCost(fine, limits).glMs, 10 * base.glMs);
    EXPECT_EQ(estimateCost(fine, limits).glPointer, "/objects/0");
    // At 2048² the pixels dominate (at 256² the sphere's triangles are as dear).
    EXPECT_EQ(estimateCost(large, limits).glPointer, "/image");
    // Nothing in view costs nothing but the image itself.
    const Scene behind = test::sceneFrom(R"({"objects": [{"type": "sphere", "center": [0, 0, 10]}]})");
    EXPECT_EQ(estimateCost(behind, limits).triangles, 0);
}

// A mesh's parts and textures enter the GL estimate (plan/CostEstimate.cpp):
// a draw call per part after the first, a textured part's upload per texel
// and its fragments' sampling, all only where the texture is drawn (the mesh
// has texture coordinates).
TEST(CostControlTest, AMeshsPartsAndTexturesAreCounted) {
    const Scene plain = test::sceneFrom(R"({"image": {"width": 256, "height": 256},
        "objects": [{"type": "mesh", "positions": [-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0],
                     "indices": [0, 1, 2, 0, 2, 3]}], "render": {"shading": "phong"}})");
    const Limits limits;
    const CostEstimate base = estimateCost(plain, limits);
    EXPECT_EQ(base.glPartMs, 0.0);

    Scene parted = plain;
    auto& mesh = std::get<TriangleMesh>(parted.objects[0].shape);
    mesh.parts = {MeshPart{0, 1, Material{}}, MeshPart{1, 1, Material{}}};
    const CostEstimate twoParts = estimateCost(parted, limits);
    EXPECT_NEAR(twoParts.glPartMs, 0.002, 1e-9) << "one draw call beyond the first, 2 µs";
    EXPECT_NEAR(twoParts.glMs - base.glMs, twoParts.glPartMs, 1e-9);

    auto texture = std::make_shared<Texture>();
    texture->width = texture->height = 1024;
    mesh.parts[1].material.colorTexture = texture;
    EXPECT_NEAR(estimateCost(parted, limits).glPartMs, twoParts.glPartMs, 1e-9)
        << "no texture coordinates: the texture is not drawn, nor counted";
    mesh.texcoords = {0, 0, 1, 0, 1, 1, 0, 1};
    const CostEstimate textured = estimateCost(parted, limits);
    // 1024² texels uploaded at 1 ns, and half the fragments (one part of
    // two triangles) sampled at 2 ns.
    const double upload = 1024.0 * 1024.0 * 1e-6;
    EXPECT_NEAR(textured.glPartMs, twoParts.glPartMs + upload + 2e-6 * textured.fragments / 2.0, 1e-9);
    EXPECT_NEAR(textured.objectGlMs[0] - twoParts.objectGlMs[0], textured.glPartMs - twoParts.glPartMs, 1e-9);
}

}  // namespace
}  // namespace phongd
