// Where each primitive lands, independent of shading: every object is drawn
// flat white (ka = 1, kd = ks = 0, ambient 1, no light) under an orthographic
// camera looking down −z, and the covered pixels' area, centroid and extents
// are held to the closed forms of the shape's own fields and transform
// (docs/scene-format.md) — on each GL backend and on the reference ray caster
// separately, so that a mistake the two paths share is caught by the closed
// form rather than hidden by their agreement.
#include "GLTestSupport.h"
#include "TestSupport.h"
#include "ReferenceRenderer.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace phongd {
namespace {

constexpr int kPixels = 128;                        // the image is kPixels × kPixels
constexpr double kViewHeight = 3.0;                 // world units across the image
constexpr double kPixel = kViewHeight / kPixels;    // one pixel in world units
constexpr double kHalfTurn = glm::pi<double>();

struct ExpectedCoverage {
    const char* name;
    const char* object;  // the object's JSON, material left out
    double area;         // world units², of the shape's projection onto the image plane
    glm::dvec2 centroid;
    glm::dvec2 lo, hi;   // the projection's extents
    bool sharpCorners;   // a corner's extreme is sampled by a row or column that may miss it: extents unchecked
    int crossingsPerColumn;  // how often the outline crosses a column (or row) of pixels: 2 when convex
};

// Curved primitives at level 128 (256 segments around): on a silhouette of at
// most 40 pixels' radius a chord strays r·(1 − cos(π/256)) ≤ 0.003 pixels
// from the true curve, so the GL path's polygon is the shape to far below
// one pixel, and what is left is the pixel grid's own sampling.
const ExpectedCoverage kCases[] = {
    {"sphere", R"({"type": "sphere", "center": [0.2, -0.1, 0], "radius": 0.8})", kHalfTurn * 0.64, {0.2, -0.1},
     {-0.6, -0.9}, {1.0, 0.7}, false, 2},
    // size [w, h] = [2, 1] facing +z: w runs along normalize(x̂ × n) = −ŷ, h
    // along (−ŷ) × ẑ = −x̂ (the plane's edges, docs/scene-format.md).
    {"plane", R"({"type": "plane", "normal": [0, 0, 1], "size": [2, 1]})", 2.0, {0, 0}, {-0.5, -1.0}, {0.5, 1.0},
     false, 2},
    {"box", R"({"type": "box", "center": [0.1, 0.2, 0], "size": [1.2, 0.8, 0.5]})", 0.96, {0.1, 0.2},
     {-0.5, -0.2}, {0.7, 0.6}, false, 2},
    // Axis along y: seen from the side, a rectangle 2r × height.
    {"cylinder", R"({"type": "cylinder", "radius": 0.6, "height": 1.4})", 1.68, {0, 0}, {-0.6, -0.7}, {0.6, 0.7},
     false, 2},
    // Turned 90° about x, its axis points at the camera: a disk of radius r.
    {"cylinder_end_on", R"({"type": "cylinder", "radius": 0.6, "height": 1.4, "transform": {"rotate": [90, 0, 0]}})",
     kHalfTurn * 0.36, {0, 0}, {-0.6, -0.6}, {0.6, 0.6}, false, 2},
    // Axis along y, seen edge-on: discs of radius r along a segment of 2R, a
    // stadium of area 2R·2r + πr².
    {"torus", R"({"type": "torus", "major_radius": 0.9, "minor_radius": 0.3})", 4 * 0.9 * 0.3 + kHalfTurn * 0.09, {0, 0},
     {-1.2, -0.3}, {1.2, 0.3}, false, 2},
    // Axis at the camera: an annulus, π((R + r)² − (R − r)²) = 4πRr.
    {"torus_from_above", R"({"type": "torus", "major_radius": 0.9, "minor_radius": 0.3, "transform": {"rotate": [90, 0, 0]}})",
     4 * kHalfTurn * 0.9 * 0.3, {0, 0}, {-1.2, -1.2}, {1.2, 1.2}, false, 4},
    {"mesh", R"({"type": "mesh", "positions": [-1, -1, 0, 1, -1, 0, 0, 1, 0]})", 2.0, {0, -1.0 / 3.0},
     {-1, -1}, {1, 1}, true, 2},
    // Half sizes (0.6, 0.2, 0.4). Rx(90°) first: x 0.6, y 0.4 (z's), z 0.2;
    // then Rz(90°): x 0.4 (y's), y 0.6 (x's). The other order would give x 0.2, y 0.4.
    {"box_rotated_x_then_z", R"({"type": "box", "size": [1.2, 0.4, 0.8], "transform": {"rotate": [90, 0, 90]}})",
     0.96, {0, 0}, {-0.4, -0.6}, {0.4, 0.6}, false, 2},
    // Scale first (x doubled: 1.2 × 0.6), then Rz(90°) (0.6 × 1.2), then the move.
    {"box_scaled_rotated_moved",
     R"({"type": "box", "size": 0.6, "transform": {"scale": [2, 1, 1], "rotate": [0, 0, 90], "translate": [0.3, -0.2, 0]}})",
     0.72, {0.3, -0.2}, {0.0, -0.8}, {0.6, 0.4}, false, 2},
    // A 1 × 0.5 rectangle turned 30°: half extents 0.5·cos 30° + 0.25·sin 30°
    // and 0.5·sin 30° + 0.25·cos 30°; its corners are sharp.
    {"box_turned_30", R"({"type": "box", "size": [1, 0.5, 0.5], "transform": {"rotate": [0, 0, 30]}})", 0.5, {0, 0},
     {-0.5580127, -0.4665064}, {0.5580127, 0.4665064}, true, 2},
    // A sphere of radius 0.7 scaled [1.5, 0.5, 1]: an ellipse of semi-axes 1.05 and 0.35.
    {"sphere_scaled", R"({"type": "sphere", "radius": 0.7, "transform": {"scale": [1.5, 0.5, 1]}})",
     kHalfTurn * 1.05 * 0.35, {0, 0}, {-1.05, -0.35}, {1.05, 0.35}, false, 2},
};

std::string sceneJson(const ExpectedCoverage& c) {
    std::string object = c.object;
    object.insert(object.size() - 1, R"(, "material": {"color": 1, "ka": 1, "kd": 0, "ks": 0})");
    return R"({"image": {"width": 128, "height": 128},
        "camera": {"projection": "orthographic", "position": [0, 0, 10], "height": 3},
        "ambient": 1, "lights": [], "objects": [)" + object + R"(],
        "render": {"shading": "phong", "tessellation": 128}})";
}

struct Coverage {
    int count = 0;
    glm::dvec2 sum{0.0};
    glm::dvec2 lo{1e9}, hi{-1e9};  // of the covered pixels' centres
};

// Pixel (x, row) is sampled at its centre; row 0 is the top of the image.
Coverage measure(const Image& image) {
    Coverage c;
    for (int row = 0; row < kPixels; ++row) {
        for (int x = 0; x < kPixels; ++x) {
            // White where covered, black background: no sample is partial without MSAA.
            if (image.at(x, row, 0) < 0.5f) continue;
            const glm::dvec2 centre((x + 0.5) * kPixel - kViewHeight / 2.0, kViewHeight / 2.0 - (row + 0.5) * kPixel);
            ++c.count;
            c.sum += centre;
            c.lo = glm::min(c.lo, centre);
            c.hi = glm::max(c.hi, centre);
        }
    }
    return c;
}

class GeometryTest : public testing::TestWithParam<std::string> {
protected:
    Image render(const std::string& json) {
        Scene scene = sceneFrom(json);
        if (GetParam() == "reference") return renderReference(scene, 1, 2).image;
        return test::rendererFor(*parseBackend(GetParam())).render(scene, Readback::Float);
    }
    static Scene sceneFrom(const std::string& json) { return test::sceneFrom(json); }
};

TEST_P(GeometryTest, CoveredAreaCentroidAndExtentsFollowTheClosedForms) {
    for (const ExpectedCoverage& c : kCases) {
        const Coverage got = measure(render(sceneJson(c)));
        ASSERT_GT(got.count, 100) << c.name << ": the object is not in the picture";
        const glm::dvec2 size = (c.hi - c.lo) / kPixel;  // in pixels
        // Area. Cut the outline into pieces no steeper than 45° (read along
        // columns) and pieces steeper (read along rows). Where a piece crosses
        // a column, the column's count takes round() of the crossing at the
        // column's centre line, off by at most ½ pixel from the true covered
        // length there (and the midpoint rule's curvature term, a small
        // fraction of a pixel: it only grows where a piece turns past 45°, and
        // there the piece is read along rows instead). Likewise for rows. So
        // |count − area| ≤ ½ · crossings · (columns + rows), in pixels.
        const double columns = std::ceil(size.x) + 1.0, rows = std::ceil(size.y) + 1.0;
        const double areaTolerance = c.crossingsPerColumn / 2.0 * (columns + rows);  // pixels
        const double areaPixels = c.area / (kPixel * kPixel);
        EXPECT_NEAR(got.count, areaPixels, areaTolerance) << c.name << ": covered pixels";
        // Centroid: those few pixels too many or too few each lie within the
        // shape's half-diagonal of its centroid.
        const double radius = 0.5 * glm::length(size);
        const double centroidTolerance = areaTolerance * radius / areaPixels;  // pixels
        const glm::dvec2 centroid = got.sum / double(got.count);
        EXPECT_NEAR(centroid.x / kPixel, c.centroid.x / kPixel, centroidTolerance) << c.name << ": centroid x";
        EXPECT_NEAR(centroid.y / kPixel, c.centroid.y / kPixel, centroidTolerance) << c.name << ": centroid y";
        if (c.sharpCorners) continue;
        // Extents. The last covered centre lies within the shape and the next
        // one beyond it: the true edge is within ½ pixel of the covered
        // pixels' outer edge. A curve's extreme lies up to ½ pixel from the
        // row that samples it, where it is r − √(r² − ¼) ≤ 0.01 pixels
        // narrower for r ≥ 13 pixels; the GL path's polygon strays 0.003
        // pixels and its rasteriser snaps vertices to 1/256 pixel.
        const double edgeTolerance = 0.5 + 0.02;  // pixels
        EXPECT_NEAR((got.lo.x - kPixel / 2.0) / kPixel, c.lo.x / kPixel, edgeTolerance) << c.name << ": left edge";
        EXPECT_NEAR((got.hi.x + kPixel / 2.0) / kPixel, c.hi.x / kPixel, edgeTolerance) << c.name << ": right edge";
        EXPECT_NEAR((got.lo.y - kPixel / 2.0) / kPixel, c.lo.y / kPixel, edgeTolerance) << c.name << ": bottom edge";
        EXPECT_NEAR((got.hi.y + kPixel / 2.0) / kPixel, c.hi.y / kPixel, edgeTolerance) << c.name << ": top edge";
    }
}

INSTANTIATE_TEST_SUITE_P(GL, GeometryTest, testing::Values("egl", "osmesa"),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });
INSTANTIATE_TEST_SUITE_P(Reference, GeometryTest, testing::Values("reference"),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace phongd
