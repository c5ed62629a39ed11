// The golden catalogue (tests/golden/*.json): every scene drawn by flat,
// Gouraud and Phong shading on both backends, measured against the reference
// ray caster over the surfaces' interior (silhouettes and creases left out,
// where coverage decides), with a max and a mean bound per method.
#include "GLTestSupport.h"
#include "ImageCompare.h"
#include "SceneCatalogue.h"
#include "TestSupport.h"
#include "ReferenceRenderer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>

#ifndef PHONGD_GOLDEN_DIR
#error "PHONGD_GOLDEN_DIR must name tests/golden"
#endif

namespace phongd {
namespace {

using test::rendererFor;
using test::sceneFrom;

struct Bound {
    double maxError;
    double meanError;
};

// What each method measured against the reference over the interior of each
// scene (at "auto" tessellation and the default budget), in 8-bit steps
// (1/255 of linear intensity), rounded up to 0.01 step: on llvmpipe, where EGL
// and OSMesa give identical floats. Each scene's are in NAME.bounds beside
// NAME.json: {"flat": {"max": …, "mean": …}, "gouraud": …, "phong": …}; the
// scenes are the folder's *.json (SceneCatalogue.h), so a scene added with its
// bounds file is a test, and one without fails.
// `phongd_gl_tests --gtest_filter='Catalogue/*' --gtest_output=xml:FILE` measures
// them again (each test records flat_max, flat_mean, … in FILE).
//
// What the numbers say about the methods: Phong errs by the chords of the
// tessellation under a highlight (a third of a step here); Gouraud and flat
// by the light's variation across a triangle, flat far more (one intensity
// per face). The inline mesh is an octahedron of 8 faces whose normals are
// the whole geometry: Phong matches the reference's barycentric normals to
// float rounding, flat and Gouraud err by the light's full variation over
// faces 40 pixels wide. A spot's cone edge is a discontinuity that flat
// shading smears across whole triangles. Under area lights the GL path's
// sampling error (docs/lights.md) adds the same few steps to every method.
//
// The bound is the measurement plus what another driver may add: its float
// arithmetic (fused multiply-add, its own pow and normalize) may move a value
// by up to one 8-bit step and a tenth of one on average, the bounds
// BackendAgreementGLTest holds EGL and OSMesa to. Tight enough that a change
// of a few tenths of a step in what a method draws fails here: the bound is
// then refitted with the reason, or the change is a bug.
constexpr double kDriverMaxSteps = 1.0, kDriverMeanSteps = 0.1;

std::map<ShadingMethod, Bound> boundsFor(const std::string& name, const nlohmann::json& measured) {
    const std::string file = std::string(PHONGD_GOLDEN_DIR) + "/" + name + ".bounds";
    std::map<ShadingMethod, Bound> bounds;
    for (ShadingMethod method : {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong}) {
        const std::string key = std::string("/") + toString(method);
        const double maxSteps = test::boundAt(measured, key + "/max", file);
        const double meanSteps = test::boundAt(measured, key + "/mean", file);
        bounds[method] = Bound{(maxSteps + kDriverMaxSteps) / 255.0, (meanSteps + kDriverMeanSteps) / 255.0};
    }
    return bounds;
}

std::string readScene(const std::string& name) {
    std::ifstream file(std::string(PHONGD_GOLDEN_DIR) + "/" + name + ".json");
    EXPECT_TRUE(file) << name;
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

using GoldenParam = std::tuple<std::string, Backend>;

class GoldenGLTest : public testing::TestWithParam<GoldenParam> {};

TEST_P(GoldenGLTest, EveryMethodStaysWithinItsBounds) {
    const auto& [name, backend] = GetParam();
    const test::CatalogueEntry entry = test::readCatalogueEntry(PHONGD_GOLDEN_DIR, name);
    if (!entry.ok) return;  // failed, naming the file
    Scene scene = sceneFrom(entry.scene);
    const ReferenceFrame reference = renderReference(scene);
    const std::vector<bool> mask = reference.silhouetteMask();
    const auto bounds = boundsFor(name, entry.bounds);
    for (const auto& [method, bound] : bounds) {
        scene.render.shading = method;
        const Image image = rendererFor(backend).render(scene, Readback::Float);
        const CompareMetrics interior = compareImages(image, reference.image, &mask);
        ASSERT_GT(interior.pixels, 500) << "almost no interior to measure";
        // In the XML report (--gtest_output=xml), for refitting the bounds.
        RecordProperty(std::string(toString(method)) + "_max", std::to_string(interior.maxError));
        RecordProperty(std::string(toString(method)) + "_mean", std::to_string(interior.meanError));
        EXPECT_LE(interior.maxError, bound.maxError) << toString(method) << " worst at (" << interior.worstX << ", "
                                                     << interior.worstRow << ")";
        EXPECT_LE(interior.meanError, bound.meanError) << toString(method);
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, GoldenGLTest,
                         testing::Combine(testing::ValuesIn(test::catalogueNames(PHONGD_GOLDEN_DIR)),
                                          testing::Values(Backend::Egl, Backend::OsMesa)),
                         [](const testing::TestParamInfo<GoldenParam>& p) {
                             return test::testNameFor(std::get<0>(p.param)) + "_" + toString(std::get<1>(p.param));
                         });

class MethodOrderingGLTest : public testing::TestWithParam<Backend> {
protected:
    CompareMetrics interiorError(ShadingMethod method, int level) {
        Scene scene = sceneFrom(readScene("textbook_sphere"));
        scene.render.tessellation = level;
        const ReferenceFrame reference = renderReference(scene);
        const std::vector<bool> mask = reference.silhouetteMask();
        scene.render.shading = method;
        return compareImages(rendererFor(GetParam()).render(scene, Readback::Float), reference.image, &mask);
    }
};

// The textbook's ordering, on a coarse sphere (level 6: 6 stacks, 12 slices).
TEST_P(MethodOrderingGLTest, FlatIsWorseThanGouraudIsWorseThanPhong) {
    const double flat = interiorError(ShadingMethod::Flat, 6).meanError;
    const double gouraud = interiorError(ShadingMethod::Gouraud, 6).meanError;
    const double phong = interiorError(ShadingMethod::Phong, 6).meanError;
    EXPECT_GT(flat, gouraud);
    EXPECT_GT(gouraud, phong);
}

// Finely tessellated (level 64: 128 slices on a 128-pixel image), Phong
// shading is the equation itself to within one 8-bit step.
TEST_P(MethodOrderingGLTest, FinePhongIsWithinOneStepOfTheReference) {
    EXPECT_LE(interiorError(ShadingMethod::Phong, 64).maxError, 1.0 / 255.0);
}

INSTANTIATE_TEST_SUITE_P(Backends, MethodOrderingGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
