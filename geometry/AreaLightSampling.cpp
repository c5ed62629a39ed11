#include "AreaLightSampling.h"

#include "Tessellation.h"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace phongd {

namespace {

// The base-2 radical inverse: the bits of i mirrored about the binary point.
double radicalInverse(unsigned i) {
    double result = 0.0, digit = 0.5;
    for (; i != 0; i >>= 1, digit *= 0.5) {
        if (i & 1u) result += digit;
    }
    return result;
}

}  // namespace

glm::dvec3 areaLightNormal(const AreaLight& light) {
    return light.shape == AreaLight::Shape::Rect ? glm::normalize(glm::cross(light.u, light.v))
                                                 : glm::normalize(light.normal);
}

glm::dvec3 areaLightPoint(const AreaLight& light, double s, double t) {
    if (light.shape == AreaLight::Shape::Rect) return light.center + (s - 0.5) * light.u + (t - 0.5) * light.v;
    // Concentric map of the square [-1, 1]² onto the unit disk.
    const double a = 2.0 * s - 1.0, b = 2.0 * t - 1.0;
    double r = 0.0, phi = 0.0;
    if (a != 0.0 || b != 0.0) {
        const double quarter = glm::pi<double>() / 4.0;
        if (std::fabs(a) > std::fabs(b)) {
            r = a;
            phi = quarter * (b / a);
        } else {
            r = b;
            phi = 2.0 * quarter - quarter * (a / b);
        }
    }
    const glm::dvec3 n = glm::normalize(light.normal);
    const glm::dvec3 x = perpendicular(n), y = glm::cross(n, x);
    return light.center + light.radius * r * (std::cos(phi) * x + std::sin(phi) * y);
}

std::vector<glm::dvec3> areaLightSamples(const AreaLight& light) {
    const int m = std::max(light.samples.value_or(kUnplannedAreaSamples), 1);
    // t is centred in its strata too: the radical inverse of 0 … M−1 falls on
    // multiples of 1/2^k (2^k ≥ M), so half of that moves it off the edge.
    unsigned strata = 1;
    while (strata < static_cast<unsigned>(m)) strata *= 2;
    const double offset = 0.5 / strata;
    std::vector<glm::dvec3> points;
    points.reserve(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) {
        // Hammersley: s stratified in M slices, t the radical inverse of i.
        points.push_back(areaLightPoint(light, (i + 0.5) / m, radicalInverse(static_cast<unsigned>(i)) + offset));
    }
    return points;
}

}  // namespace phongd
