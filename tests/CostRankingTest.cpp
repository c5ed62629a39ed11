// The GL cost estimate ranks a frame's choices as they measure, where they
// differ by much: the order the planner picks its cheapest choice by. Each
// pair is one scene drawn two ways, measured beside each other with
// `build/bench/phongd_cost_bench --repeat 5` on a loaded 2-core llvmpipe
// machine (the least ratio of two runs is given): the test asserts the
// model's order on these fixed inputs, and that a difference of 3× or more
// stays one of 2× or more in the model. No time is measured here.
#include "CostEstimate.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <string>

namespace phongd {
namespace {

// A sphere filling a third of an 800×600 image, or a plane filling it, under
// one light: a point light, or a square area light of 64 points.
std::string scene(const std::string& object, const std::string& light, const std::string& shading, int level) {
    return R"({"image": {"width": 800, "height": 600}, "camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
               "lights": [)" + light + R"(], "objects": [)" + object + R"(],
               "render": {"shading": ")" + shading + R"(", "tessellation": )" + std::to_string(level) + "}}";
}

const std::string kSphere =
    R"({"type": "sphere", "radius": 1, "material": {"color": [0.8, 0.4, 0.2], "ks": 0.5, "shininess": 40}})";
const std::string kPlane = R"({"type": "plane", "normal": [0, 0, 1], "size": 10})";
const std::string kPoint = R"({"type": "point", "position": [2, 2, 3]})";
const std::string kArea =
    R"({"type": "area", "center": [1, 2, 3], "u": [1, 0, 0], "v": [0, 1, 0], "samples": 64})";

struct RankedPair {
    const char* name;
    std::string dearer, cheaper;  // as measured
    double measuredRatio;         // dearer ÷ cheaper, measured
};

class CostRankingTest : public ::testing::TestWithParam<RankedPair> {};

TEST_P(CostRankingTest, TheDearerChoiceIsEstimatedDearer) {
    const RankedPair& pair = GetParam();
    const double dearer = estimateCost(test::sceneFrom(pair.dearer), Limits{}).glMs;
    const double cheaper = estimateCost(test::sceneFrom(pair.cheaper), Limits{}).glMs;
    EXPECT_GT(dearer, cheaper) << pair.name << ": measured " << pair.measuredRatio << "x apart";
    // Each pair measures 3× apart or more; the model keeps it 2× or more, so
    // that the planner's choice does not hang on a constant's last digit.
    EXPECT_GT(dearer / cheaper, 2.0) << pair.name << ": measured " << pair.measuredRatio << "x apart";
}

INSTANTIATE_TEST_SUITE_P(
    Measured, CostRankingTest,
    ::testing::Values(
        // Phong's light evaluations per fragment: one plane, 480,000 pixels
        // lit 64 times, against 8,192 triangles lit at their vertices.
        RankedPair{"plane_area_phong_over_gouraud64", scene(kPlane, kArea, "phong", 1),
                   scene(kPlane, kArea, "gouraud", 64), 23.0},
        // Triangles: Gouraud's 65,024 against Phong's 48 under one point light.
        RankedPair{"sphere_point_gouraud128_over_phong4", scene(kSphere, kPoint, "gouraud", 128),
                   scene(kSphere, kPoint, "phong", 4), 3.1},
        // A triangle's edges shade whole quads: Phong at level 128 lights
        // several times the fragments its pixels need (llvmpipe).
        RankedPair{"sphere_area_phong128_over_phong4", scene(kSphere, kArea, "phong", 128),
                   scene(kSphere, kArea, "phong", 4), 4.4}),
    [](const ::testing::TestParamInfo<RankedPair>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace phongd
