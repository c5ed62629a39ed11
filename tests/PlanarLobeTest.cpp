// The highlight's lobe on a flat face (plan/PlanarLobe.h, with
// plan/HighlightPeak.h's leastHighlightDeflection) against brute force: on
// random triangles lit by random point and directional lights and seen by
// random perspective and orthographic eyes, the true highlight S of
// DESIGN.md §1 is sampled densely, and what Gouraud's linear interpolation
// of its vertex values and flat shading's one value at the centroid miss is
// never more than the bounds the planner's planar terms are built on; nor is
// S above the lobe's height. And the bounds are not vacuous: near the worst
// case on some triangles, far below the lobe's peak curvature on many.
#include "ErrorModel.h"
#include "HighlightPeak.h"
#include "PlanarLobe.h"
#include "ShapeTraits.h"
#include "Tessellation.h"

#include "RandomDraw.h"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace phongd {
namespace {

using Draw = test::RandomDraw;

// The lobe's defining functions of δ (PlanarLobe.h), sampled.
double sampledSlope(double n, double delta) { return n * std::pow(std::cos(delta), n - 1.0) * std::sin(delta); }
double sampledCurvature(double n, double delta) {
    const double c = std::cos(delta), s = std::sin(delta);
    const double k = std::min(c + s, 2.0 / std::sqrt(3.0));
    return n * ((n - 1.0) * std::pow(c, n - 2.0) * s * s + k * std::pow(c, n - 1.0));
}

TEST(PlanarLobeTest, BoundsItsFunctionsOverTheDeflectionsLeftAndIsCloseToTheirLargest) {
    Draw draw{std::mt19937_64(1797873234)};
    for (double n : {1.0, 2.0, 2.5, 5.0, 10.0, 40.0, 150.0, 1000.0, 5000.0}) {
        for (int trial = 0; trial < 40; ++trial) {
            const double from = trial == 0 ? 0.0 : draw.uniform(0.0, trial % 2 ? 0.3 : glm::half_pi<double>());
            const std::optional<LobeOnFace> lobe = lobeOnFace(n, from);
            ASSERT_TRUE(lobe) << n;
            double height = 0.0, slope = 0.0, curvature = 0.0;
            for (int i = 0; i <= 5000; ++i) {
                const double delta = from + (glm::half_pi<double>() - from) * i / 5000.0;
                height = std::max(height, std::pow(std::cos(delta), n));
                slope = std::max(slope, sampledSlope(n, delta));
                curvature = std::max(curvature, n == 1.0 ? std::min(std::cos(delta) + std::sin(delta), 2.0 / std::sqrt(3.0))
                                                         : sampledCurvature(n, delta));
            }
            const double tolerance = 1.0 + 1e-9;
            EXPECT_GE(lobe->height * tolerance, height) << "n " << n << " from " << from;
            EXPECT_GE(lobe->slope * tolerance, slope) << "n " << n << " from " << from;
            EXPECT_GE(lobe->curvature * tolerance, curvature) << "n " << n << " from " << from;
            // The pieces it is searched in overshoot by 5 % at most.
            EXPECT_LE(lobe->curvature, 1.1 * curvature + 1e-300) << "n " << n << " from " << from;
            EXPECT_LE(lobe->slope, 1.0001 * slope + 1e-300) << "n " << n << " from " << from;
        }
    }
    // Below 2 (but at 1) f'' is unbounded at R·V = 0, and past π/2 there is no highlight.
    EXPECT_FALSE(lobeOnFace(1.5, 0.3));
    EXPECT_FALSE(lobeOnFace(0.5, 0.3));
    EXPECT_EQ(lobeOnFace(20.0, 2.0)->curvature, 0.0);
    EXPECT_EQ(lobeOnFace(20.0, 2.0)->height, 0.0);
}

// S on a face of unit normal n: flipped toward the eye with two-sided
// lighting, 0 where N·L ≤ 0, max(R·V, 0)^n.
double faceHighlight(glm::dvec3 n, const glm::dvec3& l, const glm::dvec3& v, bool twoSided,
                   double shininess) {
    if (twoSided && glm::dot(n, v) < 0.0) n = -n;
    if (glm::dot(n, l) <= 0.0) return 0.0;
    return std::pow(std::max(glm::dot(2.0 * glm::dot(n, l) * n - l, v), 0.0), shininess);
}

// The least distance from p to the triangle abc: to its plane where p's
// foot falls inside it, else to the nearest of its edges.
double distanceToTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    const glm::dvec3 foot = p - glm::dot(p - a, n) * n;
    auto inside = [&](const glm::dvec3& q, const glm::dvec3& r) { return glm::dot(glm::cross(r - q, foot - q), n) >= 0.0; };
    if (inside(a, b) && inside(b, c) && inside(c, a)) return std::abs(glm::dot(p - a, n));
    auto toSegment = [&](const glm::dvec3& q, const glm::dvec3& r) {
        const double t = std::clamp(glm::dot(p - q, r - q) / glm::dot(r - q, r - q), 0.0, 1.0);
        return glm::length(p - (q + t * (r - q)));
    };
    return std::min({toSegment(a, b), toSegment(b, c), toSegment(c, a)});
}

TEST(PlanarLobeTest, BoundsGouraudAndFlatShadingOfTheHighlightOnRandomTriangles) {
    Draw draw{std::mt19937_64(20261221)};
    const std::vector<double> shininesses = {1, 2, 5, 10, 20, 40, 80, 150, 1000};
    int cases = 0, nearWorst = 0, belowPeak = 0, lit = 0;
    double worstGouraud = 0.0, worstFlat = 0.0;
    for (int trial = 0; trial < 1500; ++trial) {
        Scene scene;
        scene.camera = draw.camera(trial % 4 == 3 ? Projection::Orthographic : Projection::Perspective, 1.5, 6.0);
        scene.render.twoSided = trial % 5 != 4;
        const ViewTransform view = makeViewTransform(scene.camera, 64, 64);

        // A triangle in a random plane near the origin, as a mesh of one
        // triangle whose normal is its plane's (FlatFaces.h).
        const glm::dvec3 normal = draw.direction(), along = glm::normalize(glm::cross(normal, draw.direction()));
        const glm::dvec3 across = glm::cross(normal, along), base = draw.inBox(-0.5, 0.5);
        const double size = draw.uniform(0.05, 1.5);
        TriangleMesh mesh;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 p = base + size * (draw.uniform(-1.0, 1.0) * along + draw.uniform(-1.0, 1.0) * across);
            mesh.positions.insert(mesh.positions.end(), {float(p.x), float(p.y), float(p.z)});
        }
        mesh.indices = {0, 1, 2};
        glm::dvec3 corner[3];
        for (int k = 0; k < 3; ++k) corner[k] = {mesh.positions[3 * k], mesh.positions[3 * k + 1], mesh.positions[3 * k + 2]};
        const glm::dvec3 cross = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
        if (!(glm::length(cross) > 1e-6)) continue;
        const glm::dvec3 n = glm::normalize(cross);
        Object object;
        object.shape = mesh;

        // A point light (without attenuation: the lobe alone) or a directional
        // one, anywhere, or half the time about where the eye's mirror image
        // sees a point near the triangle, so that its highlight falls on it
        // or beside it.
        const bool directional = trial % 3 == 2;
        glm::dvec3 toLight = draw.direction();
        if (trial % 2 == 0) {
            const glm::dvec3 near = base + 1.5 * size * (draw.uniform(-1.0, 1.0) * along + draw.uniform(-1.0, 1.0) * across);
            const glm::dvec3 v = scene.camera.projection == Projection::Orthographic ? -view.viewDirection : glm::normalize(view.eye - near);
            toLight = glm::normalize(2.0 * glm::dot(n, v) * n - v + 0.3 * draw.inBox(-1.0, 1.0));
            toLight = glm::dot(toLight, n) * glm::dot(v, n) > 0.0 ? toLight : draw.direction();
        }
        Light light;
        glm::dvec3 position(0.0), travel(0.0);
        if (directional) {
            travel = -toLight;
            light = DirectionalLight{travel, Color{1.0}};
        } else {
            position = base + toLight * draw.uniform(0.5, 4.0);
            light = PointLight{position, Color{1.0}, Attenuation{}};
        }
        const double shininess = shininesses[std::size_t(trial) % shininesses.size()];
        const std::optional<double> delta = leastHighlightDeflection(light, object, view, scene.render.twoSided);
        ASSERT_TRUE(delta);
        const std::optional<LobeOnFace> lobe = lobeOnFace(shininess, *delta);
        ASSERT_TRUE(lobe);

        // The rates a = 1/r_L and b = 1/r_E at their largest over the face.
        const double lightRate = directional ? 0.0 : 1.0 / distanceToTriangle(position, corner[0], corner[1], corner[2]);
        const double viewRate = scene.camera.projection == Projection::Orthographic
                                    ? 0.0
                                    : 1.0 / distanceToTriangle(view.eye, corner[0], corner[1], corner[2]);
        const double rate = lightRate + viewRate;
        // A circle about the centroid through the farthest corner holds the triangle.
        const glm::dvec3 centroid = (corner[0] + corner[1] + corner[2]) / 3.0;
        double radius = 0.0;
        for (const glm::dvec3& c : corner) radius = std::max(radius, glm::length(c - centroid));
        auto s = [&](const glm::dvec3& x) {
            const glm::dvec3 l = directional ? -glm::normalize(travel) : glm::normalize(position - x);
            const glm::dvec3 v = scene.camera.projection == Projection::Orthographic ? -view.viewDirection : glm::normalize(view.eye - x);
            return faceHighlight(n, l, v, scene.render.twoSided, shininess);
        };
        const double atCorner[3] = {s(corner[0]), s(corner[1]), s(corner[2])}, atCentroid = s(centroid);
        const double gouraudBound = radius * radius / 2.0 * lobe->curvature * rate * rate;
        double gouraud = 0.0, largest = 0.0;
        bool dark = false;  // some point with R·V ≤ 0
        constexpr int kSteps = 40;
        for (int i = 0; i <= kSteps; ++i) {
            for (int j = 0; i + j <= kSteps; ++j) {
                const double u = double(i) / kSteps, w = double(j) / kSteps, t = 1.0 - u - w;
                const glm::dvec3 x = t * corner[0] + u * corner[1] + w * corner[2];
                const double value = s(x);
                largest = std::max(largest, value);
                dark |= value == 0.0;
                ASSERT_LE(value, lobe->height * (1.0 + 1e-9) + 1e-12) << "trial " << trial << ": S above the lobe's height";
                gouraud = std::max(gouraud, std::abs(value - (t * atCorner[0] + u * atCorner[1] + w * atCorner[2])));
                const double flatBound = glm::length(x - centroid) * lobe->slope * rate;
                ASSERT_LE(std::abs(value - atCentroid), flatBound * (1.0 + 1e-6) + 1e-12)
                    << "trial " << trial << " n " << shininess << (directional ? " directional" : " point") << ": flat";
                if (flatBound > 1e-9) worstFlat = std::max(worstFlat, std::abs(value - atCentroid) / flatBound);
            }
        }
        // The n = 1 lobe has a kink at R·V = 0, which ErrorModel.cpp charges to first order apart.
        const bool kinked = shininess == 1.0 && largest > 0.0 && dark;
        if (!kinked) {
            ASSERT_LE(gouraud, gouraudBound * (1.0 + 1e-6) + 1e-12)
                << "trial " << trial << " n " << shininess << (directional ? " directional" : " point") << " δmin "
                << *delta << ": Gouraud misses " << gouraud << " over the bound " << gouraudBound;
            if (gouraudBound > 1e-9) worstGouraud = std::max(worstGouraud, gouraud / gouraudBound);
            nearWorst += gouraudBound > 1e-9 && gouraud > 0.1 * gouraudBound;
        }
        ++cases;
        lit += largest > 1e-3;
        belowPeak += lobe->curvature < 0.1 * shininess;
    }
    // Not vacuous: within 10× of the error on a fair share of the lit
    // triangles, within about 2× on some (the bounds hold for the worst path
    // the rates allow, and the rates are the plane's nearest), and a tenth
    // of the peak's curvature or less on many, where the lobe's peak
    // curvature was charged before.
    std::printf("[ lobe     ] %d triangles, %d lit, %d within 10x, worst Gouraud %.2f and flat %.2f of their bounds, %d below a tenth of the peak\n",
                cases, lit, nearWorst, worstGouraud, worstFlat, belowPeak);
    EXPECT_GT(nearWorst, lit / 10);
    EXPECT_GT(worstGouraud, 0.4);
    EXPECT_GT(worstFlat, 0.8);
    EXPECT_GT(belowPeak, cases / 4);
    EXPECT_GT(lit, cases / 10);
}

// The planner's planar Gouraud term against the floor as drawn: random
// planes tessellated at the level the term is asked for, under a point or
// a directional light, seen by random eyes; the highlight ks·Il·S at each
// vertex, interpolated over each triangle, against S itself at many points
// of it. The specular term (with the fixed term, which takes a light nearer
// than a cell whole) is never below what the highlight's interpolation
// misses; and where the eye's mirror image cannot line the light up with
// the floor, it is far below the lobe's peak curvature that it charged
// before. Both per-vertex terms are the lobe's bounds times the rates.
TEST(PlanarLobeTest, ThePlanarGouraudTermBoundsTheHighlightsInterpolationOnRandomFloors) {
    Draw draw{std::mt19937_64(1797881153)};
    const std::vector<double> shininesses = {1, 5, 10, 20, 40, 80, 150};
    int cases = 0, tighter = 0;
    double worst = 0.0;
    for (int trial = 0; trial < 240; ++trial) {
        Scene scene;
        scene.camera.projection = trial % 4 == 3 ? Projection::Orthographic : Projection::Perspective;
        scene.camera.position = glm::dvec3(draw.uniform(-3.0, 3.0), draw.uniform(1.0, 4.0), draw.uniform(-3.0, 3.0));
        scene.camera.target = draw.inBox(-0.5, 0.5);
        Object object;
        object.shape = Plane{draw.inBox(-0.3, 0.3) - glm::dvec3(0.0, 1.0, 0.0), glm::normalize(glm::dvec3(0.0, 1.0, 0.0) + 0.4 * draw.inBox(-1.0, 1.0)),
                             {draw.uniform(1.0, 4.0), draw.uniform(1.0, 4.0)}};
        object.material.ks = 1.0;
        object.material.shininess = shininesses[std::size_t(trial) % shininesses.size()];
        if (trial % 3 == 2) {
            scene.lights = {DirectionalLight{-glm::normalize(draw.inBox(-1.0, 1.0) + glm::dvec3(0.0, 1.5, 0.0)), Color{1.0}}};
        } else {
            scene.lights = {PointLight{glm::dvec3(draw.uniform(-3.0, 3.0), draw.uniform(0.5, 4.0), draw.uniform(-3.0, 3.0)), Color{1.0}, Attenuation{}}};
        }
        const int level = 1 + trial % 6;
        const ObjectAtView view = describeObject(scene, object, 512);
        if (!view.visible) continue;
        const ErrorTerms terms = errorTerms(view, object, ShadingMethod::Gouraud, level);
        // The lobe's peak curvature charged, as where the face's lobe is not known.
        ObjectAtView wholePeak = view;
        for (LightAtObject& light : wholePeak.lights) light.faceLobe.reset();
        const ErrorTerms peak = errorTerms(wholePeak, object, ShadingMethod::Gouraud, level);

        const ViewTransform transform = makeViewTransform(scene.camera, scene.image.width, scene.image.height);
        const MeshData mesh = tessellate(object.shape, level);
        const glm::dmat4 worldFromUnit = object.worldFromObject * shapeFromUnit(object.shape);
        const glm::dvec3 n = glm::normalize(std::get<Plane>(object.shape).normal);
        auto specular = [&](const glm::dvec3& x) {
            const glm::dvec3 l = std::visit(
                [&](const auto& light) -> glm::dvec3 {
                    if constexpr (std::is_same_v<std::decay_t<decltype(light)>, DirectionalLight>) return -glm::normalize(light.direction);
                    else if constexpr (std::is_same_v<std::decay_t<decltype(light)>, PointLight>) return glm::normalize(light.position - x);
                    else return glm::dvec3(0.0);
                },
                scene.lights[0]);
            const glm::dvec3 v = transform.orthographic ? -transform.viewDirection : glm::normalize(transform.eye - x);
            return faceHighlight(n, l, v, scene.render.twoSided, object.material.shininess);
        };
        double missed = 0.0;
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            glm::dvec3 corner[3];
            double atCorner[3];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = mesh.indices[3 * t + k];
                corner[k] = glm::dvec3(worldFromUnit * glm::dvec4(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2], 1.0));
                atCorner[k] = specular(corner[k]);
            }
            constexpr int kSteps = 16;
            for (int i = 0; i <= kSteps; ++i) {
                for (int j = 0; i + j <= kSteps; ++j) {
                    const double u = double(i) / kSteps, w = double(j) / kSteps, r = 1.0 - u - w;
                    const double value = specular(r * corner[0] + u * corner[1] + w * corner[2]);
                    missed = std::max(missed, std::abs(value - (r * atCorner[0] + u * atCorner[1] + w * atCorner[2])));
                }
            }
        }
        // The term is the lobe's curvature over the face's deflections times
        // the rates, at a quarter of the cell squared (ErrorModel.cpp's
        // gouraudPlanar; at shininess 1 with the kink's first-order part),
        // and flat shading's the lobe's slope there: what the two tests
        // above bound.
        const LightAtObject& lit = view.lights.at(0);
        ASSERT_TRUE(lit.faceLobe);
        const double cell = cellSize(object.shape, view.worldScale, level), rate = lit.lightRate + lit.viewRate;
        const bool kink = object.material.shininess == 1.0 && lit.faceLobe->height > 0.0;
        EXPECT_NEAR(terms.methodSpecular,
                    0.25 * cell * cell * lit.faceLobe->curvature * rate * rate * lit.specular + (kink ? 0.7454 * cell * rate * lit.specular : 0.0),
                    1e-9 * terms.methodSpecular + 1e-15) << "trial " << trial;
        EXPECT_NEAR(errorTerms(view, object, ShadingMethod::Flat, level).methodSpecular, 0.7454 * cell * lit.faceLobe->slope * rate * lit.specular,
                    1e-9 * terms.methodSpecular + 1e-15) << "trial " << trial;
        const double bound = terms.methodSpecular + terms.fixed;
        ASSERT_LE(missed, bound * (1.0 + 1e-6) + 1e-12) << "trial " << trial << " level " << level << " n " << object.material.shininess
                                                        << ": Gouraud misses " << missed << " of the highlight, over the term " << bound;
        // Never above the peak's by more than the flanks add (PlanarLobe.h:
        // 1.33 at most) and the search's 5 %.
        ASSERT_LE(terms.methodSpecular, peak.methodSpecular * 1.4 + 1e-12) << "trial " << trial;
        if (bound > 1e-9) worst = std::max(worst, missed / bound);
        tighter += terms.methodSpecular < 0.1 * peak.methodSpecular;
        ++cases;
    }
    std::printf("[ lobe     ] %d floors, the worst at %.2f of its term, %d at under a tenth of the peak's\n", cases, worst, tighter);
    EXPECT_GT(cases, 120);
    EXPECT_GT(worst, 0.1);
    EXPECT_GT(tighter, cases / 10);
}

}  // namespace
}  // namespace phongd
