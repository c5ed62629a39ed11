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

// One point, directional or spot light at P on either side of the surface's
// horizon: N·L, and the highlight ks·Os·Il·f_rad·f_ang·S it adds just above
// the horizon (S with its N·L ≤ 0 cut left out, worst channel). Where it is
// above 0, the highlight steps from it to 0 as N·L crosses 0 (§1's S = 0
// when N·L ≤ 0): a discontinuity of the equation itself. 0 for an area light,
// whose terminator is smeared over the emitter.
struct HorizonHighlight {
    double NdotL = 0.0;
    double step = 0.0;
};
HorizonHighlight horizonHighlight(const Scene& scene, const Material& material, const Light& light, const glm::dvec3& P,
                                  const glm::dvec3& N, const glm::dvec3& V);

}  // namespace phongd::reference
