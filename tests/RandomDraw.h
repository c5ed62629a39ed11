#pragma once
// Seeded draws of numbers, points and directions for the planner's
// property tests that build their scenes in code (HighlightPeakTest,
// PlanarLobeTest): the same seed, the same draws.
#include "Scene.h"

#include <glm/glm.hpp>

#include <cmath>

#include <random>

namespace phongd::test {

struct RandomDraw {
    std::mt19937_64 random;
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); }
    glm::dvec3 inBox(double a, double b) { return {uniform(a, b), uniform(a, b), uniform(a, b)}; }
    // A unit direction, uniform over the sphere.
    glm::dvec3 direction() {
        for (;;) {
            const glm::dvec3 v = inBox(-1.0, 1.0);
            if (glm::length(v) > 0.1 && glm::length(v) <= 1.0) return glm::normalize(v);
        }
    }
    // A camera from nearest … farthest away in a direction clear of its up
    // vector, aimed near the origin.
    Camera camera(Projection projection, double nearest, double farthest) {
        Camera camera;
        camera.projection = projection;
        glm::dvec3 toEye = direction();
        while (std::abs(toEye.y) > 0.95) toEye = direction();
        camera.position = toEye * uniform(nearest, farthest);
        camera.target = inBox(-0.3, 0.3);
        return camera;
    }
};

}  // namespace phongd::test
