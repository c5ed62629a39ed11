#include "Illumination.h"

#include "Overloaded.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

namespace phongd::reference {

namespace {

// x^n with x^0 = 1 for every x ≥ 0, 0^0 included.
double power(double x, double n) { return n == 0.0 ? 1.0 : (x > 0.0 ? std::pow(x, n) : 0.0); }

// f_rad(d) = min(1, 1 / (a0 + a1·d + a2·d²)); a zero denominator gives 1.
double radialAttenuation(const Attenuation& a, double d) {
    const double denominator = a.constant + a.linear * d + a.quadratic * d * d;
    return denominator > 1.0 ? 1.0 / denominator : 1.0;
}

// kd·Od·max(N·L, 0) + ks·Os·S for one unit of light arriving along L.
glm::dvec3 reflected(const Scene& scene, const Material& m, const glm::dvec3& N, const glm::dvec3& V,
                     const glm::dvec3& L) {
    const double NdotL = glm::dot(N, L);
    if (NdotL <= 0.0) return glm::dvec3(0.0);  // no diffuse, and S = 0
    // Diffuse: kd · Od · N·L.
    const glm::dvec3 diffuse = m.kd * m.color * NdotL;
    double S;
    if (scene.render.specular == SpecularModel::Blinn) {
        const glm::dvec3 sum = L + V;
        const double length = glm::length(sum);
        const double NdotH = length > 0.0 ? glm::dot(N, sum / length) : 0.0;
        S = power(std::max(NdotH, 0.0), m.shininess);
    } else {
        const glm::dvec3 R = 2.0 * NdotL * N - L;
        S = power(std::max(glm::dot(R, V), 0.0), m.shininess);
    }
    return diffuse + m.ks * m.specularColor * S;
}

// f_rad · f_ang · [reflected light] for unit light from a point at `position`
// (f_ang from the caller); L is a light on the point: straight above it.
glm::dvec3 fromPoint(const Scene& scene, const Material& m, const glm::dvec3& P, const glm::dvec3& N,
                     const glm::dvec3& V, const glm::dvec3& position, const Attenuation& attenuation,
                     glm::dvec3& L) {
    const glm::dvec3 toLight = position - P;
    const double d = glm::length(toLight);
    L = d > 0.0 ? toLight / d : N;
    return radialAttenuation(attenuation, d) * reflected(scene, m, N, V, L);
}

// The emitter as the reference integrates it, from the light's own fields
// (docs/design.md §1), not from the GL path's sample pattern: a map of the
// parameter square (s, t) onto the surface, with the weight that makes it
// uniform in area (its mean over the square is 1).
struct EmitterPoint {
    glm::dvec3 position;
    double weight;
};

glm::dvec3 emitterNormal(const AreaLight& light) {
    return glm::normalize(light.shape == AreaLight::Shape::Rect ? glm::cross(light.u, light.v) : light.normal);
}

// Rectangle: center + (s − ½)·u + (t − ½)·v, uniform as it is. Disk: polar,
// radius R·s at angle 2π·t, weighted 2s (the ring at radius R·s holds a share
// 2s ds of the area); the integrand stays smooth in s, unlike r = R·√s. The
// disk's frame is any orthonormal pair across its normal: the integral does
// not depend on which.
EmitterPoint emitterPoint(const AreaLight& light, double s, double t) {
    if (light.shape == AreaLight::Shape::Rect) return {light.center + (s - 0.5) * light.u + (t - 0.5) * light.v, 1.0};
    const glm::dvec3 n = glm::normalize(light.normal);
    const glm::dvec3 a = glm::abs(n);
    const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0) : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
    const glm::dvec3 e = glm::normalize(axis - glm::dot(axis, n) * n), f = glm::cross(n, e);
    const double phi = 2.0 * glm::pi<double>() * t, r = light.radius * s;
    return {light.center + r * (std::cos(phi) * e + std::sin(phi) * f), 2.0 * s};
}

// The area light's contribution: the mean over its surface of
//   Il · f_rad(d) · max(0, n_e·(−L)) · [reflected light],
// by adaptive cubature over its (area-uniform) parameter square: each cell is
// integrated by a 3×3 Gauss–Legendre rule, alone and as four quarters; where
// the two disagree by more than the cell's share of kAreaTolerance the quarters
// are refined in turn, down to cells of 1/2^kMaxDepth a side.
constexpr double kAreaTolerance = 1e-4;  // intensity units, for the whole light
constexpr int kMaxDepth = 6;

glm::dvec3 fromArea(const Scene& scene, const Material& m, const glm::dvec3& P, const glm::dvec3& N,
                    const glm::dvec3& V, const AreaLight& light) {
    const glm::dvec3 normal = emitterNormal(light);
    auto integrand = [&](double s, double t) {
        glm::dvec3 L;
        const EmitterPoint point = emitterPoint(light, s, t);
        const glm::dvec3 lit = fromPoint(scene, m, P, N, V, point.position, light.attenuation, L);
        return point.weight * std::max(glm::dot(normal, -L), 0.0) * lit;
    };
    // 3-point Gauss–Legendre on [0, 1]: nodes ½ ± √(3/5)/2, weights 5/18, 8/18, 5/18.
    static const double nodes[3] = {0.5 - std::sqrt(0.15), 0.5, 0.5 + std::sqrt(0.15)};
    static const double weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
    auto cell = [&](double s0, double t0, double size) {
        glm::dvec3 sum(0.0);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) sum += weights[i] * weights[j] * integrand(s0 + nodes[i] * size, t0 + nodes[j] * size);
        }
        return sum * size * size;
    };
    std::function<glm::dvec3(double, double, double, const glm::dvec3&, int)> refine =
        [&](double s0, double t0, double size, const glm::dvec3& whole, int depth) -> glm::dvec3 {
        const double half = size / 2.0;
        const glm::dvec3 q[4] = {cell(s0, t0, half), cell(s0 + half, t0, half), cell(s0, t0 + half, half),
                                 cell(s0 + half, t0 + half, half)};
        const glm::dvec3 quarters = q[0] + q[1] + q[2] + q[3];
        const glm::dvec3 difference = glm::abs(quarters - whole);
        if (depth >= kMaxDepth || std::max({difference.x, difference.y, difference.z}) <= kAreaTolerance * size * size) {
            return quarters;
        }
        return refine(s0, t0, half, q[0], depth + 1) + refine(s0 + half, t0, half, q[1], depth + 1) +
               refine(s0, t0 + half, half, q[2], depth + 1) + refine(s0 + half, t0 + half, half, q[3], depth + 1);
    };
    // Start from a 4×4 grid, so that a small lobe is not missed by the first estimate.
    glm::dvec3 total(0.0);
    const double size = 0.25;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) total += refine(i * size, j * size, size, cell(i * size, j * size, size), 1);
    }
    return light.intensity * total;
}

}  // namespace

glm::dvec3 illuminate(const Scene& scene, const Material& m, const glm::dvec3& P, const glm::dvec3& N,
                      const glm::dvec3& V) {
    // Ambient: ka · Ia · Od.
    glm::dvec3 I = m.ka * scene.ambient * m.color;
    for (const Light& light : scene.lights) {
        I += std::visit(
            Overloaded{
                [&](const PointLight& point) {
                    // f_rad · Il · [kd·Od·N·L + ks·Os·S]
                    glm::dvec3 L;
                    return point.intensity * fromPoint(scene, m, P, N, V, point.position, point.attenuation, L);
                },
                [&](const DirectionalLight& directional) {
                    return directional.intensity * reflected(scene, m, N, V, -glm::normalize(directional.direction));
                },
                [&](const SpotLight& spot) {
                    glm::dvec3 L;
                    const glm::dvec3 lit = fromPoint(scene, m, P, N, V, spot.position, spot.attenuation, L);
                    // Warn: f_ang = 0 outside the cone, (cos α)^e inside.
                    const double cosAlpha = glm::dot(-L, glm::normalize(spot.direction));
                    if (cosAlpha < std::cos(glm::radians(spot.cutoff))) return glm::dvec3(0.0);
                    return power(cosAlpha, spot.exponent) * spot.intensity * lit;
                },
                [&](const AreaLight& area) { return fromArea(scene, m, P, N, V, area); }},
            light);
    }
    return I;
}

}  // namespace phongd::reference
