// The golden catalogue (tests/golden/*.json): every scene drawn by flat,
// Gouraud and Phong shading on both backends, measured against the reference
// ray caster over the surfaces' interior (silhouettes and creases left out,
// where coverage decides), with a max and a mean bound per method.
#include "GLTestSupport.h"
#include "ImageCompare.h"
#include "TestSupport.h"
#include "reference/ReferenceRenderer.h"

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

// The bounds, in linear intensity, over the interior of the primitives at
// "auto" tessellation. Each says what error the method is expected to make.
//
// Phong: normals are exact up to interpolation, but every fragment lies on a
//   chord of the true surface (silhouettes stay within half a pixel, the
//   surface itself a little inside it), so a narrow highlight (n = 32–64) can
//   land a fraction of a pixel off: up to ~17/255 measured at its flank, ~1/255
//   on average.
// Gouraud: lighting between vertices is linear, so a highlight that falls
//   inside a triangle is lost or smeared: the error is bounded by the
//   highlight's height ks·Il (≤ 0.6 in the catalogue), and averages a few
//   levels.
// Flat: one intensity per face, lit at its centroid: every pixel errs by the
//   light's variation across its face, faceting the whole surface.
// The area-light scenes (64 samples) are held to the same bounds: the GL
// path's sampling error (docs/lights.md: 1.6/255 at worst for 64) adds to the
// method's, and stays well inside them.
const std::map<ShadingMethod, Bound> kPrimitiveBounds = {
    {ShadingMethod::Phong, {26.0 / 255.0, 2.0 / 255.0}},
    {ShadingMethod::Gouraud, {0.6, 5.0 / 255.0}},
    {ShadingMethod::Flat, {0.6, 10.0 / 255.0}},
};

// The inline mesh is an octahedron of 8 faces, and its normals are the whole
// geometry: the reference interpolates the same vertex normals barycentrically,
// so Phong shading matches it to float rounding, while flat and Gouraud shading
// err by the light's full variation over faces 40 pixels wide.
const std::map<ShadingMethod, Bound> kCoarseMeshBounds = {
    {ShadingMethod::Phong, {1.0 / 255.0, 0.1 / 255.0}},
    {ShadingMethod::Gouraud, {0.7, 0.15}},
    {ShadingMethod::Flat, {0.7, 0.15}},
};

// A spot's cone edge is a discontinuity in the light itself: per-fragment
// lighting finds it exactly on a flat plane, while Gouraud and flat shading
// smear it across whole triangles, by up to the lit level itself.
const std::map<ShadingMethod, Bound> kSpotBounds = {
    {ShadingMethod::Phong, {4.0 / 255.0, 0.5 / 255.0}},
    {ShadingMethod::Gouraud, {0.8, 0.08}},
    {ShadingMethod::Flat, {0.8, 0.08}},
};

const std::string kScenes[] = {"textbook_sphere", "coloured_lights", "directional_only", "attenuation",
                               "box", "cylinder", "torus", "inline_mesh", "orthographic",
                               "two_sided_back", "blinn", "srgb", "transformed_box",
                               "spot_on_plane", "rect_over_plane", "disk_over_sphere"};

const std::map<ShadingMethod, Bound>& boundsFor(const std::string& scene) {
    if (scene == "inline_mesh") return kCoarseMeshBounds;
    if (scene == "spot_on_plane") return kSpotBounds;
    return kPrimitiveBounds;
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
    Scene scene = sceneFrom(readScene(name));
    const ReferenceFrame reference = renderReference(scene);
    const std::vector<bool> mask = reference.silhouetteMask();
    const auto& bounds = boundsFor(name);
    for (const auto& [method, bound] : bounds) {
        scene.render.shading = method;
        const Image image = rendererFor(backend).render(scene, Readback::Float);
        const CompareMetrics interior = compareImages(image, reference.image, &mask);
        ASSERT_GT(interior.pixels, 500) << "almost no interior to measure";
        EXPECT_LE(interior.maxError, bound.maxError) << toString(method) << " worst at (" << interior.worstX << ", "
                                                     << interior.worstRow << ")";
        EXPECT_LE(interior.meanError, bound.meanError) << toString(method);
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, GoldenGLTest,
                         testing::Combine(testing::ValuesIn(kScenes), testing::Values(Backend::Egl, Backend::OsMesa)),
                         [](const testing::TestParamInfo<GoldenParam>& p) {
                             return std::get<0>(p.param) + "_" + toString(std::get<1>(p.param));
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
