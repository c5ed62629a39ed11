// The chord's bound (plan/ChordError.h) against the geometry it is argued
// from: rays through a unit sphere and a plane inside it, and the bound's
// dependence on how grazing the view and where the light is.
#include "ChordError.h"
#include "ErrorModel.h"
#include "Tessellation.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace phongd {
namespace {

// A ray meets the unit sphere at P (normal P, N·V = s) and goes on inside to
// a plane that lies at most d under the sphere (a triangle's plane through
// points of the sphere): the angle between P and the point over where it
// meets the plane is the normal turn the bound must hold, for every s and
// every plane and ray direction.
TEST(ChordErrorTest, NormalAngleBoundsEveryRayThroughASphereAndAChord) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worstShare = 0.0;
    long checked = 0;
    for (int i = 0; i < 200000; ++i) {
        const double d = std::pow(10.0, -4.0 + 2.5 * unit(random));  // depth: 1e-4 … 0.03 of the radius
        const double s = std::pow(10.0, -1.5 * unit(random));         // N·V: 0.03 … 1
        // P on the sphere, V at N·V = s around it.
        const glm::dvec3 P(0.0, 0.0, 1.0);
        const double azimuth = 2.0 * M_PI * unit(random);
        const double c = std::sqrt(1.0 - s * s);
        const glm::dvec3 V(c * std::cos(azimuth), c * std::sin(azimuth), s);
        // The plane: its closest point to the centre at depth d, somewhere
        // within the cap it cuts that holds P (angle ≤ acos(1 − d) from P).
        const double capAngle = std::acos(1.0 - d) * unit(random);
        const double turn = 2.0 * M_PI * unit(random);
        const glm::dvec3 foot(std::sin(capAngle) * std::cos(turn), std::sin(capAngle) * std::sin(turn), std::cos(capAngle));
        const double height = 1.0 - d;  // the plane x·foot = height
        const double along = glm::dot(V, foot);
        if (along <= 0.0) continue;  // the ray goes away from the plane
        const double u = (glm::dot(P, foot) - height) / along;
        if (u < 0.0) continue;  // P is under the plane: not a pixel of this triangle
        const glm::dvec3 hit = P - u * V;
        if (glm::length(hit) >= 1.0) continue;  // it left the sphere first: another triangle's pixel
        const double angle = std::acos(std::clamp(glm::dot(P, glm::normalize(hit)), -1.0, 1.0));
        const double bound = chordNormalAngle(s, d);
        ASSERT_LE(angle, bound * (1.0 + 1e-9)) << "s " << s << ", d " << d << ", angle " << angle;
        worstShare = std::max(worstShare, angle / bound);
        ++checked;
    }
    EXPECT_GT(checked, 10000);
    // Tight as well as safe: some ray comes within a few percent of it.
    EXPECT_GT(worstShare, 0.9);
}

Scene sphereScene(const std::string& light, double radius = 1.0) {
    return test::sceneFrom(R"({"image": {"width": 256, "height": 256},
        "camera": {"position": [0, 0, 4]},
        "lights": [)" + light + R"(],
        "objects": [{"type": "sphere", "radius": )" + std::to_string(radius) + R"(,
                     "material": {"kd": 0.0, "ks": 0.6, "shininess": 40}}]})");
}

// A highlight's flank can reach the grazing rim only with the light behind
// the object, where the chord errs most: the specular part must know it.
TEST(ChordErrorTest, HighlightAtTheRimOnlyWithTheLightBehind) {
    const Scene front = sphereScene(R"({"type": "directional", "direction": [0, 0, -1]})");
    const Scene behind = sphereScene(R"({"type": "directional", "direction": [0, 0, 1]})");
    const Shape& shape = front.objects[0].shape;
    const ChordError fromFront = chordError(describeObject(front, front.objects[0], 512), shape, 32);
    const ChordError fromBehind = chordError(describeObject(behind, behind.objects[0], 512), shape, 32);
    EXPECT_GT(fromBehind.specular, 3.0 * fromFront.specular);
    EXPECT_GT(fromFront.specular, 0.0);
}

// The more pixels the sphere covers, the more grazing its most grazing
// interior pixel, and the more the same level's chord errs.
TEST(ChordErrorTest, GrowsWithTheSphereOnScreen) {
    const std::string light = R"({"type": "directional", "direction": [-1, 0, -1]})";
    const Scene small = sphereScene(light, 0.25), large = sphereScene(light, 1.0);
    const ChordError a = chordError(describeObject(small, small.objects[0], 512), small.objects[0].shape, 32);
    const ChordError b = chordError(describeObject(large, large.objects[0], 512), large.objects[0].shape, 32);
    EXPECT_GT(b.specular, a.specular);
}

// A cylinder seen toward its axis is seen grazing all over its side.
TEST(ChordErrorTest, CylinderSeenTowardItsAxisIsGrazing) {
    auto cylinder = [](double tilt) {
        return test::sceneFrom(R"({"image": {"width": 256, "height": 256},
            "camera": {"position": [0, 0, 4]},
            "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
            "objects": [{"type": "cylinder", "radius": 0.5, "height": 1,
                         "transform": {"rotate": [)" + std::to_string(tilt) + R"(, 0, 0]},
                         "material": {"kd": 0.8, "ks": 0.0}}]})");
    };
    const Scene side = cylinder(0.0), endOn = cylinder(80.0);
    const ObjectAtView sideView = describeObject(side, side.objects[0], 512);
    const ObjectAtView endView = describeObject(endOn, endOn.objects[0], 512);
    EXPECT_GT(endView.grazingPixels, 10.0 * sideView.grazingPixels);
    EXPECT_GT(chordError(endView, endOn.objects[0].shape, 32).diffuse,
              2.0 * chordError(sideView, side.objects[0].shape, 32).diffuse);
}

// The GL path shades a pixel whose ray meets the triangles at P' with the
// normal interpolated there, which on a sphere is the true normal of q, the
// point of the surface radially over P': its terminator is the reference's
// moved by where q lies on screen against the pixel. Every pixel's ray is
// shot at the tessellated sphere itself, the interpolated normal taken at
// its hit, and q's distance from the pixel measured: terminatorShiftPixels
// bounds it at every level (orthographic, so a unit is the same pixels
// everywhere), and the step is charged per fragment exactly where that
// bound is over the pixels the comparison leaves out beside the terminator.
TEST(ChordErrorTest, TerminatorShiftBoundsWhereEveryPixelsNormalComesFrom) {
    auto scene = [](int level) {
        return test::sceneFrom(R"({"image": {"width": 64, "height": 64},
            "camera": {"projection": "orthographic", "position": [0, 0, 4], "height": 2.2},
            "lights": [{"type": "directional", "direction": [-1, 0, 1]}],
            "render": {"shading": "phong", "tessellation": )" + std::to_string(level) + R"(},
            "objects": [{"type": "sphere", "radius": 1, "material": {"ks": 0.8, "shininess": 1}}]})");
    };
    for (int level : {3, 6, 12}) {
        SCOPED_TRACE("level " + std::to_string(level));
        const Scene s = scene(level);
        const ObjectAtView view = describeObject(s, s.objects[0], 512);
        ASSERT_EQ(view.lights.size(), 1u);
        const double bound = terminatorShiftPixels(view, s.objects[0], level, view.lights[0]);
        const MeshData mesh = tessellate(s.objects[0].shape, level);
        auto vertex = [&](std::uint32_t i, const std::vector<float>& v) { return glm::dvec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
        double worst = 0.0;
        for (int row = 0; row < 64; ++row) {
            for (int x = 0; x < 64; ++x) {
                const glm::dvec3 origin((x + 0.5 - 32.0) / 32.0 * 1.1, (32.0 - row - 0.5) / 32.0 * 1.1, 4.0);
                // The nearest triangle the ray (0, 0, −1) meets, its hit's barycentrics.
                double nearest = 1e9;
                glm::dvec3 normal(0.0), hit(0.0);
                for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
                    const std::uint32_t* index = &mesh.indices[3 * t];
                    const glm::dvec3 a = vertex(index[0], mesh.positions), b = vertex(index[1], mesh.positions),
                                     c = vertex(index[2], mesh.positions);
                    const glm::dvec2 p(origin), pa(a), pb(b), pc(c);
                    const double area = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
                    if (std::abs(area) < 1e-15) continue;
                    const double u = ((pb.x - p.x) * (pc.y - p.y) - (pc.x - p.x) * (pb.y - p.y)) / area;
                    const double v = ((pc.x - p.x) * (pa.y - p.y) - (pa.x - p.x) * (pc.y - p.y)) / area;
                    const double w = 1.0 - u - v;
                    if (u < 0.0 || v < 0.0 || w < 0.0) continue;
                    const glm::dvec3 at = u * a + v * b + w * c;
                    if (4.0 - at.z >= nearest) continue;
                    nearest = 4.0 - at.z;
                    hit = at;
                    normal = u * vertex(index[0], mesh.normals) + v * vertex(index[1], mesh.normals) +
                             w * vertex(index[2], mesh.normals);
                }
                if (nearest == 1e9 || glm::length(normal) <= 0.0) continue;
                // q on the unit sphere has the normal the pixel is shaded with.
                const glm::dvec3 q = glm::normalize(normal);
                worst = std::max(worst, glm::length(glm::dvec2(q) - glm::dvec2(hit)) * view.pixelsPerUnit);
            }
        }
        EXPECT_LE(worst, bound) << "bound " << bound << " px";
        // Tight as well as safe: within a few times the worst pixel.
        EXPECT_GT(worst, 0.5 * bound) << "bound " << bound << " px";

        // Per fragment the step is charged where the move may pass the
        // pixels left out beside the terminator; per vertex, always.
        const double step = view.lights[0].terminatorStep;
        ASSERT_GT(step, 0.1);
        const bool past = bound > terminatorEdgePixels(view);
        const ErrorTerms phong = errorTerms(view, s.objects[0], ShadingMethod::Phong, level);
        const ErrorTerms gouraud = errorTerms(view, s.objects[0], ShadingMethod::Gouraud, level);
        EXPECT_EQ(phong.fixed >= step, past) << "fixed " << phong.fixed << ", step " << step << ", move " << bound << " px";
        EXPECT_GE(gouraud.fixed, step);
    }
    // The levels above cover both sides of the rule: coarse moves past the edge, fine ones not.
    const Scene coarse = scene(3), fine = scene(12);
    const ObjectAtView coarseView = describeObject(coarse, coarse.objects[0], 512);
    const ObjectAtView fineView = describeObject(fine, fine.objects[0], 512);
    EXPECT_GT(terminatorShiftPixels(coarseView, coarse.objects[0], 3, coarseView.lights[0]), terminatorEdgePixels(coarseView));
    EXPECT_LT(terminatorShiftPixels(fineView, fine.objects[0], 12, fineView.lights[0]), terminatorEdgePixels(fineView));
}

}  // namespace
}  // namespace phongd
