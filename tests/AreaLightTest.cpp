// Area and spot lights in the reference: the area integral against Lambert's
// closed form and against brute force, and the sampling pattern. No GL.
#include "AreaLightSampling.h"
#include "TestSupport.h"
#include "Illumination.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace phongd {
namespace {

using test::sceneFrom;

// The tolerance the reference's area-light integral is written to (kAreaTolerance
// in reference/Illumination.cpp): 1e-6 in intensity, 1/4000 of an 8-bit step.
constexpr double kReferenceTolerance = 1e-6;

// Lambert's formula for a polygon: ∫ cosθ_e cosθ_r / d² dA = ½ Σ β_i (N · n̂_i),
// β_i the angle each edge subtends at P and n̂_i the unit normal of the plane
// through P and that edge.
double lambertPolygon(const glm::dvec3& P, const glm::dvec3& N, const std::vector<glm::dvec3>& corners) {
    double sum = 0.0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 a = glm::normalize(corners[i] - P);
        const glm::dvec3 b = glm::normalize(corners[(i + 1) % corners.size()] - P);
        sum += std::acos(glm::clamp(glm::dot(a, b), -1.0, 1.0)) * glm::dot(N, glm::normalize(glm::cross(a, b)));
    }
    return 0.5 * std::fabs(sum);
}

// A 1.5 × 0.5 rectangle facing down at height 1.5 above the plane y = 0;
// inverse-square falloff (every distance ≥ 1, so f_rad = 1/d² exactly),
// diffuse only: I = (Il·kd / A) ∫ cosθ_e cosθ_r / d² dA.
const char* const kRectangleScene = R"({"ambient": 0,
    "lights": [{"type": "area", "shape": "rect", "center": [0, 1.5, 0], "u": [1.5, 0, 0], "v": [0, 0, 0.5],
                "intensity": 1, "attenuation": [0, 0, 1], "samples": 256}],
    "objects": [{"type": "plane", "material": {"ka": 0, "kd": 1, "ks": 0}}]})";

TEST(AreaLight, ReferenceMatchesLambertsClosedFormForARectangle) {
    const Scene scene = sceneFrom(kRectangleScene);
    const AreaLight& light = std::get<AreaLight>(scene.lights[0]);
    const std::vector<glm::dvec3> corners = {light.center - light.u / 2.0 - light.v / 2.0,
                                             light.center + light.u / 2.0 - light.v / 2.0,
                                             light.center + light.u / 2.0 + light.v / 2.0,
                                             light.center - light.u / 2.0 + light.v / 2.0};
    const double area = glm::length(glm::cross(light.u, light.v));
    const glm::dvec3 N(0, 1, 0), V(0, 1, 0);
    for (const glm::dvec3& P : {glm::dvec3(0, 0, 0), glm::dvec3(0.6, 0, 0.1), glm::dvec3(1.5, 0, -1.0)}) {
        const double expected = lambertPolygon(P, N, corners) / area;
        const glm::dvec3 I = reference::illuminate(scene, scene.objects[0].material, P, N, V);
        EXPECT_NEAR(I.x, expected, kReferenceTolerance) << P.x << ", " << P.z;
        EXPECT_GT(expected, 0.05);  // a lit point, not a trivial zero
    }
}

// With the specular lobe, a disk, and the emitter partly below the surface's
// horizon (the integrand has a kink there), against a brute-force midpoint sum
// over 1024 × 1024 points of the disk in polar coordinates.
TEST(AreaLight, ReferenceMatchesBruteForceWithSpecularAndAHorizon) {
    const Scene scene = sceneFrom(R"({"ambient": 0,
        "lights": [{"type": "area", "shape": "disk", "center": [0, 1, 0.6], "normal": [0, -1, -0.5], "radius": 0.8,
                    "intensity": 2, "attenuation": [1, 0.3, 0.2]}],
        "objects": [{"type": "sphere", "material": {"ka": 0, "kd": 0.6, "ks": 0.5, "shininess": 16}}]})");
    const AreaLight& light = std::get<AreaLight>(scene.lights[0]);
    const Material& m = scene.objects[0].material;
    const glm::dvec3 ne = glm::normalize(light.normal);
    const glm::dvec3 x = glm::normalize(glm::cross(glm::dvec3(1, 0, 0), ne)), y = glm::cross(ne, x);
    // N tilted so that part of the disk lies behind the surface's tangent plane.
    const glm::dvec3 P(0.0, 0.0, 1.0), N = glm::normalize(glm::dvec3(0.0, 0.3, 1.0)), V(0.0, 0.0, 1.0);
    const int n = 1024;
    glm::dvec3 sum(0.0);
    for (int i = 0; i < n; ++i) {
        const double r = light.radius * std::sqrt((i + 0.5) / n);  // equal-area rings
        for (int j = 0; j < n; ++j) {
            const double phi = 2.0 * glm::pi<double>() * (j + 0.5) / n;
            const glm::dvec3 point = light.center + r * (std::cos(phi) * x + std::sin(phi) * y);
            const glm::dvec3 toLight = point - P;
            const double d = glm::length(toLight);
            const glm::dvec3 L = toLight / d;
            const double NdotL = glm::dot(N, L);
            if (NdotL <= 0.0) continue;
            const double emitter = std::max(glm::dot(ne, -L), 0.0);
            const double fRad = std::min(1.0, 1.0 / (1.0 + 0.3 * d + 0.2 * d * d));
            const glm::dvec3 R = 2.0 * NdotL * N - L;
            const double S = std::pow(std::max(glm::dot(R, V), 0.0), m.shininess);
            sum += emitter * fRad * (m.kd * m.color * NdotL + m.ks * m.specularColor * S);
        }
    }
    const glm::dvec3 expected = light.intensity * sum / double(n * n);
    const glm::dvec3 I = reference::illuminate(scene, m, P, N, V);
    ASSERT_GT(expected.x, 0.05);
    // The brute-force sum is itself good to about 1e-5 at this resolution.
    EXPECT_NEAR(I.x, expected.x, 1e-5);
}

TEST(AreaLight, SamplesAreSpreadUniformlyOverTheShape) {
    AreaLight rect;
    rect.center = {1, 2, 3};
    rect.u = {2, 0, 0};
    rect.v = {0, 0, 1};
    rect.samples = 64;
    const std::vector<glm::dvec3> points = areaLightSamples(rect);
    ASSERT_EQ(points.size(), 64u);
    glm::dvec3 mean(0.0);
    int left = 0;
    for (const glm::dvec3& p : points) {
        EXPECT_LE(std::fabs(p.x - 1.0), 1.0);
        EXPECT_LE(std::fabs(p.z - 3.0), 0.5);
        EXPECT_DOUBLE_EQ(p.y, 2.0);
        mean += p / 64.0;
        if (p.x < 1.0) ++left;
    }
    EXPECT_NEAR(glm::length(mean - rect.center), 0.0, 0.02);
    EXPECT_EQ(left, 32);  // stratified: exactly half on each side
    EXPECT_EQ(areaLightSamples(rect), points);  // deterministic

    AreaLight disk;
    disk.shape = AreaLight::Shape::Disk;
    disk.center = {0, 0, 0};
    disk.normal = {0, 0, 1};
    disk.radius = 2.0;
    disk.samples = 256;
    int inner = 0;
    for (const glm::dvec3& p : areaLightSamples(disk)) {
        EXPECT_LE(glm::length(p), 2.0 + 1e-12);
        EXPECT_NEAR(p.z, 0.0, 1e-12);
        if (glm::length(p) < std::sqrt(2.0)) ++inner;  // the inner disk holds half the area
    }
    EXPECT_NEAR(inner, 128, 8);
    // One sample is the centre: the light's point-light limit.
    disk.samples = 1;
    EXPECT_NEAR(glm::length(areaLightSamples(disk)[0]), 0.0, 1e-12);
}

TEST(SpotLight, ConeEdgeAndWarnExponentInTheReference) {
    const Scene scene = sceneFrom(R"({"ambient": 0,
        "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cutoff": 30, "exponent": 3}],
        "objects": [{"type": "plane", "material": {"ka": 0, "kd": 1, "ks": 0}}]})");
    const Material& m = scene.objects[0].material;
    const glm::dvec3 N(0, 1, 0), V(0, 1, 0);
    const double edge = 2.0 * std::tan(glm::radians(30.0));  // the cone meets the plane at d·tan(cutoff)
    EXPECT_GT(reference::illuminate(scene, m, {edge - 1e-6, 0, 0}, N, V).x, 0.0);
    EXPECT_EQ(reference::illuminate(scene, m, {edge + 1e-6, 0, 0}, N, V).x, 0.0);
    // Inside: f_ang · N·L = cos³α · cos α at the point 1 unit off the axis.
    const double cosAlpha = 2.0 / std::sqrt(5.0);
    EXPECT_NEAR(reference::illuminate(scene, m, {1, 0, 0}, N, V).x, std::pow(cosAlpha, 3) * cosAlpha, 1e-12);
}

}  // namespace
}  // namespace phongd
