// The chord's bound (plan/ChordError.h) against the geometry it is argued
// from: rays through a unit sphere and a plane inside it, and the bound's
// dependence on how grazing the view and where the light is.
#include "ChordError.h"
#include "ErrorModel.h"
#include "SampleCount.h"
#include "Tessellation.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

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
    double worstShare = 0.0, worstOnCircle = 0.0, steepShare = 0.0;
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
        // The exact form on the sphere's great circle through the ray.
        const double onCircle = chordNormalAngleOnCircle(s, d);
        ASSERT_LE(angle, onCircle * (1.0 + 1e-9)) << "s " << s << ", d " << d << ", angle " << angle;
        worstOnCircle = std::max(worstOnCircle, angle / onCircle);
        // Steep rays move their point under the surface little along it:
        // there the exact form charges a fraction of the general one.
        if (s > 0.9) steepShare = std::max(steepShare, onCircle / bound);
        ++checked;
    }
    EXPECT_GT(checked, 10000);
    // Tight as well as safe: some ray comes within a few percent of it, and
    // of the exact form within rounding.
    EXPECT_GT(worstShare, 0.9);
    EXPECT_GT(worstOnCircle, 0.999);
    EXPECT_LT(steepShare, 0.5);
}

Scene sphereScene(const std::string& light, double radius = 1.0) {
    return test::sceneFrom(R"({"image": {"width": 256, "height": 256},
        "camera": {"position": [0, 0, 4]},
        "lights": [)" + light + R"(],
        "objects": [{"type": "sphere", "radius": )" + std::to_string(radius) + R"(,
                     "material": {"kd": 0.0, "ks": 0.6, "shininess": 40}}]})");
}

// A highlight's flank can reach the grazing rim only with the light behind
// the object, where the chord errs most: the bound over the whole object
// (its cells left out) must know it. Straight behind, the light reaches no
// point the eye sees (N·L > 0 only where N·V < 0): the cells know that too.
TEST(ChordErrorTest, HighlightAtTheRimOnlyWithTheLightBehind) {
    const Scene front = sphereScene(R"({"type": "directional", "direction": [0, 0, -1]})");
    const Scene behind = sphereScene(R"({"type": "directional", "direction": [0, 0, 1]})");
    const Shape& shape = front.objects[0].shape;
    ObjectAtView frontView = describeObject(front, front.objects[0], 512);
    ObjectAtView behindView = describeObject(behind, behind.objects[0], 512);
    ASSERT_FALSE(behindView.chordCells.empty());
    const ChordError behindCells = chordError(behindView, shape, 32);
    EXPECT_EQ(behindCells.diffuse + behindCells.specular, 0.0);
    frontView.chordCells = {};
    behindView.chordCells = {};
    const ChordError fromFront = chordError(frontView, shape, 32);
    const ChordError fromBehind = chordError(behindView, shape, 32);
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

// Where the ray (0, 0, −1) from `origin` meets a tessellated mesh first
// (P'), and the normal interpolated there: what the GL path shades the
// pixel with. Nothing where it misses.
struct TriangleHit {
    glm::dvec3 position, normal;
};
std::optional<TriangleHit> shootDown(const MeshData& mesh, const glm::dvec3& origin) {
    auto vertex = [](std::uint32_t i, const std::vector<float>& v) { return glm::dvec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
    std::optional<TriangleHit> nearest;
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
        if (nearest && at.z <= nearest->position.z) continue;
        const glm::dvec3 normal =
            u * vertex(index[0], mesh.normals) + v * vertex(index[1], mesh.normals) + w * vertex(index[2], mesh.normals);
        if (glm::length(normal) > 0.0) nearest = TriangleHit{at, glm::normalize(normal)};
    }
    return nearest;
}

// The pixel centre (x, row) of a 64 × 64 orthographic frame 2.2 units high, at z = 4.
glm::dvec3 pixelOrigin(int x, int row) { return {(x + 0.5 - 32.0) / 32.0 * 1.1, (32.0 - row - 0.5) / 32.0 * 1.1, 4.0}; }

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
        double worst = 0.0;
        for (int row = 0; row < 64; ++row) {
            for (int x = 0; x < 64; ++x) {
                const std::optional<TriangleHit> hit = shootDown(mesh, pixelOrigin(x, row));
                if (!hit) continue;
                // q on the unit sphere has the normal the pixel is shaded with.
                const glm::dvec3 q = hit->normal;
                worst = std::max(worst, glm::length(glm::dvec2(q) - glm::dvec2(hit->position)) * view.pixelsPerUnit);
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
    // On a sphere of 145 pixels the move passes the edge at the silhouette's
    // own level, where the step is charged for itself (below it the whole
    // object is charged), and not at twice that level.
    const Scene large = test::sceneFrom(R"({"image": {"width": 320, "height": 320},
        "camera": {"projection": "orthographic", "position": [0, 0, 4], "height": 2.2},
        "lights": [{"type": "directional", "direction": [-1, 0, 1]}],
        "objects": [{"type": "sphere", "radius": 1, "material": {"ks": 0.8, "shininess": 1}}]})");
    const ObjectAtView largeView = describeObject(large, large.objects[0], 512);
    const int outline = largeView.silhouetteLevel;
    const double step = largeView.lights[0].terminatorStep;
    EXPECT_GT(terminatorShiftPixels(largeView, large.objects[0], outline, largeView.lights[0]), terminatorEdgePixels(largeView));
    EXPECT_GE(errorTerms(largeView, large.objects[0], ShadingMethod::Phong, outline).fixed, step);
    EXPECT_LT(terminatorShiftPixels(largeView, large.objects[0], 2 * outline, largeView.lights[0]), terminatorEdgePixels(largeView));
    EXPECT_LT(errorTerms(largeView, large.objects[0], ShadingMethod::Phong, 2 * outline).fixed, step);
    // The levels above cover both sides of the rule: coarse moves past the edge, fine ones not.
    const Scene coarse = scene(3), fine = scene(12);
    const ObjectAtView coarseView = describeObject(coarse, coarse.objects[0], 512);
    const ObjectAtView fineView = describeObject(fine, fine.objects[0], 512);
    EXPECT_GT(terminatorShiftPixels(coarseView, coarse.objects[0], 3, coarseView.lights[0]), terminatorEdgePixels(coarseView));
    EXPECT_LT(terminatorShiftPixels(fineView, fine.objects[0], 12, fineView.lights[0]), terminatorEdgePixels(fineView));
}

// Diffuse and Phong highlight (§1) at a normal, seen along +z.
double intensity(const glm::dvec3& N, const glm::dvec3& L, double kd, double ks, double n) {
    const glm::dvec3 V(0.0, 0.0, 1.0);
    const double NdotL = glm::dot(N, L);
    if (NdotL <= 0.0) return 0.0;
    const glm::dvec3 R = 2.0 * NdotL * N - L;
    return kd * NdotL + ks * std::pow(std::max(glm::dot(R, V), 0.0), n);
}

// The whole chord bound against exact rays: a unit sphere seen
// orthographically, lit by a directional light from several sides, its
// diffuse and Phong highlight (§1) evaluated per pixel with the true normal
// and with the normal the tessellated sphere interpolates where the same ray
// meets it. Over the interior (every 8-neighbour on the sphere too) and off
// the terminator's flipped pixels (the comparison leaves them out), no pixel
// errs more than chordError, and the worst pixel is within a few times of it.
TEST(ChordErrorTest, WholeBoundHoldsOnExactRaysAtEveryPixel) {
    auto onSphere = [](int x, int row) {
        const glm::dvec3 o = pixelOrigin(x, row);
        return o.x * o.x + o.y * o.y < 1.0;
    };
    double closest = 0.0;
    struct Lit {
        std::vector<std::string> directions;  // one directional light each
        double kd, ks, n;
    };
    // From the eye's side, from the side, from behind (the highlight's flank
    // at the rim); and two at once whose worst pixels lie at different
    // elevations (the diffuse's at the rim, the highlight's flank further
    // in), where each light's part must be charged at every elevation.
    for (const Lit& lit : {Lit{{"[-1, -1, -1]"}, 0.6, 0.4, 8.0}, Lit{{"[1, 0.3, 0.4]"}, 0.6, 0.4, 8.0},
                           Lit{{"[-0.2, 0.5, -1]"}, 0.0, 1.0, 30.0}, Lit{{"[-0.6, 0.3, 1]"}, 0.0, 1.0, 4.0},
                           Lit{{"[1, 0.1, 0.05]", "[-0.3, -0.2, -1]"}, 0.7, 0.6, 12.0}}) {
        std::string lights, names;
        for (const std::string& direction : lit.directions) {
            lights += (lights.empty() ? "" : ", ") + std::string(R"({"type": "directional", "direction": )") + direction + "}";
            names += " " + direction;
        }
        // Not level 48 under the sanitizers (SampleCount.h): its rays, tested
        // against every triangle, are four fifths of the test's time, and the
        // bound's code is the same at every level.
        for (int level : test::kSanitizerBuild ? std::vector<int>{12, 24} : std::vector<int>{12, 24, 48}) {
            SCOPED_TRACE("lights" + names + ", level " + std::to_string(level));
            const Scene s = test::sceneFrom(R"({"image": {"width": 64, "height": 64},
                "camera": {"projection": "orthographic", "position": [0, 0, 4], "height": 2.2},
                "lights": [)" + lights + R"(],
                "objects": [{"type": "sphere", "radius": 1, "material": {"kd": )" + std::to_string(lit.kd) +
                                            R"(, "ks": )" + std::to_string(lit.ks) + R"(, "shininess": )" +
                                            std::to_string(lit.n) + "}}]}");
            const ObjectAtView view = describeObject(s, s.objects[0], 512);
            const ChordError chord = chordError(view, s.objects[0].shape, level);
            const double bound = chord.diffuse + chord.specular;
            std::vector<glm::dvec3> toLights;
            for (const Light& light : s.lights) toLights.push_back(-glm::normalize(std::get<DirectionalLight>(light).direction));
            const MeshData mesh = tessellate(s.objects[0].shape, level);
            double worst = 0.0;
            for (int row = 1; row < 63; ++row) {
                for (int x = 1; x < 63; ++x) {
                    bool interior = true;
                    for (int dy = -1; dy <= 1; ++dy) {
                        for (int dx = -1; dx <= 1; ++dx) interior = interior && onSphere(x + dx, row + dy);
                    }
                    if (!interior) continue;
                    const glm::dvec3 o = pixelOrigin(x, row);
                    const glm::dvec3 N(o.x, o.y, std::sqrt(1.0 - o.x * o.x - o.y * o.y));
                    const std::optional<TriangleHit> hit = shootDown(mesh, o);
                    if (!hit) continue;
                    double error = 0.0;
                    bool flipped = false;
                    for (const glm::dvec3& L : toLights) {
                        flipped = flipped || (glm::dot(N, L) > 0.0) != (glm::dot(hit->normal, L) > 0.0);
                        error += intensity(hit->normal, L, lit.kd, lit.ks, lit.n) - intensity(N, L, lit.kd, lit.ks, lit.n);
                    }
                    if (!flipped) worst = std::max(worst, std::abs(error));
                }
            }
            EXPECT_LE(worst, bound) << "bound " << bound * 255.0 << "/255";
            // Within a few times of the worst pixel everywhere (0.23 … 0.64 of
            // the bound here): what is left is the worst case met on no one pixel.
            EXPECT_GT(worst, 0.15 * bound) << "bound " << bound * 255.0 << "/255";
            closest = std::max(closest, worst / bound);
        }
    }
    EXPECT_GT(closest, 0.3);
}

// Where a ray meets a mesh first (Möller–Trumbore), with the normal
// interpolated there: any direction, in the mesh's own frame.
std::optional<TriangleHit> shoot(const MeshData& mesh, const glm::dvec3& origin, const glm::dvec3& direction) {
    auto vertex = [](std::uint32_t i, const std::vector<float>& v) { return glm::dvec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
    std::optional<TriangleHit> nearest;
    double nearestT = 0.0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::uint32_t* index = &mesh.indices[3 * t];
        const glm::dvec3 a = vertex(index[0], mesh.positions), b = vertex(index[1], mesh.positions),
                         c = vertex(index[2], mesh.positions);
        const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(direction, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-15) continue;
        const glm::dvec3 q = origin - a;
        const double v = glm::dot(q, p) / det;
        const glm::dvec3 r = glm::cross(q, e1);
        const double w = glm::dot(direction, r) / det;
        const double along = glm::dot(e2, r) / det;
        if (v < 0.0 || w < 0.0 || v + w > 1.0 || along <= 0.0 || (nearest && along >= nearestT)) continue;
        const double u = 1.0 - v - w;
        const glm::dvec3 normal =
            u * vertex(index[0], mesh.normals) + v * vertex(index[1], mesh.normals) + w * vertex(index[2], mesh.normals);
        if (glm::length(normal) <= 0.0) continue;
        nearest = TriangleHit{origin + along * direction, glm::normalize(normal)};
        nearestT = along;
    }
    return nearest;
}

// The whole chord bound against exact rays on a cylinder, seen from its
// side and more and more toward its axis (ψ = 60° … 12° from it), where its
// side is seen grazing in space: its chords lie across the axis, so the
// normal a pixel is shaded with strays from the true one only as the
// ray's projection on the cross-section meets the circle and its chords,
// at that projection's elevation, which the view along the axis does not
// make grazing (ChordError.h's grazingRadiusPixels). Every pixel whose
// 8-neighbours all meet the side, off the terminator's flipped pixels,
// errs no more than chordError, at every tilt.
TEST(ChordErrorTest, CylinderBoundHoldsOnExactRaysSeenTowardItsAxis) {
    constexpr double kRadius = 0.5, kHeight = 1.6;
    struct Lit {
        const char* direction;
        double kd, ks, n;
    };
    double closest = 0.0;
    for (const double tilt : {30.0, 60.0, 78.0}) {
        for (const Lit lit : {Lit{"[-1, -1, -1]", 0.6, 0.4, 8.0}, Lit{"[0.3, -0.4, -1]", 0.3, 0.7, 20.0},
                              Lit{"[-1, 0.2, -0.2]", 1.0, 0.0, 1.0}}) {
            for (const int level : {8, 24}) {
                SCOPED_TRACE("tilt " + std::to_string(tilt) + ", light " + lit.direction + ", level " + std::to_string(level));
                const Scene s = test::sceneFrom(R"({"image": {"width": 64, "height": 64},
                    "camera": {"projection": "orthographic", "position": [0, 0, 4], "height": 2.2},
                    "lights": [{"type": "directional", "direction": )" + std::string(lit.direction) + R"(}],
                    "objects": [{"type": "cylinder", "radius": 0.5, "height": 1.6,
                                 "transform": {"rotate": [)" + std::to_string(tilt) + R"(, 0, 0]},
                                 "material": {"kd": )" + std::to_string(lit.kd) + R"(, "ks": )" + std::to_string(lit.ks) +
                                                R"(, "shininess": )" + std::to_string(lit.n) + "}}]}");
                const Object& object = s.objects[0];
                const ObjectAtView view = describeObject(s, object, 512);
                const ChordError chord = chordError(view, object.shape, level);
                const double bound = chord.diffuse + chord.specular;
                const glm::dvec3 L = -glm::normalize(std::get<DirectionalLight>(s.lights[0]).direction);
                const glm::dmat4 objectFromWorld = glm::inverse(object.worldFromObject);
                const glm::dmat3 rotation(object.worldFromObject);
                const glm::dvec3 down = glm::normalize(glm::dmat3(objectFromWorld) * glm::dvec3(0.0, 0.0, -1.0));
                MeshData mesh = tessellate(object.shape, level);
                const glm::dmat4 placed = shapeFromUnit(object.shape);
                for (std::size_t v = 0; v < mesh.positions.size(); v += 3) {
                    const glm::dvec4 p = placed * glm::dvec4(mesh.positions[v], mesh.positions[v + 1], mesh.positions[v + 2], 1.0);
                    for (int k = 0; k < 3; ++k) mesh.positions[v + std::size_t(k)] = float(p[k]);
                }
                // The true surface's first hit in the object's frame: on the
                // side, its normal; nothing where it meets a cap first or misses.
                auto side = [&](int x, int row) -> std::optional<glm::dvec3> {
                    const glm::dvec3 o = glm::dvec3(objectFromWorld * glm::dvec4(pixelOrigin(x, row), 1.0));
                    const double a = down.x * down.x + down.z * down.z, b = o.x * down.x + o.z * down.z,
                                 c = o.x * o.x + o.z * o.z - kRadius * kRadius;
                    if (a <= 0.0 || b * b - a * c <= 0.0) return std::nullopt;
                    const double t = (-b - std::sqrt(b * b - a * c)) / a;
                    const glm::dvec3 hit = o + t * down;
                    if (std::abs(hit.y) > kHeight / 2.0) return std::nullopt;  // past the side: a cap or nothing
                    return glm::normalize(glm::dvec3(hit.x, 0.0, hit.z));
                };
                double worst = 0.0;
                long pixels = 0;
                for (int row = 1; row < 63; ++row) {
                    for (int x = 1; x < 63; ++x) {
                        bool interior = true;
                        for (int dy = -1; dy <= 1; ++dy) {
                            for (int dx = -1; dx <= 1; ++dx) interior = interior && side(x + dx, row + dy).has_value();
                        }
                        if (!interior) continue;
                        const glm::dvec3 N = glm::normalize(rotation * *side(x, row));
                        const glm::dvec3 o = glm::dvec3(objectFromWorld * glm::dvec4(pixelOrigin(x, row), 1.0));
                        const std::optional<TriangleHit> hit = shoot(mesh, o, down);
                        if (!hit || std::abs(hit->normal.y) > 0.5) continue;  // a cap's triangle: beside the rim
                        const glm::dvec3 shaded = glm::normalize(rotation * hit->normal);
                        if ((glm::dot(N, L) > 0.0) != (glm::dot(shaded, L) > 0.0)) continue;
                        ++pixels;
                        worst = std::max(worst, std::abs(intensity(shaded, L, lit.kd, lit.ks, lit.n) -
                                                         intensity(N, L, lit.kd, lit.ks, lit.n)));
                    }
                }
                ASSERT_GT(pixels, 100);
                EXPECT_LE(worst, bound) << "bound " << bound * 255.0 << "/255";
                closest = std::max(closest, worst / bound);
            }
        }
    }
    // Within a few times of the worst pixel, most closely at the most
    // grazing tilt (0.28 of the bound there; 0.01 … 0.2 elsewhere).
    EXPECT_GT(closest, 0.25);
}

}  // namespace
}  // namespace phongd
