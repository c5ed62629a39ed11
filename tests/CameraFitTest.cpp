// "camera": {"fit": …} (api/CameraFit.h): whatever the scale of the scene,
// the fitted camera sees every object's bounds, and they fill the frame;
// with a position given it keeps its direction; near and far hug the bounds.
#include "CameraFit.h"
#include "SceneParser.h"
#include "TestSupport.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace phongd {
namespace {

using test::pointersOf;

Scene parsed(const std::string& text) {
    const ParseResult result = parseScene(text, Limits{});
    EXPECT_TRUE(result.ok()) << pointersOf(result);
    return result.ok() ? *result.scene : Scene{};
}

// The largest |x| and |y| in normalised device coordinates of the corners
// of the box [lo, hi], seen by the scene's camera (and whether each corner
// lies between near and far).
struct Extent {
    double x = 0.0, y = 0.0;
    bool withinDepth = true;
};
Extent extentOf(const Scene& scene, glm::dvec3 lo, glm::dvec3 hi) {
    const Camera& c = scene.camera;
    const double aspect = double(scene.image.width) / scene.image.height;
    const glm::dmat4 viewFromWorld = glm::lookAt(c.position, c.target, c.up);
    const glm::dmat4 clipFromView =
        c.projection == Projection::Perspective
            ? glm::perspective(glm::radians(c.fovY), aspect, c.nearPlane, c.farPlane)
            : glm::ortho(-0.5 * c.height * aspect, 0.5 * c.height * aspect, -0.5 * c.height, 0.5 * c.height,
                         c.nearPlane, c.farPlane);
    Extent extent;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
        const glm::dvec4 view = viewFromWorld * glm::dvec4(p, 1.0);
        const glm::dvec4 clip = clipFromView * view;
        extent.x = std::max(extent.x, std::abs(clip.x / clip.w));
        extent.y = std::max(extent.y, std::abs(clip.y / clip.w));
        extent.withinDepth = extent.withinDepth && -view.z > c.nearPlane && -view.z < c.farPlane;
    }
    return extent;
}

struct FitCase {
    const char* name;
    std::string objects;  // the scene's "objects" array
    glm::dvec3 lo, hi;    // the objects' world bounds
};

class CameraFitScales : public testing::TestWithParam<FitCase> {};

TEST_P(CameraFitScales, EveryObjectIsInViewAndFillsTheFrame) {
    const FitCase& c = GetParam();
    for (const char* camera : {R"({"fit": true})", R"({"fit": 0.25, "projection": "orthographic"})",
                               R"({"fit": true, "position": [1, 5, 1], "target": [0, 0, 0]})"}) {
        const Scene scene = parsed(R"({"image": {"width": 64, "height": 48}, "camera": )" + std::string(camera) +
                                   R"(, "objects": )" + c.objects + "}");
        const Extent extent = extentOf(scene, c.lo, c.hi);
        // Inside the frame, between near and far…
        EXPECT_LE(extent.x, 1.0) << camera;
        EXPECT_LE(extent.y, 1.0) << camera;
        EXPECT_TRUE(extent.withinDepth) << camera;
        // …and filling it: the bounding sphere is at most √3 times the box's
        // half-extent, and the margin adds at most 25 %, so the box reaches at
        // least 1/(√3·1.25) ≈ 0.46 of the narrower half-frame.
        EXPECT_GE(std::max(extent.x, extent.y), 0.45) << camera;
        // Depth spent on the scene: far/near no more than what the sphere needs.
        EXPECT_LT(scene.camera.farPlane - scene.camera.nearPlane, 4.0 * glm::length(c.hi - c.lo)) << camera;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scales, CameraFitScales,
    testing::Values(
        // A 4 mm sphere 1 cm off the origin (a part modelled in metres, seen at millimetres).
        FitCase{"Millimetres", R"([{"type": "sphere", "center": [0.01, 0, 0], "radius": 0.002}])",
             {0.008, -0.002, -0.002}, {0.012, 0.002, 0.002}},
        // A 5 km box 20 km away, and a mesh of kilometre coordinates beside it.
        FitCase{"Kilometres",
             R"([{"type": "box", "center": [20000, 0, 10000], "size": 5000},
                 {"type": "mesh", "positions": [17500, -2500, 7500, 22500, -2500, 7500, 20000, 2500, 12500]}])",
             {17500, -2500, 7500}, {22500, 2500, 12500}},
        // A mesh moved by its transform: the bounds are the placed ones.
        FitCase{"Transformed",
             R"([{"type": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 0, 1],
                  "transform": {"translate": [100, 0, 0], "scale": 10}}])",
             {100, 0, 0}, {110, 10, 10}}),
    [](const testing::TestParamInfo<FitCase>& param) { return std::string(param.param.name); });

TEST(CameraFit, WithoutAPositionLooksAlongTheDefaultDirection) {
    const Scene scene = parsed(R"({"camera": {"fit": true}, "objects": [{"type": "sphere", "center": [5, 5, 5]}]})");
    const glm::dvec3 direction = glm::normalize(scene.camera.target - scene.camera.position);
    EXPECT_NEAR(glm::dot(direction, kFitDirection), 1.0, 1e-12);
    EXPECT_NEAR(scene.camera.target.x, 5.0, 1e-12);
}

TEST(CameraFit, WithAPositionKeepsItsDirectionAndFieldOfView) {
    const Scene scene = parsed(R"({"camera": {"fit": true, "position": [0, 10, 0.001], "target": [0, 0, 0],
                                              "fov_y": 30},
                                   "objects": [{"type": "box", "center": [3, 0, 0], "size": 2}]})");
    const glm::dvec3 direction = glm::normalize(scene.camera.target - scene.camera.position);
    EXPECT_NEAR(glm::dot(direction, glm::normalize(glm::dvec3(0, -10, -0.001))), 1.0, 1e-12);
    EXPECT_EQ(scene.camera.fovY, 30.0);
    EXPECT_NEAR(scene.camera.target.x, 3.0, 1e-12) << "aimed at the bounds' centre";
}

TEST(CameraFit, FalseLeavesTheCameraAsGiven) {
    const Scene scene = parsed(R"({"camera": {"fit": false, "near": 0.5}, "objects": [{"type": "sphere"}]})");
    EXPECT_EQ(scene.camera.position, glm::dvec3(0, 0, 3));
    EXPECT_EQ(scene.camera.nearPlane, 0.5);
}

TEST(CameraFit, BadFitsAreProblemsAtTheirField) {
    struct Bad {
        const char* camera;
        const char* pointer;
    };
    for (const Bad& bad : {Bad{R"({"fit": "yes"})", "/camera/fit"}, Bad{R"({"fit": -0.5})", "/camera/fit"},
                           Bad{R"({"fit": true, "near": 1})", "/camera/near"},
                           Bad{R"({"fit": true, "far": 10})", "/camera/far"},
                           Bad{R"({"fit": 0.1, "target": [1, 0, 0]})", "/camera/target"}}) {
        const ParseResult result =
            parseScene(R"({"camera": )" + std::string(bad.camera) + R"(, "objects": [{"type": "sphere"}]})", Limits{});
        ASSERT_FALSE(result.ok()) << bad.camera;
        EXPECT_NE(pointersOf(result).find(bad.pointer), std::string::npos) << bad.camera << ": " << pointersOf(result);
    }
}

}  // namespace
}  // namespace phongd
