// Materials per part on the GL path and on the reference: a square of two
// usemtl groups, lit head-on, shows each group's colour in closed form, and
// the reference sees the same parts (the interior, part edges aside, agrees).
#include "GLTestSupport.h"
#include "MeshFileWriters.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <iostream>
#include <string>

namespace phongd {
namespace {

using test::jsonString;
using test::rendererFor;
using test::sceneFrom;

// A square in z = 0, x and y in [−1, 1]: the left half (x < 0) in "red", the
// right half in "blue"; faces listed interleaved so the loader must regroup them.
const char* kTwoGroups = "mtllib m.mtl\n"
                         "v -1 -1 0\nv 0 -1 0\nv 1 -1 0\nv -1 1 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                         "usemtl red\nf 1//1 2//1 5//1\nusemtl blue\nf 2//1 3//1 6//1\n"
                         "usemtl red\nf 1//1 5//1 4//1\nusemtl blue\nf 2//1 6//1 5//1\n";
// red: ka 0.1, kd 0.8, Od (1, 0, 0); blue: ka 0, kd 0.6, Od (0, 0, 1); no specular.
const char* kLibrary = "newmtl red\nKa 0.1 0 0\nKd 0.8 0 0\nKs 0 0 0\n"
                       "newmtl blue\nKa 0 0 0\nKd 0 0 0.6\nKs 0 0 0\n";

std::string twoGroupScene(const std::string& shading, const std::string& material = "") {
    return R"({"image": {"width": 96, "height": 64},
        "camera": {"position": [0, 0, 3], "target": [0, 0, 0], "fov_y": 40},
        "ambient": 1,
        "lights": [{"type": "directional", "direction": [0, 0, -1]}],
        "objects": [{"type": "mesh", "obj": )" + jsonString(kTwoGroups) + ", \"mtl\": " + jsonString(kLibrary) +
           material + R"(}],
        "render": {"shading": ")" + shading + R"("}})";
}

// Pixel (x, row from the top) of a float RGBA frame whose rows are bottom-up.
glm::dvec3 pixel(const Image& image, int x, int rowFromTop) {
    const std::size_t at = 4 * (std::size_t(image.height - 1 - rowFromTop) * std::size_t(image.width) + std::size_t(x));
    return glm::dvec3(image.floats[at], image.floats[at + 1], image.floats[at + 2]);
}

class MeshPartsGLTest : public testing::TestWithParam<Backend> {};

// N = L = V's axis, ks = 0: I = ka·Ia·Od + kd·Od·(N·L) exactly, per part:
// red (0.1 + 0.8)·(1, 0, 0) = (0.9, 0, 0), blue 0.6·(0, 0, 1).
TEST_P(MeshPartsGLTest, EachPartIsLitInItsOwnMaterial) {
    for (const char* shading : {"flat", "gouraud", "phong"}) {
        SCOPED_TRACE(shading);
        const Image image = rendererFor(GetParam()).render(sceneFrom(twoGroupScene(shading)), Readback::Float);
        const glm::dvec3 left = pixel(image, 30, 32), right = pixel(image, 66, 32);
        // Float readback of float arithmetic: a few float roundings off.
        EXPECT_NEAR(left.r, 0.9, 1e-5);
        EXPECT_NEAR(left.b, 0.0, 1e-6);
        EXPECT_NEAR(right.r, 0.0, 1e-6);
        EXPECT_NEAR(right.b, 0.6, 1e-5);
    }
}

// The scene's colour overrides every part's: both halves take it, each with
// its own ka and kd.
TEST_P(MeshPartsGLTest, TheScenesColourPaintsEveryPart) {
    const Scene scene = sceneFrom(twoGroupScene("phong", R"(, "material": {"color": [0, 1, 0]})"));
    const Image image = rendererFor(GetParam()).render(scene, Readback::Float);
    EXPECT_NEAR(pixel(image, 30, 32).g, 0.9, 1e-5);
    EXPECT_NEAR(pixel(image, 66, 32).g, 0.6, 1e-5);
    EXPECT_NEAR(pixel(image, 30, 32).r, 0.0, 1e-6);
}

// The reference draws the same parts: a lit sphere-like mesh of two glTF
// materials, compared over the interior (pixels by a part's edge excluded
// as silhouettes are).
TEST_P(MeshPartsGLTest, TheReferenceSeesTheSameParts) {
    const Scene scene = sceneFrom(R"({"image": {"width": 96, "height": 64},
        "camera": {"position": [0.4, 0.6, 3], "target": [0, 0, 0], "fov_y": 40},
        "lights": [{"type": "point", "position": [2, 3, 3]}],
        "objects": [{"type": "mesh", "obj": )" + jsonString(kTwoGroups) + ", \"mtl\": " + jsonString(kLibrary) +
                                  R"(, "material": {"ks": 0.4, "shininess": 20}}],
        "render": {"shading": "phong"}})");
    const Comparison comparison = compareWithReference(rendererFor(GetParam()), scene);
    ASSERT_GT(comparison.interior.pixels, 1500);
    // A flat square, one normal: Phong shading is the reference's equation in
    // float; the golden inline meshes' bound (tests/GoldenGLTest.cpp) holds.
    EXPECT_LE(comparison.interior.maxError, 1.0 / 255.0)
        << "worst at (" << comparison.interior.worstX << ", " << comparison.interior.worstRow << ")";
    const glm::dvec3 left = pixel(comparison.referenceImage, 30, 32), right = pixel(comparison.referenceImage, 66, 32);
    EXPECT_GT(left.r, 0.5);
    EXPECT_LT(left.b, left.r / 2.0) << "the reference paints the left half red";
    EXPECT_GT(right.b, 0.3);
    EXPECT_LT(right.r, right.b) << "and the right half blue";
    std::cout << "[ figures  ] two parts on " << toString(GetParam()) << ": interior max "
              << comparison.interior.maxError * 255.0 << "/255 over " << comparison.interior.pixels << " pixels\n";
}

INSTANTIATE_TEST_SUITE_P(Backends, MeshPartsGLTest, testing::Values(Backend::Egl, Backend::OsMesa), test::backendName);

}  // namespace
}  // namespace phongd
