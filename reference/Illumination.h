#pragma once
// docs/design.md §1 in double precision, on the CPU: the reference renderer's
// lighting, written apart from shaders/lighting.glsl so that each checks the
// other.
#include "Scene.h"

namespace phongd::reference {

// I at world point P with unit normal N (already flipped for two-sided
// lighting), seen along unit V, before clamping.
glm::dvec3 illuminate(const Scene& scene, const Material& material, const glm::dvec3& P, const glm::dvec3& N,
                      const glm::dvec3& V);

}  // namespace phongd::reference
