#include "Illumination.h"

#include "AreaLightIntegral.h"
#include "Overloaded.h"

#include <algorithm>
#include <cmath>

namespace phongd::reference {

namespace {

// x^n with x^0 = 1 for every x ≥ 0, 0^0 included. A whole n up to 256 by
// squaring, within an ulp or two of std::pow and several times faster: an
// area light's specular cubature calls it hundreds of times a point.
double power(double x, double n) {
    if (n == 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    if (n > 0.0 && n <= 256.0 && n == std::floor(n)) {
        double result = 1.0;
        for (unsigned e = unsigned(n); e != 0; e >>= 1, x *= x) {
            if (e & 1u) result *= x;
        }
        return result;
    }
    return std::pow(x, n);
}

// f_rad(d) = min(1, 1 / (a0 + a1·d + a2·d²)); a zero denominator gives 1.
double radialAttenuation(const Attenuation& a, double d) {
    const double denominator = a.constant + a.linear * d + a.quadratic * d * d;
    return denominator > 1.0 ? 1.0 / denominator : 1.0;
}

// S for one unit of light arriving along L, without the cut at N·L ≤ 0.
double uncutSpecularFactor(const Scene& scene, const Material& m, const glm::dvec3& N, const glm::dvec3& V,
                           const glm::dvec3& L) {
    const double NdotL = glm::dot(N, L);
    if (scene.render.specular == SpecularModel::Blinn) {
        const glm::dvec3 sum = L + V;
        const double length = glm::length(sum);
        const double NdotH = length > 0.0 ? glm::dot(N, sum / length) : 0.0;
        return power(std::max(NdotH, 0.0), m.shininess);
    }
    const glm::dvec3 R = 2.0 * NdotL * N - L;
    return power(std::max(glm::dot(R, V), 0.0), m.shininess);
}

// S for one unit of light arriving along L, 0 where N·L ≤ 0.
double specularFactor(const Scene& scene, const Material& m, const glm::dvec3& N, const glm::dvec3& V,
                      const glm::dvec3& L) {
    if (glm::dot(N, L) <= 0.0) return 0.0;  // no highlight through the back of a surface
    return uncutSpecularFactor(scene, m, N, V, L);
}

// kd·Od·max(N·L, 0) + ks·Os·S for one unit of light arriving along L.
glm::dvec3 reflected(const Scene& scene, const Material& m, const glm::dvec3& N, const glm::dvec3& V,
                     const glm::dvec3& L) {
    const double NdotL = glm::dot(N, L);
    if (NdotL <= 0.0) return glm::dvec3(0.0);  // no diffuse, and S = 0
    // Diffuse: kd · Od · N·L.
    return m.kd * m.color * NdotL + m.ks * m.specularColor * specularFactor(scene, m, N, V, L);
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

// The area light's contribution: the mean over its surface of
//   Il · f_rad(d) · max(0, n_e·(−L)) · [kd·Od·max(N·L, 0) + ks·Os·S]
// (docs/design.md §1), each part to kAreaTolerance in intensity units. The
// diffuse part is a smooth integral along the boundary of the emitter's
// part above P's horizon; the specular part is integrated over that part by
// adaptive cubature (AreaLightIntegral.h), whose cells are split first where
// the lobe is: it peaks where L is V mirrored about N, for R·V and N·H alike,
// with a half width at half maximum of acos(2^(−1/n)) in R·V's angle, which
// is L's. N·H's lobe is about twice as wide in L's angle (H turns half as fast
// as L while L and V are under 120° apart), so for Blinn the width is
// understated: more cells are split than need be, never fewer.
constexpr double kAreaTolerance = 1e-6;

glm::dvec3 fromArea(const Scene& scene, const Material& m, const glm::dvec3& P, const glm::dvec3& N,
                    const glm::dvec3& V, const AreaLight& light) {
    const double brightest = std::max({light.intensity.r, light.intensity.g, light.intensity.b});
    if (brightest <= 0.0) return glm::dvec3(0.0);
    glm::dvec3 I(0.0);
    const double diffuse = m.kd * std::max({m.color.r, m.color.g, m.color.b});
    if (diffuse > 0.0) {
        const double mean = diffuseMeanOverEmitter(light, P, N, kAreaTolerance / (brightest * diffuse)).mean.x;
        I += m.kd * m.color * mean;
    }
    const double specular = m.ks * std::max({m.specularColor.r, m.specularColor.g, m.specularColor.b});
    if (specular > 0.0) {
        const glm::dvec3 normal =
            glm::normalize(light.shape == AreaLight::Shape::Rect ? glm::cross(light.u, light.v) : light.normal);
        SpecularLobe lobe;
        if (m.shininess > 0.0) {
            lobe.axis = 2.0 * glm::dot(N, V) * N - V;
            lobe.halfWidth = std::acos(std::pow(0.5, 1.0 / m.shininess));
            // R·V = L·R_V: Phong's lobe is zero wherever L·R_V ≤ 0 (for n > 0).
            if (scene.render.specular == SpecularModel::Phong) lobe.support = lobe.axis;
        }
        auto integrand = [&](const glm::dvec3& x) {
            const glm::dvec3 toLight = x - P;
            const double d = glm::length(toLight);
            const glm::dvec3 L = toLight / d;  // d > 0: P is off the emitter's plane
            return glm::dvec3(radialAttenuation(light.attenuation, d) * std::max(glm::dot(normal, -L), 0.0) *
                              specularFactor(scene, m, N, V, L));
        };
        const double mean = meanOverEmitter(light, P, N, lobe, kAreaTolerance / (brightest * specular), integrand).mean.x;
        I += m.ks * m.specularColor * mean;
    }
    return light.intensity * I;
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

HorizonHighlight horizonHighlight(const Scene& scene, const Material& m, const Light& light, const glm::dvec3& P,
                                  const glm::dvec3& N, const glm::dvec3& V) {
    // L, and Il·f_rad·f_ang (worst channel) at P.
    auto brightest = [](const Color& c) { return std::max({c.r, c.g, c.b}); };
    auto fromPosition = [&](const glm::dvec3& position, const Attenuation& attenuation, glm::dvec3& L) {
        const glm::dvec3 toLight = position - P;
        const double d = glm::length(toLight);
        L = d > 0.0 ? toLight / d : N;
        return radialAttenuation(attenuation, d);
    };
    glm::dvec3 L(0.0);
    const double arriving = std::visit(
        Overloaded{[&](const PointLight& point) { return brightest(point.intensity) * fromPosition(point.position, point.attenuation, L); },
                   [&](const DirectionalLight& directional) {
                       L = -glm::normalize(directional.direction);
                       return brightest(directional.intensity);
                   },
                   [&](const SpotLight& spot) {
                       const double f = fromPosition(spot.position, spot.attenuation, L);
                       const double cosAlpha = glm::dot(-L, glm::normalize(spot.direction));
                       if (cosAlpha < std::cos(glm::radians(spot.cutoff))) return 0.0;
                       return brightest(spot.intensity) * f * power(cosAlpha, spot.exponent);
                   },
                   [&](const AreaLight&) { return 0.0; }},
        light);
    HorizonHighlight horizon;
    if (arriving <= 0.0) return horizon;
    horizon.NdotL = glm::dot(N, L);
    horizon.step = m.ks * brightest(m.specularColor) * arriving * uncutSpecularFactor(scene, m, N, V, L);
    return horizon;
}

}  // namespace phongd::reference
