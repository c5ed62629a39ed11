// An OBJ's map_Kd drawn by GL and by the reference with one texel
// specification (api/Texture.h): a square whose vt run past [0, 1] (so
// Repeat is exercised) with a 4 × 4 texture of 16 distinct colours, sent as a
// file set (OBJ, MTL, PNG), on both backends; and the image the right way up
// (OBJ's v = 0 at the image's bottom row).
#include "FileSet.h"
#include "GLTestSupport.h"
#include "OpenImageIOPlugin.h"
#include "SceneComparison.h"
#include "SceneParser.h"
#include "TextureImages.h"

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

namespace phongd {
namespace {

// A square in z = 0 over [−1, 1]², its corners' vt from (u0, v0) at the
// bottom left to (u1, v1) at the top right, one vn.
std::string squareObj(double u0, double v0, double u1, double v1) {
    std::ostringstream obj;
    obj << "mtllib square.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\n"
        << "vt " << u0 << ' ' << v0 << "\nvt " << u1 << ' ' << v0 << "\nvt " << u1 << ' ' << v1 << "\nvt " << u0 << ' '
        << v1 << "\nusemtl tex\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    return obj.str();
}

Scene texturedSquare(const std::string& obj, const std::string& shading, MemoryFileSet& files) {
    EXPECT_FALSE(files.add("square.obj", obj));
    EXPECT_FALSE(files.add("square.mtl", "newmtl tex\nKa 0.2 0.2 0.2\nKd 0.8 0.8 0.8\nKs 0 0 0\nmap_Kd t.png\n"));
    EXPECT_FALSE(files.add("t.png", test::encodeImage(test::distinctTexels(), 4, 4, "png")));
    // Slightly turned, so no pixel centre lies on a texel edge by construction.
    ParseResult result = parseScene(R"({"image": {"width": 96, "height": 96},
        "camera": {"position": [0.05, -0.03, 2.6], "target": [0, 0, 0], "fov_y": 50},
        "lights": [{"type": "directional", "direction": [0, 0, -1]}],
        "objects": [{"type": "mesh", "file": "square.obj"}],
        "render": {"shading": ")" + shading + R"("}})",
                                    Limits{}, {}, files);
    EXPECT_TRUE(result.ok()) << (result.problems.empty() ? "" : result.problems[0].detail);
    return result.ok() ? *result.scene : Scene{};
}

// Pixel (x, row from the top) of a float RGBA frame whose rows are bottom-up.
glm::dvec3 pixelAt(const Image& image, int x, int rowFromTop) {
    const std::size_t at = 4 * (std::size_t(image.height - 1 - rowFromTop) * std::size_t(image.width) + std::size_t(x));
    return glm::dvec3(image.floats[at], image.floats[at + 1], image.floats[at + 2]);
}

class ObjTextureGLTest : public testing::TestWithParam<Backend> {
protected:
    // The scene is parsed before any renderer (which installs it) is made.
    void SetUp() override { installTextureDecoder(); }
};

TEST_P(ObjTextureGLTest, GLAndTheReferenceReadTheMapAlike) {
    for (const char* shading : {"phong", "gouraud"}) {
        SCOPED_TRACE(shading);
        MemoryFileSet files{Limits{}};
        const Scene scene = texturedSquare(squareObj(-0.6, -0.4, 1.7, 1.3), shading, files);
        ASSERT_EQ(scene.objects.size(), 1u);
        ASSERT_TRUE(scene.objects[0].material.colorTexture);
        const Comparison comparison = compareWithReference(test::rendererFor(GetParam()), scene);
        ASSERT_GT(comparison.interior.pixels, 5000);
        // N = L and no specular: lighting is constant (ka + kd = 1), so the two
        // differ only by the bilinear lookup's float against double arithmetic
        // and float perspective-correct vt: TextureGLTest's bound.
        EXPECT_LE(comparison.interior.maxError, 1.0 / 255.0)
            << "worst at (" << comparison.interior.worstX << ", " << comparison.interior.worstRow << ")";
        EXPECT_LE(comparison.interior.meanError, 0.05 / 255.0);
        float lo = 1.0f, hi = 0.0f;
        for (std::size_t i = 0; i < comparison.methodImage.floats.size(); i += 4) {
            lo = std::min(lo, comparison.methodImage.floats[i + 1]);
            hi = std::max(hi, comparison.methodImage.floats[i + 1]);
        }
        EXPECT_GT(hi - lo, 0.4f) << "the texture's green runs from 10 to 190 of 255";
        std::cout << "[ figures  ] OBJ map_Kd, " << shading << " on " << toString(GetParam()) << ": interior max "
                  << comparison.interior.maxError * 255.0 << "/255 over " << comparison.interior.pixels << " pixels\n";
    }
}

// vt (0, 0)–(1, 1) over the square: OBJ puts v = 0 at the image's bottom
// row, so the square's top shows the file's first row (green 10 of 255) and
// its bottom the last (green 190); its left the first column (red 10), its
// right the last (red 190). Lit by ka + kd = 1: the texels' own intensities.
TEST_P(ObjTextureGLTest, TheMapIsTheRightWayUp) {
    MemoryFileSet files{Limits{}};
    const Scene scene = texturedSquare(squareObj(0, 0, 1, 1), "phong", files);
    const Image image = test::rendererFor(GetParam()).render(scene, Readback::Float);
    // The square spans about pixels 9 to 87: these are near the centres of its
    // corner texels (u, v' ≈ 1/8 and 7/8), where the bilinear lookup is the
    // texel's own value (10 of 255 is 0.003 linear; 190 is 0.51). The
    // neighbouring texels (70, 130 of 255: 0.06, 0.22) are told apart.
    const glm::dvec3 topLeft = pixelAt(image, 18, 18), bottomRight = pixelAt(image, 77, 77);
    EXPECT_LT(topLeft.g, 0.03) << "top row: green " << topLeft.g;
    EXPECT_LT(topLeft.r, 0.03) << "left column: red " << topLeft.r;
    EXPECT_GT(bottomRight.g, 0.4) << "bottom row: green " << bottomRight.g;
    EXPECT_GT(bottomRight.r, 0.4) << "right column: red " << bottomRight.r;
}

INSTANTIATE_TEST_SUITE_P(Backends, ObjTextureGLTest, testing::Values(Backend::Egl, Backend::OsMesa), test::backendName);

}  // namespace
}  // namespace phongd
