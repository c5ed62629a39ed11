// EGL and OSMesa render every test scene alike, and none of them is empty.
#include "GLTestSupport.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phongd {
namespace {

using test::rendererFor;
using test::sceneFrom;

struct NamedScene {
    const char* name;
    const char* json;
};

const NamedScene kScenes[] = {
    {"textbook_phong", R"({"image": {"width": 96, "height": 96}, "objects": [{"type": "sphere"}]})"},
    {"textbook_gouraud", R"({"image": {"width": 96, "height": 96}, "objects": [{"type": "sphere"}],
        "render": {"shading": "gouraud", "tessellation": 8}})"},
    {"textbook_flat", R"({"image": {"width": 96, "height": 96}, "objects": [{"type": "sphere"}],
        "render": {"shading": "flat", "tessellation": 8}})"},
    {"coloured_lights_blinn", R"({"image": {"width": 96, "height": 96},
        "lights": [{"type": "point", "position": [2, 2, 2], "intensity": [1, 0.2, 0.2]},
                   {"type": "point", "position": [-2, 1, 2], "intensity": [0.2, 0.2, 1]},
                   {"type": "directional", "direction": [0, -1, -0.2], "intensity": [0.1, 0.5, 0.1]}],
        "objects": [{"type": "sphere", "material": {"color": [0.9, 0.8, 0.7]}}],
        "render": {"specular": "blinn"}})"},
    {"box_cylinder_torus", R"({"image": {"width": 96, "height": 96},
        "camera": {"position": [3, 3, 5]},
        "objects": [{"type": "box", "center": [-1, 0, 0], "size": [0.8, 0.8, 0.8]},
                    {"type": "cylinder", "center": [1, 0, 0], "radius": 0.4, "height": 1,
                     "shading": "gouraud"},
                    {"type": "torus", "center": [0, -0.5, 1], "major_radius": 0.6, "minor_radius": 0.2,
                     "transform": {"rotate": [60, 0, 0]}}]})"},
    {"mesh_orthographic", R"({"image": {"width": 96, "height": 64},
        "camera": {"projection": "orthographic", "height": 3},
        "objects": [{"type": "mesh", "positions": [-1, -1, 0, 1, -1, 0, 0, 1, 0.5, 0, 0, 1],
                     "indices": [0, 1, 3, 1, 2, 3, 2, 0, 3], "material": {"color": [0.2, 0.6, 1]}}]})"},
    {"srgb_msaa", R"({"image": {"width": 96, "height": 96, "samples": 4, "encoding": "srgb"},
        "objects": [{"type": "sphere"}]})"},
};

class BackendAgreementGLTest : public testing::TestWithParam<NamedScene> {};

TEST_P(BackendAgreementGLTest, EglAndOsMesaAgree) {
    const Scene scene = sceneFrom(GetParam().json);
    const Image egl = rendererFor(Backend::Egl).render(scene, Readback::Float);
    const Image osmesa = rendererFor(Backend::OsMesa).render(scene, Readback::Float);
    ASSERT_EQ(egl.floats.size(), osmesa.floats.size());
    double maxError = 0.0, sumError = 0.0;
    std::size_t lit = 0;
    for (std::size_t i = 0; i < egl.floats.size(); ++i) {
        const double error = std::fabs(double(egl.floats[i]) - double(osmesa.floats[i]));
        maxError = std::max(maxError, error);
        sumError += error;
        if (i % 4 != 3 && egl.floats[i] > 0.05f) ++lit;
    }
    // Both run the same shaders through the same equation. On one machine they
    // share llvmpipe and agree exactly; with a vendor's EGL driver, float
    // rounding may differ in the last bits: allow one 8-bit step at worst and
    // a tenth of one on average.
    EXPECT_LE(maxError, 1.0 / 255.0);
    EXPECT_LE(sumError / double(egl.floats.size()), 0.1 / 255.0);
    // A scene that renders black would agree trivially.
    EXPECT_GT(lit, egl.floats.size() / 20) << "the scene is almost empty";
}

INSTANTIATE_TEST_SUITE_P(Scenes, BackendAgreementGLTest, testing::ValuesIn(kScenes),
                         [](const testing::TestParamInfo<NamedScene>& scene) { return scene.param.name; });

}  // namespace
}  // namespace phongd
