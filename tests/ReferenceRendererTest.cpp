// The reference ray caster on its own: exact geometry, supersampling, the
// interior mask. No GL.
#include "ImageCompare.h"
#include "TestSupport.h"
#include "RayGeometry.h"
#include "ReferenceRenderer.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace phongd {
namespace {

using test::sceneFrom;

TEST(ReferenceGeometry, EveryPrimitiveIsHitOnItsTrueSurface) {
    const Scene scene = sceneFrom(R"({"objects": [
        {"type": "sphere", "center": [0, 0, 0], "radius": 2},
        {"type": "box", "center": [10, 0, 0], "size": [2, 4, 6]},
        {"type": "cylinder", "center": [20, 0, 0], "radius": 1.5, "height": 3},
        {"type": "torus", "center": [30, 0, 0], "major_radius": 2, "minor_radius": 0.5},
        {"type": "plane", "center": [40, 0, 0], "normal": [0, 1, 0], "size": 4}]})");
    const reference::RayGeometry geometry(scene);
    struct Case {
        glm::dvec3 origin;
        double expectedY;  // the ray runs straight down the y axis
        glm::dvec3 normal;
    };
    const Case cases[] = {
        {{0, 10, 0}, 2.0, {0, 1, 0}},        // sphere top
        {{10, 10, 0}, 2.0, {0, 1, 0}},       // box top face
        {{20, 10, 1.0}, 1.5, {0, 1, 0}},     // cylinder cap
        {{32, 10, 0}, 0.5, {0, 1, 0}},       // torus tube top, on its ring
        {{32.3, 10, 0}, std::sqrt(0.25 - 0.09), glm::normalize(glm::dvec3(0.3, std::sqrt(0.25 - 0.09), 0))},
        {{41, 10, 1}, 0.0, {0, 1, 0}},       // plane
    };
    for (const Case& c : cases) {
        const auto hit = geometry.intersect({c.origin, {0, -1, 0}}, 0.0, 100.0);
        ASSERT_TRUE(hit.has_value()) << c.origin.x;
        EXPECT_NEAR(hit->position.y, c.expectedY, 1e-9) << c.origin.x;
        EXPECT_NEAR(glm::length(hit->normal - c.normal), 0.0, 1e-6) << c.origin.x;
    }
    // Through the torus hole, beside the plane: nothing.
    EXPECT_FALSE(geometry.intersect({{30, 10, 0}, {0, -1, 0}}, 0.0, 100.0).has_value());
    EXPECT_FALSE(geometry.intersect({{43, 10, 0}, {0, -1, 0}}, 0.0, 100.0).has_value());
}

TEST(ReferenceGeometry, MeshesInterpolateTheirNormals) {
    // One triangle whose corner normals lean apart: at its centroid the normal
    // is their normalised mean, not the face normal.
    const Scene scene = sceneFrom(R"({"objects": [{"type": "mesh",
        "positions": [-1, 0, -1, 1, 0, -1, 0, 0, 1],
        "normals": [-0.6, 0.8, 0, 0.6, 0.8, 0, 0, 0.8, 0.6]}]})");
    const reference::RayGeometry geometry(scene);
    const auto hit = geometry.intersect({{0, 5, -1.0 / 3.0}, {0, -1, 0}}, 0.0, 100.0);
    ASSERT_TRUE(hit.has_value());
    const glm::dvec3 expected = glm::normalize(glm::dvec3(0.0, 0.8, 0.2));
    EXPECT_NEAR(glm::length(hit->normal - expected), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(glm::abs(hit->geometricNormal) - glm::dvec3(0, 1, 0)), 0.0, 1e-9);
}

TEST(ReferenceRenderer, SupersamplingAveragesCoverageAtEdges) {
    Scene scene = sceneFrom(R"({"image": {"width": 48, "height": 48}, "lights": [],
        "objects": [{"type": "sphere", "material": {"ka": 1, "color": 1}}]})");
    const ReferenceFrame one = renderReference(scene, 1);
    const ReferenceFrame four = renderReference(scene, 4);
    int partial = 0;
    for (int row = 0; row < 48; ++row) {
        for (int x = 0; x < 48; ++x) {
            const float v = four.image.at(x, row, 0);
            if (v > 0.0f && v < 1.0f) ++partial;
            EXPECT_TRUE(one.image.at(x, row, 0) == 0.0f || one.image.at(x, row, 0) == 1.0f);
        }
    }
    EXPECT_GT(partial, 40);
    // The covered area agrees with the disk of radius tan(asin(1/3)) / tan(22.5°) · 24.
    double coverage = 0.0;
    for (int row = 0; row < 48; ++row) {
        for (int x = 0; x < 48; ++x) coverage += four.image.at(x, row, 0);
    }
    const double radius = (1.0 / std::sqrt(8.0)) / std::tan(glm::radians(22.5)) * 24.0;
    EXPECT_NEAR(coverage, glm::pi<double>() * radius * radius, 0.01 * glm::pi<double>() * radius * radius);
}

TEST(ReferenceRenderer, InteriorMaskLeavesOutBackgroundSilhouettesAndCreases) {
    const Scene scene = sceneFrom(R"({"image": {"width": 64, "height": 64},
        "camera": {"position": [2, 2, 3]}, "objects": [{"type": "box", "size": 1.2}]})");
    const ReferenceFrame frame = renderReference(scene);
    const std::vector<bool> mask = frame.silhouetteMask();
    int interior = 0, excludedOnObject = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (frame.objectAtCentre[i] < 0) EXPECT_TRUE(mask[i]);
        else if (mask[i]) ++excludedOnObject;
        else ++interior;
    }
    EXPECT_GT(interior, 600);
    // The outline and the three visible edges between faces, about a pixel or two wide.
    EXPECT_GT(excludedOnObject, 100);
    EXPECT_LT(excludedOnObject, interior);
}

// A sphere whose rim passes between the frame's last column of pixel
// centres (x = 0.969) and the next one outside it (x = 1.031): the border
// pixels there are within a pixel of a silhouette, as much as if it lay in
// the frame, and left out; the column beside them is not.
TEST(ReferenceRenderer, SilhouetteJustOutsideTheFrameLeavesItsBorderOut) {
    const Scene scene = sceneFrom(R"({"image": {"width": 32, "height": 32},
        "camera": {"projection": "orthographic", "position": [0, 0, 3], "target": [0, 0, 0], "height": 2},
        "lights": [{"type": "directional", "direction": [0, 0, -1]}],
        "objects": [{"type": "sphere", "center": [0.3, 0, 0], "radius": 0.73}]})");
    const ReferenceFrame frame = renderReference(scene);
    const std::vector<bool> mask = frame.silhouetteMask();
    for (int row : {15, 16}) {
        ASSERT_GE(frame.objectAtCentre[std::size_t(row) * 32 + 31], 0) << "the border pixel should see the sphere";
        EXPECT_TRUE(mask[std::size_t(row) * 32 + 31]) << "row " << row;
        EXPECT_FALSE(mask[std::size_t(row) * 32 + 30]) << "row " << row;
    }
}

TEST(ReferenceRenderer, LightEdgeMaskIsTheRingOfTheSpotsConeEdge) {
    // A spot straight down onto a plane seen from above: the cone meets the
    // plane in a circle of radius 2·tan(20°) ≈ 0.73 around the origin.
    const Scene scene = sceneFrom(R"({"image": {"width": 64, "height": 64},
        "camera": {"position": [0, 4, 0.001], "target": [0, 0, 0], "fov_y": 40},
        "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cutoff": 20}],
        "objects": [{"type": "plane", "size": 4}]})");
    const ReferenceFrame frame = renderReference(scene);
    const std::vector<bool> edges = frame.lightEdgeMask();
    // Pixels per world unit on the plane, seen from 4 above with a 40° field.
    const double pixelsPerUnit = 32.0 / (4.0 * std::tan(glm::radians(20.0)));
    const double ring = 2.0 * std::tan(glm::radians(20.0)) * pixelsPerUnit;
    int onRing = 0;
    for (int row = 0; row < 64; ++row) {
        for (int x = 0; x < 64; ++x) {
            const double r = std::hypot(x + 0.5 - 32.0, row + 0.5 - 32.0);
            const bool masked = edges[std::size_t(row) * 64 + x];
            if (masked) {
                ++onRing;
                EXPECT_NEAR(r, ring, 2.0) << "at (" << x << ", " << row << ")";
            }
        }
    }
    // A ring about two pixels wide around a circle of radius `ring`.
    EXPECT_GT(onRing, 2.0 * 3.14159 * ring);
    EXPECT_LT(onRing, 4.0 * 2.0 * 3.14159 * ring);
    // A scene without spot lights leaves nothing out for them.
    const Scene unlit = sceneFrom(R"({"image": {"width": 16, "height": 16}, "objects": [{"type": "plane"}]})");
    for (bool masked : renderReference(unlit).lightEdgeMask()) EXPECT_FALSE(masked);
}

// A unit sphere seen orthographically along −z, lit from behind and to the
// side (L = (1, 0, −1)/√2): its terminator N·L = 0 is where x = z, the
// ellipse 2x² + y² = 1 on screen, and the highlight steps there by
// ks·(−L·V)^n. The mask is exactly the pixels with an 8-neighbour across it;
// lit from the front (R·V = −L·V < 0 at the terminator) or without a
// highlight, nothing steps and nothing is left out.
TEST(ReferenceRenderer, LightEdgeMaskIsTheTerminatorUnderAHighlight) {
    auto sphereLit = [](const std::string& direction, double ks) {
        return sceneFrom(R"({"image": {"width": 64, "height": 64},
            "camera": {"projection": "orthographic", "position": [0, 0, 3], "target": [0, 0, 0], "height": 2.2},
            "lights": [{"type": "directional", "direction": )" + direction + R"(}],
            "objects": [{"type": "sphere", "radius": 1,
                         "material": {"kd": 0.5, "ks": )" + std::to_string(ks) + R"(, "shininess": 1}}]})");
    };
    const ReferenceFrame frame = renderReference(sphereLit("[-1, 0, 1]", 0.5));
    const std::vector<bool> edges = frame.lightEdgeMask();
    const std::vector<bool> silhouette = frame.silhouetteMask();
    // N·L·√2 = x − z at the pixel's centre, on the sphere; NaN off it.
    auto side = [](int x, int row) {
        const double X = (x + 0.5 - 32.0) / 32.0 * 1.1, Y = (32.0 - row - 0.5) / 32.0 * 1.1;
        const double zz = 1.0 - X * X - Y * Y;
        return zz > 0.0 ? X - std::sqrt(zz) : std::nan("");
    };
    int onTerminator = 0;
    for (int row = 1; row < 63; ++row) {
        for (int x = 1; x < 63; ++x) {
            const double here = side(x, row);
            if (std::isnan(here) || silhouette[std::size_t(row) * 64 + x]) continue;
            bool across = false;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const double there = side(x + dx, row + dy);
                    across = across || (!std::isnan(there) && (there > 0.0) != (here > 0.0));
                }
            }
            EXPECT_EQ(edges[std::size_t(row) * 64 + x], across) << "at (" << x << ", " << row << ")";
            onTerminator += across;
        }
    }
    // Two pixels wide along the half-ellipse on the sphere's face (about 2.4 radii, 35 pixels each).
    EXPECT_GT(onTerminator, 2 * 60);
    for (bool masked : renderReference(sphereLit("[1, 0, -1]", 0.5)).lightEdgeMask()) EXPECT_FALSE(masked);
    for (bool masked : renderReference(sphereLit("[-1, 0, 1]", 0.0)).lightEdgeMask()) EXPECT_FALSE(masked);
}

TEST(ImageCompare, MetricsFollowTheirDefinitions) {
    Image a, b;
    a.width = b.width = 4;
    a.height = b.height = 1;
    a.pixels = b.pixels = Image::Pixels::RgbaFloat;
    a.floats.assign(16, 0.5f);
    b.floats.assign(16, 0.5f);
    a.floats[0] = 0.5f + 2.0f / 255.0f;  // pixel 0, red and green: over 1/255, not over 4/255
    a.floats[1] = 0.5f + 2.0f / 255.0f;
    a.floats[4 * 3 + 1] = 0.6f;          // pixel 3, green: 0.1 off
    const CompareMetrics m = compareImages(a, b);
    EXPECT_NEAR(m.maxError, 0.1, 1e-6);
    EXPECT_NEAR(m.meanError, (4.0 / 255.0 + 0.1) / 12.0, 1e-6);  // over 4 pixels × 3 channels
    EXPECT_NEAR(m.rmsError, std::sqrt((2.0 * std::pow(2.0 / 255.0, 2) + 0.01) / 12.0), 1e-6);
    EXPECT_NEAR(m.psnr, 20.0 * std::log10(1.0 / m.rmsError), 1e-9);
    EXPECT_DOUBLE_EQ(m.fractionOver1, 0.5);
    EXPECT_DOUBLE_EQ(m.fractionOver4, 0.25);
    EXPECT_EQ(m.worstX, 3);
    const std::vector<bool> skipWorst = {false, false, false, true};
    const CompareMetrics without = compareImages(a, b, &skipWorst);
    EXPECT_EQ(without.pixels, 3);
    EXPECT_NEAR(without.maxError, 2.0 / 255.0, 1e-6);
    EXPECT_NEAR(without.meanError, (4.0 / 255.0) / 9.0, 1e-6);
}

// A tube far thinner than its ring (minor/major of 1e-38, each a normal
// float) once overflowed the int that counts the ray's steps along it.
TEST(ReferenceRenderer, AHairThinTorusRendersWithoutOverflow) {
    const Scene scene = test::sceneFrom(R"({"image": {"width": 8, "height": 8},
        "objects": [{"type": "torus", "major_radius": 1e19, "minor_radius": 1e-19}],
        "render": {"shading": "reference"}})");
    const ReferenceFrame frame = renderReference(scene, 1, 1);
    EXPECT_EQ(frame.image.width, 8);
}

}  // namespace
}  // namespace phongd
