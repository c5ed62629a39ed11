#include "Illumination.h"

#include <algorithm>
#include <cmath>

namespace phongd::reference {

namespace {

// x^n with x^0 = 1 for every x ≥ 0, 0^0 included.
double power(double x, double n) { return n == 0.0 ? 1.0 : (x > 0.0 ? std::pow(x, n) : 0.0); }

// f_rad(d) = min(1, 1 / (a0 + a1·d + a2·d²)); a zero denominator gives 1.
double radialAttenuation(const Attenuation& a, double d) {
    const double denominator = a.constant + a.linear * d + a.quadratic * d * d;
    return denominator > 1.0 ? 1.0 / denominator : 1.0;
}

}  // namespace

glm::dvec3 illuminate(const Scene& scene, const Material& m, const glm::dvec3& P, const glm::dvec3& N,
                      const glm::dvec3& V) {
    // Ambient: ka · Ia · Od.
    glm::dvec3 I = m.ka * scene.ambient * m.color;
    for (const Light& light : scene.lights) {
        glm::dvec3 L;
        double fRad = 1.0;
        glm::dvec3 Il;
        if (auto point = std::get_if<PointLight>(&light)) {
            const glm::dvec3 toLight = point->position - P;
            const double d = glm::length(toLight);
            L = d > 0.0 ? toLight / d : N;  // a light on the point: straight above it
            fRad = radialAttenuation(point->attenuation, d);
            Il = point->intensity;
        } else {
            const auto& directional = std::get<DirectionalLight>(light);
            L = -glm::normalize(directional.direction);
            Il = directional.intensity;
        }
        const double NdotL = glm::dot(N, L);
        if (NdotL <= 0.0) continue;  // no diffuse, and S = 0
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
        // f_rad · Il · [kd·Od·N·L + ks·Os·S]
        I += fRad * Il * (diffuse + m.ks * m.specularColor * S);
    }
    return I;
}

}  // namespace phongd::reference
