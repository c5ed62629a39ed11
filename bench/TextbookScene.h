#pragma once
// The textbook sphere of docs/textbook-sphere.json, which the benchmarks time.
#include "SceneParser.h"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>
#include <cmath>

#ifndef PHONGD_TEXTBOOK_SCENE
#error "PHONGD_TEXTBOOK_SCENE must name docs/textbook-sphere.json"
#endif

namespace phongd::bench {

inline Scene loadTextbookScene() {
    std::ifstream file(PHONGD_TEXTBOOK_SCENE);
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    ParseResult parsed = parseScene(text, Limits{});
    if (!parsed.ok()) throw std::runtime_error("the textbook scene does not parse: " PHONGD_TEXTBOOK_SCENE);
    return *parsed.scene;
}

// n point lights on a ring on the camera's side of the sphere, sharing the
// textbook light's intensity, so that every frame is about as bright as the
// textbook's: the scenes of the per-light cost.
inline std::vector<PointLight> ringOfPointLights(int n) {
    std::vector<PointLight> lights;
    for (int i = 0; i < n; ++i) {
        const double angle = 6.283185307179586 * i / n;
        PointLight light;
        light.position = glm::dvec3(2.8 * std::cos(angle), 2.0, 2.0 + 0.8 * std::sin(angle));
        light.intensity = Color(1.0 / n);
        lights.push_back(light);
    }
    return lights;
}

}  // namespace phongd::bench
