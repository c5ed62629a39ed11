// The transform of docs/scene-format.md, T · Rz · Ry · Rx · S, as the parser
// builds it, against matrices worked out by hand and written here. Both
// renderers take worldFromObject from the parser, so a wrong order or sign
// there would move them together: only these numbers can catch it.
#include "SceneParser.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace phongd {
namespace {

// Row by row, as a reader writes a matrix down.
using Rows = double[4][4];

glm::dmat4 worldFromObjectOf(const std::string& transform) {
    const Scene scene = test::sceneFrom(R"({"objects": [{"type": "sphere", "transform": )" + transform + "}]}");
    return scene.objects.empty() ? glm::dmat4(0.0) : scene.objects[0].worldFromObject;
}

// Exact up to the rounding of sin and cos of a multiple of 90°: cos(π/2) is
// 6.1e-17 in double, and products of a few such terms stay far below 1e-12.
void expectMatrix(const glm::dmat4& actual, const Rows& expected, const std::string& what) {
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 4; ++column) {
            EXPECT_NEAR(actual[column][row], expected[row][column], 1e-12)  // glm is column-major
                << what << ": row " << row << ", column " << column;
        }
    }
}

TEST(Transform, RotateAboutXTurnsYIntoZ) {
    // Rx(90°): ŷ → ẑ, ẑ → −ŷ.
    const Rows rx = {{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"rotate": [90, 0, 0]})"), rx, "rotate [90, 0, 0]");
}

TEST(Transform, RotateAboutYTurnsZIntoX) {
    // Ry(90°): ẑ → x̂, x̂ → −ẑ.
    const Rows ry = {{0, 0, 1, 0}, {0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"rotate": [0, 90, 0]})"), ry, "rotate [0, 90, 0]");
}

TEST(Transform, RotateAboutZTurnsXIntoY) {
    // Rz(90°): x̂ → ŷ, ŷ → −x̂.
    const Rows rz = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"rotate": [0, 0, 90]})"), rz, "rotate [0, 0, 90]");
}

TEST(Transform, AnAngleThatIsNotARightAngle) {
    // Rz(30°): cos 30° = √3/2, sin 30° = ½.
    const double c = std::sqrt(3.0) / 2.0, s = 0.5;
    const Rows rz = {{c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"rotate": [0, 0, 30]})"), rz, "rotate [0, 0, 30]");
}

TEST(Transform, RotationsApplyAboutXThenYThenZ) {
    // Ry(90°)·Rx(90°): x̂ → x̂ → −ẑ; ŷ → ẑ → x̂; ẑ → −ŷ → −ŷ. The other order,
    // Rx·Ry, would send x̂ to ŷ.
    const Rows yx = {{0, 1, 0, 0}, {0, 0, -1, 0}, {-1, 0, 0, 0}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"rotate": [90, 90, 0]})"), yx, "rotate [90, 90, 0]");
    // Rz(90°)·Rx(90°): x̂ → x̂ → ŷ; ŷ → ẑ → ẑ; ẑ → −ŷ → x̂.
    const Rows zx = {{0, 0, 1, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"rotate": [90, 0, 90]})"), zx, "rotate [90, 0, 90]");
    // Rz(90°)·Ry(90°): x̂ → −ẑ → −ẑ; ŷ → ŷ → −x̂; ẑ → x̂ → ŷ.
    const Rows zy = {{0, -1, 0, 0}, {0, 0, 1, 0}, {-1, 0, 0, 0}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"rotate": [0, 90, 90]})"), zy, "rotate [0, 90, 90]");
}

TEST(Transform, ScaleThenRotateThenTranslate) {
    // T(1, 2, 3) · Rz(90°) · S(2, 3, 4): the linear part is Rz·S, whose columns
    // are Rz's scaled by 2, 3 and 4; the last column is the translation.
    const Rows m = {{0, -3, 0, 1}, {2, 0, 0, 2}, {0, 0, 4, 3}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"translate": [1, 2, 3], "rotate": [0, 0, 90], "scale": [2, 3, 4]})"), m,
                 "translate, rotate, scale");
    // A single number scales every axis.
    const Rows uniform = {{2, 0, 0, 0}, {0, 2, 0, 0}, {0, 0, 2, 0}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"scale": 2})"), uniform, "scale 2");
    const Rows moved = {{1, 0, 0, -1}, {0, 1, 0, 0.5}, {0, 0, 1, 7}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"translate": [-1, 0.5, 7]})"), moved, "translate");
}

TEST(Transform, AMatrixIsTakenAsItIsWritten) {
    const Rows m = {{0, -3, 0, 1}, {2, 0, 0, 2}, {0, 0, 4, 3}, {0, 0, 0, 1}};
    expectMatrix(worldFromObjectOf(R"({"matrix": [0, -3, 0, 1, 2, 0, 0, 2, 0, 0, 4, 3, 0, 0, 0, 1]})"), m, "matrix");
}

}  // namespace
}  // namespace phongd
