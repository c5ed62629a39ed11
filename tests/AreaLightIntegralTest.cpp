// The reference's area-light integral (reference/AreaLightIntegral.cpp) on
// seeded random configurations: rectangles and disks, near and far, tilted,
// grazing, partly or wholly behind the lit point's horizon; against Lambert's
// closed form where it applies exactly, and elsewhere against the numeric
// integral the reference used before, run here at a far tighter tolerance as
// the slow path. No GL.
#include "AreaLightIntegral.h"
#include "Illumination.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

namespace phongd {
namespace {

// What the reference promises (kAreaTolerance in reference/Illumination.cpp),
// in intensity units, per part (diffuse, specular).
constexpr double kPromised = 1e-6;

// Lambert's formula: ∫ cosθ_e·cosθ_r / d² dA = ½ Σ β_i (N · n̂_i) over the
// polygon's edges, the polygon cut at P's horizon first (the formula holds for
// the part above it only).
double lambert(const glm::dvec3& P, const glm::dvec3& N, std::vector<glm::dvec3> polygon) {
    std::vector<glm::dvec3> kept;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec3 &p = polygon[i], &q = polygon[(i + 1) % polygon.size()];
        const double gp = glm::dot(N, p - P), gq = glm::dot(N, q - P);
        if (gp > 0.0) kept.push_back(p);
        if ((gp > 0.0) != (gq > 0.0)) kept.push_back(p + (q - p) * (gp / (gp - gq)));
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < kept.size(); ++i) {
        const glm::dvec3 a = glm::normalize(kept[i] - P), b = glm::normalize(kept[(i + 1) % kept.size()] - P);
        const glm::dvec3 c = glm::cross(a, b);
        if (glm::length(c) == 0.0) continue;
        sum += std::acos(glm::clamp(glm::dot(a, b), -1.0, 1.0)) * glm::dot(N, glm::normalize(c));
    }
    return 0.5 * std::fabs(sum);
}

std::vector<glm::dvec3> rectangleCorners(const AreaLight& light) {
    return {light.center - light.u / 2.0 - light.v / 2.0, light.center + light.u / 2.0 - light.v / 2.0,
            light.center + light.u / 2.0 + light.v / 2.0, light.center - light.u / 2.0 + light.v / 2.0};
}

// A regular k-gon in the disk's plane: inscribed (corners on the rim) or
// circumscribed (sides touching it).
std::vector<glm::dvec3> diskPolygon(const AreaLight& light, int k, bool circumscribed) {
    const glm::dvec3 n = glm::normalize(light.normal);
    const glm::dvec3 e = glm::normalize(glm::cross(n, std::fabs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 f = glm::cross(n, e);
    const double r = circumscribed ? light.radius / std::cos(glm::pi<double>() / k) : light.radius;
    std::vector<glm::dvec3> corners;
    for (int i = 0; i < k; ++i) {
        const double phi = 2.0 * glm::pi<double>() * i / k;
        corners.push_back(light.center + r * (std::cos(phi) * e + std::sin(phi) * f));
    }
    return corners;
}

// A random light facing down at y ≈ 2 and a random lit point under it with a
// normal anywhere in the upper hemisphere's neighbourhood: some face the light,
// some see part of it behind their horizon, some are grazing, a few see none.
struct Configuration {
    Scene scene;
    glm::dvec3 P, N, V;
};

Configuration randomConfiguration(std::mt19937& random, bool disk, Attenuation attenuation, double minimumHeight) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Configuration c;
    AreaLight light;
    light.shape = disk ? AreaLight::Shape::Disk : AreaLight::Shape::Rect;
    light.center = {u(random), 2.0 + 0.5 * u(random), u(random)};
    light.u = {1.0 + 0.8 * u(random), 0.4 * u(random), 0.3 * u(random)};
    light.v = {0.3 * u(random), 0.3 * u(random), 0.7 + 0.6 * u(random)};
    if (glm::cross(light.u, light.v).y > 0.0) std::swap(light.u, light.v);  // emitting down
    light.normal = glm::normalize(glm::dvec3(0.8 * u(random), -1.0, 0.8 * u(random)));
    light.radius = 0.2 + 0.7 * (u(random) + 1.0);
    light.attenuation = attenuation;
    light.intensity = glm::dvec3(1.0);
    c.scene.lights = {light};
    c.scene.ambient = glm::dvec3(0.0);
    // Far (3 more in front of the emitter's plane, several widths aside) to near
    // (minimumHeight in front of it, under its middle).
    const glm::dvec3 n = disk ? light.normal : glm::normalize(glm::cross(light.u, light.v));
    const glm::dvec3 across = glm::normalize(glm::cross(n, glm::dvec3(0, 0, 1))), along = glm::cross(n, across);
    const double scale = std::exp(1.2 * u(random));
    c.P = light.center + (minimumHeight + 1.5 * (u(random) + 1.0)) * n + 1.2 * scale * (u(random) * across + u(random) * along);
    c.N = glm::normalize(glm::dvec3(u(random), 0.6 + 0.9 * u(random), u(random)));
    c.V = glm::normalize(glm::dvec3(2.0 * u(random), 1.0 + u(random), 2.0 * u(random)));
    return c;
}

Material diffuseOnly() {
    Material m;
    m.ka = 0.0;
    m.kd = 1.0;
    m.ks = 0.0;
    m.color = glm::dvec3(1.0);
    return m;
}

double emitterHeight(const Configuration& c) {
    const AreaLight& light = std::get<AreaLight>(c.scene.lights[0]);
    const glm::dvec3 n = light.shape == AreaLight::Shape::Rect ? glm::normalize(glm::cross(light.u, light.v))
                                                               : glm::normalize(light.normal);
    return glm::dot(n, c.P - light.center);
}

// Inverse-square falloff with every distance ≥ 1 (the point at least 1 from
// the emitter's plane) makes f_rad = 1/d² exactly, and the mean over the
// emitter Lambert's integral over its area.
TEST(AreaLightIntegral, DiffuseRectangleMatchesLambertOnRandomConfigurations) {
    std::mt19937 random(2301);
    int lit = 0, cut = 0;
    for (int i = 0; i < 300; ++i) {
        const Configuration c = randomConfiguration(random, false, {0.0, 0.0, 1.0}, 1.0);
        const AreaLight& light = std::get<AreaLight>(c.scene.lights[0]);
        ASSERT_GE(emitterHeight(c), 1.0);
        const std::vector<glm::dvec3> corners = rectangleCorners(light);
        const double expected = lambert(c.P, c.N, corners) / glm::length(glm::cross(light.u, light.v));
        const double I = reference::illuminate(c.scene, diffuseOnly(), c.P, c.N, c.V).x;
        EXPECT_NEAR(I, expected, kPromised) << "configuration " << i;
        if (expected > 1e-3) ++lit;
        const bool behind = std::any_of(corners.begin(), corners.end(), [&](const glm::dvec3& x) { return glm::dot(c.N, x - c.P) < 0.0; });
        if (behind && expected > 1e-3) ++cut;
    }
    // The sample covers what it is meant to: lit points, and lit points whose horizon cuts the light.
    EXPECT_GT(lit, 150);
    EXPECT_GT(cut, 40);
}

// A disk lies between its inscribed and its circumscribed polygon, and the
// integrand is ≥ 0: Lambert's formula on a 4096-gon of each brackets it (the
// two differ by about (π/4096)², 6e-7 of the value).
TEST(AreaLightIntegral, DiffuseDiskIsBracketedByLambertPolygonsOnRandomConfigurations) {
    std::mt19937 random(2302);
    int lit = 0;
    for (int i = 0; i < 120; ++i) {
        const Configuration c = randomConfiguration(random, true, {0.0, 0.0, 1.0}, 1.0);
        const AreaLight& light = std::get<AreaLight>(c.scene.lights[0]);
        ASSERT_GE(emitterHeight(c), 1.0);
        const double area = glm::pi<double>() * light.radius * light.radius;
        const double below = lambert(c.P, c.N, diskPolygon(light, 4096, false)) / area;
        const double above = lambert(c.P, c.N, diskPolygon(light, 4096, true)) / area;
        const double I = reference::illuminate(c.scene, diffuseOnly(), c.P, c.N, c.V).x;
        EXPECT_GE(I, below - kPromised) << "configuration " << i;
        EXPECT_LE(I, above + kPromised) << "configuration " << i;
        if (below > 1e-3) ++lit;
    }
    EXPECT_GT(lit, 60);
}

// The brute force: the midpoint sum over k × k points of the emitter's
// area-uniform parameter square (the disk by r = R·√s, φ = 2π·t). It knows
// nothing of where the integrand has kinks (the horizon, the lobe's edge,
// f_rad's clamp), which makes its own error erratic: on configuration 20 below,
// against k = 4096, 1e-7 at k = 1024 but 3.4e-6 at 768, and below 1e-6 at 1024 on
// every configuration tried (against k = 3000 on the worst ones). The previous reference's adaptive
// cubature (3×3 Gauss–Legendre cells against their quarters) is no slow path
// at this accuracy: refined to cells of 1/4096 and 1e-10, it still misses
// kinks by up to 2.7e-5 on these configurations, where cell and quarters
// agree by chance.
glm::dvec3 bruteForceMean(const AreaLight& light, const std::function<glm::dvec3(const glm::dvec3&)>& f, int k) {
    const glm::dvec3 n = glm::normalize(light.shape == AreaLight::Shape::Rect ? glm::cross(light.u, light.v) : light.normal);
    const glm::dvec3 e = glm::normalize(glm::cross(n, std::fabs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 g = glm::cross(n, e);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < k; ++i) {
        const double s = (i + 0.5) / k;
        for (int j = 0; j < k; ++j) {
            const double t = (j + 0.5) / k;
            if (light.shape == AreaLight::Shape::Rect) {
                sum += f(light.center + (s - 0.5) * light.u + (t - 0.5) * light.v);
            } else {
                const double phi = 2.0 * glm::pi<double>() * t, r = light.radius * std::sqrt(s);
                sum += f(light.center + r * (std::cos(phi) * e + std::sin(phi) * g));
            }
        }
    }
    return sum / (double(k) * k);
}

// docs/design.md §1's area-light integrand, written out here for the slow path.
glm::dvec3 integrand(const Scene& scene, const Material& m, const Configuration& c, const glm::dvec3& x) {
    const AreaLight& light = std::get<AreaLight>(scene.lights[0]);
    const glm::dvec3 ne = glm::normalize(light.shape == AreaLight::Shape::Rect ? glm::cross(light.u, light.v) : light.normal);
    const glm::dvec3 toLight = x - c.P;
    const double d = glm::length(toLight);
    const glm::dvec3 L = toLight / d;
    const double NdotL = glm::dot(c.N, L);
    if (NdotL <= 0.0) return glm::dvec3(0.0);
    const double q = light.attenuation.constant + light.attenuation.linear * d + light.attenuation.quadratic * d * d;
    const double fRad = q > 1.0 ? 1.0 / q : 1.0;
    double S;
    if (scene.render.specular == SpecularModel::Blinn) {
        S = std::pow(std::max(glm::dot(c.N, glm::normalize(L + c.V)), 0.0), m.shininess);
    } else {
        S = std::pow(std::max(glm::dot(2.0 * NdotL * c.N - L, c.V), 0.0), m.shininess);
    }
    return fRad * std::max(glm::dot(ne, -L), 0.0) * (m.kd * m.color * NdotL + m.ks * m.specularColor * S);
}

// Everything else: the default falloff (f_rad = 1), one with a clamp (f_rad = 1
// up to the distance where a0 + a1·d + a2·d² = 1), one without; Phong and
// Blinn highlights from broad to sharp; points as near as 0.3 to the light.
TEST(AreaLightIntegral, MatchesBruteForceWithHighlightsAndFalloffs) {
    std::mt19937 random(2303);
    const Attenuation falloffs[3] = {{1.0, 0.0, 0.0}, {0.2, 0.5, 0.7}, {1.0, 0.3, 0.2}};
    const double shininess[5] = {1.0, 8.0, 24.0, 90.0, 400.0};
    double worst = 0.0;
    for (int i = 0; i < 20; ++i) {
        Configuration c = randomConfiguration(random, i % 2 == 1, falloffs[i % 3], 0.3);
        c.scene.render.specular = i % 4 < 2 ? SpecularModel::Phong : SpecularModel::Blinn;
        Material m;
        m.ka = 0.0;
        m.kd = 0.6;
        m.ks = 0.5;
        m.color = {0.9, 0.6, 0.3};
        m.shininess = shininess[i % 5];
        // The highlight aimed at the light's middle in half the cases, so that its peak is on the emitter.
        if (i % 2 == 0) c.V = glm::normalize(2.0 * glm::dot(c.N, glm::normalize(std::get<AreaLight>(c.scene.lights[0]).center - c.P)) * c.N -
                                             glm::normalize(std::get<AreaLight>(c.scene.lights[0]).center - c.P));
        if (glm::dot(c.V, c.N) <= 0.0) c.V = c.N;
        const glm::dvec3 expected = bruteForceMean(std::get<AreaLight>(c.scene.lights[0]),
                                                   [&](const glm::dvec3& x) { return integrand(c.scene, m, c, x); }, 1024);
        const glm::dvec3 I = reference::illuminate(c.scene, m, c.P, c.N, c.V);
        for (int channel = 0; channel < 3; ++channel) {
            // Both parts to kPromised, and the brute force's own error.
            EXPECT_NEAR(I[channel], expected[channel], 2.0 * kPromised + 1e-6) << "configuration " << i;
            worst = std::max(worst, std::fabs(I[channel] - expected[channel]));
        }
    }
    RecordProperty("worst_difference", std::to_string(worst));
    std::printf("worst difference from the brute force: %.2g\n", worst);
}

// A sharp highlight whose peak is inside a small part of a large emitter:
// found, not missed between the cubature's first points.
TEST(AreaLightIntegral, FindsASharpHighlightOnALargeEmitter) {
    Configuration c;
    AreaLight light;
    light.center = {0.0, 1.0, 0.0};
    light.u = {8.0, 0.0, 0.0};
    light.v = {0.0, 0.0, 8.0};  // u × v points down
    c.scene.lights = {light};
    c.scene.ambient = glm::dvec3(0.0);
    c.P = {0.4, 0.0, 0.3};
    c.N = {0.0, 1.0, 0.0};
    const glm::dvec3 toPeak = glm::normalize(glm::dvec3(1.1, 1.0, -0.7) - c.P);
    c.V = 2.0 * glm::dot(c.N, toPeak) * c.N - toPeak;  // the mirror direction points at (1.1, 1, −0.7)
    Material m;
    m.ka = 0.0;
    m.kd = 0.0;
    m.ks = 1.0;
    m.shininess = 5000.0;
    const glm::dvec3 expected = bruteForceMean(light, [&](const glm::dvec3& x) { return integrand(c.scene, m, c, x); }, 2048);
    const glm::dvec3 I = reference::illuminate(c.scene, m, c.P, c.N, c.V);
    ASSERT_GT(expected.x, 1e-5);  // a lobe of a 64-unit² emitter: small, but not nothing
    EXPECT_NEAR(I.x, expected.x, 2.0 * kPromised);
}

// A broad highlight (n = 1) that is zero over all of the emitter but a
// corner: R·V > 0 only there, and the integrand there is small and has a
// kink along R·V = 0. Cut at that line, it is not missed.
TEST(AreaLightIntegral, FindsABroadHighlightInACornerOfTheEmitter) {
    Configuration c;
    AreaLight light;
    light.center = {-0.8, 1.0, -0.8};
    light.u = {2.0, 0.0, 0.0};
    light.v = {0.0, 0.0, 2.0};  // u × v points down
    c.scene.lights = {light};
    c.scene.ambient = glm::dvec3(0.0);
    c.P = {0.0, 0.0, 0.0};
    c.N = {0.0, 1.0, 0.0};
    c.V = glm::normalize(glm::dvec3(-1.0, 0.05, -1.0));  // R_V = (1, 0.05, 1)/|…|: x + z > −0.05 on the light
    Material m;
    m.ka = 0.0;
    m.kd = 0.0;
    m.ks = 1.0;
    m.shininess = 1.0;
    const glm::dvec3 expected = bruteForceMean(light, [&](const glm::dvec3& x) { return integrand(c.scene, m, c, x); }, 1024);
    ASSERT_GT(expected.x, 1e-4);
    EXPECT_NEAR(reference::illuminate(c.scene, m, c.P, c.N, c.V).x, expected.x, 2.0 * kPromised);
}

// On a smooth integrand (a disk wholly above the horizon, f_rad = 1) the two
// integrators the reference has, the cubature over the area and the boundary
// integral, agree far within their tolerance, and neither needs many points.
TEST(AreaLightIntegral, CubatureAndBoundaryIntegralAgreeOnASmoothIntegrand) {
    AreaLight light;
    light.shape = AreaLight::Shape::Disk;
    light.center = {0.0, 2.0, 0.0};
    light.normal = {0.0, -1.0, 0.0};
    light.radius = 0.5;
    const glm::dvec3 P(0.3, 0.0, 0.1), N(0.0, 1.0, 0.0);
    const auto diffuse = [&](const glm::dvec3& x) {
        const glm::dvec3 L = glm::normalize(x - P);
        return glm::dvec3(std::max(glm::dot(N, L), 0.0) * std::max(L.y, 0.0));  // N·L · n_e·(−L), n_e = −y
    };
    const reference::EmitterIntegral cubature = reference::meanOverEmitter(light, P, N, {}, 1e-8, diffuse);
    const reference::EmitterIntegral boundary = reference::diffuseMeanOverEmitter(light, P, N, 1e-8);
    EXPECT_LE(cubature.errorEstimate, 1e-8);
    EXPECT_NEAR(cubature.mean.x, boundary.mean.x, 1e-9);
    EXPECT_NEAR(boundary.mean.x, bruteForceMean(light, diffuse, 512).x, 1e-6);
    // The boundary integral is what makes the diffuse part cheap: the cubature's
    // degree-5 error estimate is pessimistic, and it spends some 2000 points here.
    EXPECT_LT(boundary.evaluations, 100);
    EXPECT_GT(cubature.evaluations, 10 * boundary.evaluations);
}

// The first cells of the cubature, before any refinement, can agree with
// their embedded degree-5 rule by chance: on the lit floor of
// docs/scenes/light-rect.json (a broad Phong highlight, n = 8, cut where
// R·V = 0; f_rad = 1/(1 + d²)), far from the light, the two rules on the
// whole cut rectangle's two or three fans agreed within 3e-7 while both were
// 3e-6 to 1e-5 off. Each fan is quartered before its estimate is trusted; these
// points, found so, are held to the tolerance against the brute force.
TEST(AreaLightIntegral, HoldsItsToleranceWhereTheFirstCellsAgreeByChance) {
    AreaLight light;
    light.center = {0.0, 1.0, 0.0};
    light.u = {1.5, 0.0, 0.0};
    light.v = {0.0, 0.0, 0.5};  // u × v points down
    light.attenuation = {1.0, 0.0, 1.0};
    const glm::dvec3 eye(0.0, 3.0, 3.0), N(0.0, 1.0, 0.0), emitterNormal(0.0, -1.0, 0.0);
    const double shininess = 8.0, tolerance = 1e-6;
    const glm::dvec3 points[] = {{-1.00738, 0.0, 1.71522}, {0.513566, 0.0, 1.5728}, {0.878332, 0.0, 1.10668},
                                 {-1.11825, 0.0, 0.55474}, {-1.00947, 0.0, 1.74874}};
    for (const glm::dvec3& P : points) {
        const glm::dvec3 V = glm::normalize(eye - P);
        reference::SpecularLobe lobe;
        lobe.axis = 2.0 * glm::dot(N, V) * N - V;
        lobe.halfWidth = std::acos(std::pow(0.5, 1.0 / shininess));
        lobe.support = lobe.axis;
        // f_rad · n_e·(−L) · (R·V)^n, zero where N·L ≤ 0 or R·V ≤ 0.
        const auto specular = [&](const glm::dvec3& x) {
            const double d = glm::length(x - P);
            const glm::dvec3 L = (x - P) / d;
            const double NdotL = glm::dot(N, L), RdotV = glm::dot(2.0 * NdotL * N - L, V);
            if (NdotL <= 0.0 || RdotV <= 0.0) return glm::dvec3(0.0);
            return glm::dvec3(std::max(glm::dot(emitterNormal, -L), 0.0) * std::pow(RdotV, shininess) / (1.0 + d * d));
        };
        const reference::EmitterIntegral cubature = reference::meanOverEmitter(light, P, N, lobe, tolerance, specular);
        // The midpoint sum's own error here, smooth and far from kinks, is under 1e-8 at 1024².
        const double expected = bruteForceMean(light, specular, 1024).x;
        ASSERT_GT(expected, 1e-3);
        EXPECT_NEAR(cubature.mean.x, expected, tolerance) << "at " << P.x << ", " << P.z;
    }
}


// The sweep that guards the integral's speed-ups: 600 seeded configurations
// (rectangles and disks, near and far, the three falloffs, Phong and Blinn
// highlights from broad to sharp, a third of the lit points looking into the
// highlight), each lit point's I as the integral gave it before they were
// made, kept in tests/area_light/sweep.txt. A faster integral must give the
// same light to within what both promise: each part (diffuse, specular)
// within kPromised of the truth, before as now, so 4 × kPromised apart at
// most. PHONGD_WRITE_AREA_LIGHT_SWEEP=path writes the file afresh from the
// integral as it is (how the kept one was made, before the speed-ups). It was
// written afresh once since, when every fan came to be quartered before its
// estimate is trusted (HoldsItsToleranceWhereTheFirstCellsAgreeByChance): the
// old values were up to 9.7e-6 off at configuration 547 (and 3.4e-6 at 427,
// 1.9e-6 at 462), where the new ones are within 1e-8 of a 3000² brute force.
TEST(AreaLightIntegral, AgreesWithTheIntegralBeforeItsSpeedUpsOnASweep) {
    std::mt19937 random(2304);
    const Attenuation falloffs[3] = {{1.0, 0.0, 0.0}, {0.2, 0.5, 0.7}, {1.0, 0.0, 1.0}};
    const double shininess[6] = {1.0, 8.0, 24.0, 90.0, 400.0, 0.0};
    std::ostringstream written;
    std::vector<glm::dvec3> now;
    for (int i = 0; i < 600; ++i) {
        Configuration c = randomConfiguration(random, i % 2 == 1, falloffs[i % 3], 0.3);
        c.scene.render.specular = (i / 2) % 2 == 0 ? SpecularModel::Phong : SpecularModel::Blinn;
        Material m;
        m.ka = 0.0;
        m.kd = 0.7;
        m.ks = 0.4;
        m.color = {0.9, 0.6, 0.3};
        m.shininess = shininess[(i / 4) % 6];
        if (i % 3 == 0) {
            const glm::dvec3 toCentre = glm::normalize(std::get<AreaLight>(c.scene.lights[0]).center - c.P);
            c.V = glm::normalize(2.0 * glm::dot(c.N, toCentre) * c.N - toCentre);
        }
        if (glm::dot(c.V, c.N) <= 0.0) c.V = c.N;
        const glm::dvec3 I = reference::illuminate(c.scene, m, c.P, c.N, c.V);
        now.push_back(I);
        char line[96];
        std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", I.x, I.y, I.z);
        written << line;
    }
    if (const char* path = std::getenv("PHONGD_WRITE_AREA_LIGHT_SWEEP")) {
        std::ofstream(path) << written.str();
        GTEST_SKIP() << "wrote " << path;
    }
    std::ifstream kept(PHONGD_AREA_LIGHT_SWEEP);
    ASSERT_TRUE(kept) << PHONGD_AREA_LIGHT_SWEEP;
    double worst = 0.0;
    int lit = 0;
    for (std::size_t i = 0; i < now.size(); ++i) {
        glm::dvec3 before;
        ASSERT_TRUE(kept >> before.x >> before.y >> before.z) << "line " << i + 1;
        for (int channel = 0; channel < 3; ++channel) {
            EXPECT_NEAR(now[i][channel], before[channel], 4.0 * kPromised) << "configuration " << i;
            worst = std::max(worst, std::fabs(now[i][channel] - before[channel]));
        }
        if (before.x > 1e-3) ++lit;
    }
    EXPECT_GT(lit, 300);  // most points see the light: the sweep measures something
    RecordProperty("worst_difference", std::to_string(worst));
    std::printf("worst difference from the integral before its speed-ups: %.2g\n", worst);
}

}  // namespace
}  // namespace phongd
