// The planner's warning for a highlight narrower than a triangle under a
// forced flat or Gouraud method (ErrorModel.h, highlightResolution), from the
// scene alone.
#include "ErrorModel.h"
#include "Planner.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

#ifndef PHONGD_STABILITY_DIR
#error "PHONGD_STABILITY_DIR must name tests/stability"
#endif

namespace phongd {
namespace {

// The textbook sphere at a given shininess and render options.
Scene sphere(double shininess, const std::string& render, const std::string& specular = "phong") {
    return test::sceneFrom(R"({"image": {"width": 128, "height": 128},
        "camera": {"position": [0, 0, 3]},
        "lights": [{"type": "point", "position": [2, 2, 2]}],
        "render": {)" + render + R"(, "specular": ")" + specular + R"("},
        "objects": [{"type": "sphere", "material": {"ks": 0.5, "shininess": )" +
                           std::to_string(shininess) + "}}]}");
}

std::string warningsOf(const Scene& scene) {
    std::string text;
    for (const std::string& line : planScene(scene, Limits{}).warnings) text += line + "\n";
    return text;
}

TEST(HighlightResolutionTest, WidthIsWhereTheLobeFallsToHalfOverHowFastItTurns) {
    for (const char* specular : {"phong", "blinn"}) {
        const Scene scene = sphere(32, R"("shading": "gouraud", "tessellation": 8)", specular);
        const ObjectAtView view = describeObject(scene, scene.objects[0], 512);
        const HighlightResolution r = highlightResolution(view, scene.objects[0], 8);
        // R·V turns twice as fast as the normal, N·H as fast.
        const double rate = std::string(specular) == "phong" ? 2.0 : 1.0;
        EXPECT_NEAR(r.highlightWidth, 2.0 * std::acos(std::pow(0.5, 1.0 / 32.0)) / rate, 1e-12) << specular;
        EXPECT_NEAR(r.triangleSpan, normalTurn(scene.objects[0].shape, 8), 1e-12);
    }
}

TEST(HighlightResolutionTest, ForcedPerVertexMethodsOnCoarseTrianglesAreWarnedAbout) {
    // Level 8 turns the normal 0.39 rad per triangle; shininess 32's highlight is 0.21 wide.
    EXPECT_NE(warningsOf(sphere(32, R"("shading": "gouraud", "tessellation": 8)"))
                  .find("highlight narrower than a triangle at /objects/0: gouraud at level 8"),
              std::string::npos);
    EXPECT_NE(warningsOf(sphere(32, R"("shading": "flat", "tessellation": 8)")).find("flat at level 8"),
              std::string::npos);
    // Blinn's lobe is twice as wide in normal angle: 0.41, wider than a triangle.
    EXPECT_EQ(warningsOf(sphere(32, R"("shading": "gouraud", "tessellation": 8)", "blinn")), "");
}

TEST(HighlightResolutionTest, NothingIsSaidWhereTheHighlightIsResolvedOrKept) {
    EXPECT_EQ(warningsOf(sphere(32, R"("shading": "gouraud", "tessellation": 32)")), "");  // 0.1 rad triangles
    EXPECT_EQ(warningsOf(sphere(32, R"("shading": "phong", "tessellation": 8)")), "");     // per fragment
    EXPECT_EQ(warningsOf(sphere(32, R"("shading": "auto", "tessellation": "auto")")), "");  // the planner's own
    // No highlight to lose: ks 0.
    Scene matte = sphere(32, R"("shading": "gouraud", "tessellation": 8)");
    matte.objects[0].material.ks = 0.0;
    EXPECT_EQ(warningsOf(matte), "");
}

TEST(HighlightResolutionTest, PlanarFacesCompareWorldWidths) {
    // The catalogue's shininess-5000 plane: 0.11 world units of highlight, 0.5 per level-8 cell.
    Scene plane = test::sceneFrom(test::readSceneFile(PHONGD_STABILITY_DIR, "gouraud_lost_highlight"));
    plane.render.shading = ShadingMethod::Gouraud;
    plane.render.tessellation = 8;
    EXPECT_NE(warningsOf(plane).find("gouraud at level 8 spans 0.5 world units"), std::string::npos)
        << warningsOf(plane);
    plane.render.tessellation = 64;  // cells of 0.0625
    EXPECT_EQ(warningsOf(plane), "");
}

}  // namespace
}  // namespace phongd
