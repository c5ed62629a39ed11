#pragma once
// Where an area light's M points lie: a deterministic, stratified pattern
// (the Hammersley set, mapped onto the rectangle, or onto the disk by
// Shirley and Chiu's concentric map, which keeps areas uniform), the same on
// every frame and every backend.
#include "Scene.h"

#include <vector>

namespace phongd {

// The points of a light whose "auto" samples no planner has resolved.
constexpr int kUnplannedAreaSamples = 16;

std::vector<glm::dvec3> areaLightSamples(const AreaLight& light);

// The side the light emits toward, unit: u × v for a rectangle.
glm::dvec3 areaLightNormal(const AreaLight& light);

// Parameter (s, t) in [0, 1]² to a point of the light, uniform in area.
glm::dvec3 areaLightPoint(const AreaLight& light, double s, double t);

}  // namespace phongd
