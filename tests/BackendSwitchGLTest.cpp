// EGL's and OSMesa's renderers in one process, taking turns on one thread:
// each draws its own frames, whichever drew last, and a renderer made after
// the other backend drew works too (gl/context/GLContext.h,
// switchThreadBackend, says why that needs care). Renderers of its own, made
// here in a fixed order, so that the test does not depend on which tests ran
// before it in the process.
#include "GLRenderer.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace phongd {
namespace {

using test::sceneFrom;

std::unique_ptr<GLRenderer> makeRenderer(Backend backend) {
    ContextOptions options;
    options.backend = backend;
    GLRendererOptions rendererOptions;
    rendererOptions.warmUp = false;  // one small scene is drawn; its programs compile at first use
    return std::make_unique<GLRenderer>(options, Limits{}, rendererOptions);
}

// A lit sphere on black: the centre is lit, the corner is background.
const char* const kScene = R"({"image": {"width": 48, "height": 48}, "objects": [{"type": "sphere"}]})";

const char* const kOtherScene = R"({"image": {"width": 32, "height": 24},
    "lights": [{"type": "spot", "position": [0, 2, 2], "direction": [0, -1, -1], "cutoff": 30, "intensity": 1}],
    "objects": [{"type": "box", "size": [1, 1, 1]}], "render": {"shading": "flat", "tessellation": 3}})";

void expectSameFrame(const Image& frame, const Image& first, const std::string& what) {
    ASSERT_EQ(frame.floats.size(), first.floats.size()) << what;
    EXPECT_GT(frame.at(24, 24, 0), 0.1f) << what << ": the sphere's centre is not lit";
    EXPECT_EQ(frame.at(0, 0, 0), 0.0f) << what << ": the corner is not background";
    std::size_t differing = 0;
    for (std::size_t i = 0; i < frame.floats.size(); ++i) differing += frame.floats[i] != first.floats[i];
    EXPECT_EQ(differing, 0u) << what << ": channels differing from the backend's first frame";
}

TEST(BackendSwitchGLTest, EglAndOsMesaRenderersTakeTurnsOnOneThread) {
    const Scene scene = sceneFrom(kScene);
    auto egl = makeRenderer(Backend::Egl);
    const Image eglFirst = egl->render(scene, Readback::Float);
    auto osmesa = makeRenderer(Backend::OsMesa);
    // Another scene first, so that the two contexts' GL names differ: a frame
    // drawn by EGL's renderer into OSMesa's context then fails, or comes out
    // wrong, rather than drawing OSMesa's objects that happen to match its own.
    osmesa->render(sceneFrom(kOtherScene), Readback::Float);
    const Image osmesaFirst = osmesa->render(scene, Readback::Float);
    // Both lit where they should be: the comparisons below are with these.
    expectSameFrame(eglFirst, eglFirst, "EGL's first frame");
    expectSameFrame(osmesaFirst, osmesaFirst, "OSMesa's first frame");

    // Back to the EGL context that EGL still holds current.
    try {
        expectSameFrame(egl->render(scene, Readback::Float), eglFirst, "EGL after OSMesa drew");
        // A new EGL context, made after OSMesa drew, and the old one after it.
        auto secondEgl = makeRenderer(Backend::Egl);
        expectSameFrame(secondEgl->render(scene, Readback::Float), eglFirst, "a second EGL renderer");
        expectSameFrame(osmesa->render(scene, Readback::Float), osmesaFirst, "OSMesa after two EGL renderers");
        expectSameFrame(egl->render(scene, Readback::Float), eglFirst, "the first EGL renderer again");
        // OSMesa's renderer goes while an EGL context is bound: EGL's binding stays.
        osmesa.reset();
        expectSameFrame(secondEgl->render(scene, Readback::Float), eglFirst, "EGL after OSMesa's renderer went");
    } catch (const std::exception& error) {
        FAIL() << error.what();
    }
}

}  // namespace
}  // namespace phongd
