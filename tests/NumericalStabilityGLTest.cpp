// Numerical failures phongd fixes rather than documents (docs/stability.md,
// "Numerical failures, fixed"): each scene of tests/stability/ named here is
// rendered on every backend and compared with the reference, which computes in
// double and has no depth buffer. Each must come out within the ordinary
// bound of a flat-shaded scene: no NaN or Inf, every value in [0, 1], interior
// mean error ≤ 2/255.
#include "GLTestSupport.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <memory>
#include <tuple>
#include <string>

#ifndef PHONGD_STABILITY_DIR
#error "PHONGD_STABILITY_DIR must name tests/stability"
#endif

namespace phongd {
namespace {

using test::rendererFor;

// Planes and flat-lit faces are exact under every method: what is left is
// the 8-bit step of the driver's arithmetic, far under this. Before the fixes
// these scenes measured 41 to 65/255 (z-fighting stripes).
constexpr double kOrdinaryMean = 2.0 / 255.0;

Scene stabilityScene(const std::string& name) {
    return test::sceneFrom(test::readSceneFile(PHONGD_STABILITY_DIR, name));
}

// NaN, Inf or a value outside [0, 1] anywhere in a float frame, as text; empty: none.
std::string badValue(const Image& image) {
    for (std::size_t i = 0; i < image.floats.size(); ++i) {
        const float v = image.floats[i];
        if (!std::isfinite(v) || v < 0.0f || v > 1.0f) {
            return "value " + std::to_string(v) + " at pixel " + std::to_string(i / 4) + ", channel " +
                   std::to_string(i % 4);
        }
    }
    return "";
}

void expectOrdinary(GLRenderer& renderer, const Scene& scene, double meanBound = kOrdinaryMean) {
    const Comparison c = compareWithReference(renderer, scene);
    ASSERT_EQ(c.methodImage.pixels, Image::Pixels::RgbaFloat);
    EXPECT_EQ(badValue(c.methodImage), "");
    ASSERT_GT(c.interior.pixels, 1000) << "almost no interior to measure";
    EXPECT_LE(c.interior.meanError, meanBound) << "worst at (" << c.interior.worstX << ", " << c.interior.worstRow
                                               << "), max " << c.interior.maxError;
}

class NumericalStabilityGLTest : public testing::TestWithParam<Backend> {
protected:
    GLRenderer& renderer() { return rendererFor(GetParam()); }
};

// A renderer of the test's backend with reversed-Z off: GL's standard depth
// convention, as on a driver without glClipControl.
std::unique_ptr<GLRenderer> fallbackRenderer(Backend backend) {
    ContextOptions options;
    options.backend = backend;
    GLRendererOptions rendererOptions = GLRendererOptions::oneFrame();
    rendererOptions.reversedDepth = false;
    return std::make_unique<GLRenderer>(options, Limits{}, rendererOptions);
}

// Two planes 2 mm apart seen from 4 m, near 10⁻⁴ and 10⁻⁵, far 10⁵: a 24-bit
// depth buffer under the standard projection has one value for both.
TEST_P(NumericalStabilityGLTest, PlanesTwoMillimetresApartAtNear1e4) {
    expectOrdinary(renderer(), stabilityScene("depth_near_1e-4"));
}

TEST_P(NumericalStabilityGLTest, PlanesTwoMillimetresApartAtNear1e5) {
    expectOrdinary(renderer(), stabilityScene("depth_near_1e-5"));
}

// The same scene, camera and light translated by 10⁵: float positions there
// are 8 mm apart, so the scene must be drawn relative to the camera.
TEST_P(NumericalStabilityGLTest, SceneFarFromTheOrigin) {
    expectOrdinary(renderer(), stabilityScene("far_from_origin"));
}

// And it renders as the scene at the origin does, pixel for pixel, up to float rounding.
TEST_P(NumericalStabilityGLTest, TranslationBy1e5ChangesNoPixel) {
    Scene near = stabilityScene("depth_near_1e-4");
    const Image atOrigin = renderer().render(near, Readback::Float);
    const Image translated = renderer().render(stabilityScene("far_from_origin"), Readback::Float);
    ASSERT_EQ(atOrigin.floats.size(), translated.floats.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < atOrigin.floats.size(); ++i) {
        worst = std::max(worst, double(std::fabs(atOrigin.floats[i] - translated.floats[i])));
    }
    // 10⁻³: a few float ulps of the shading at 10⁵ (the scene's light is
    // specified to 10⁻¹¹ relative there) — far under one 8-bit step.
    EXPECT_LE(worst, 1e-3);
}

// Without glClipControl (or with reversed-Z off) near and far are fitted to
// the visible objects' bounds: planes 1 wide, 2 mm apart, from 4 m, near 10⁻⁵.
TEST_P(NumericalStabilityGLTest, FallbackFitsNearAndFarToTheObjects) {
    expectOrdinary(*fallbackRenderer(GetParam()), stabilityScene("depth_fitted_near_1e-5"));
}

// The fallback cannot hold two planes 10 wide, 2 mm apart, at near 10⁻⁴:
// their bounding spheres reach behind the eye, so near stays 10⁻⁴, and the
// frame says so in the plan's depth warning (Phongd-Warning).
TEST_P(NumericalStabilityGLTest, FallbackWarnsWhereTheFitCannotHelp) {
    // Reversed-Z holds it: no warning. (The shared renderer first: a GL test
    // process that has made and destroyed an EGL renderer of its own finds the
    // shared EGL renderer's framebuffers gone, as on main; ctest runs each
    // test in a process of its own.)
    renderer().render(stabilityScene("depth_near_1e-4"), Readback::Float);
    EXPECT_EQ(renderer().lastPlan().depthWarning, "");
    const std::unique_ptr<GLRenderer> fallback = fallbackRenderer(GetParam());
    fallback->render(stabilityScene("depth_near_1e-4"), Readback::Float);
    EXPECT_NE(fallback->lastPlan().depthWarning.find("raise camera.near"), std::string::npos)
        << fallback->lastPlan().depthWarning;
}

TEST_P(NumericalStabilityGLTest, ReversedDepthIsWhatTheDriversHere) {
    // Mesa's llvmpipe has GL 4.5 through EGL and OSMesa alike; a driver
    // without glClipControl takes the fallback above.
    EXPECT_TRUE(renderer().info().clipControl) << renderer().info().version;
}

// Scenes that stress the arithmetic rather than the depth buffer: extreme
// scales, exponents, intensities, degenerate geometry. Each within the
// ordinary bound on every backend, with no NaN or Inf and every value in [0, 1].
class NumericalCaseGLTest : public testing::TestWithParam<std::tuple<const char*, Backend>> {};

TEST_P(NumericalCaseGLTest, WithinTheOrdinaryBound) {
    const auto [name, backend] = GetParam();
    expectOrdinary(rendererFor(backend), stabilityScene(name));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NumericalCaseGLTest,
    testing::Combine(testing::Values("far_from_origin_near_0.5", "tiny_object", "huge_object", "stretched_scale",
                                     "extreme_shininess", "extreme_spot_and_attenuation", "over_bright",
                                     "grazing_light", "degenerate_triangles", "camera_inside_sphere",
                                     "emitter_crossing_surface"),
                     testing::Values(Backend::Egl, Backend::OsMesa)),
    [](const testing::TestParamInfo<NumericalCaseGLTest::ParamType>& p) {
        std::string name = std::string(std::get<0>(p.param)) + "_" + toString(std::get<1>(p.param));
        for (char& c : name) {
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        }
        return name;
    });

INSTANTIATE_TEST_SUITE_P(Backends, NumericalStabilityGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
