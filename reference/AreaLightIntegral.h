#pragma once
// The mean of a function over an area light's surface, as the reference
// needs it (docs/design.md §1: the light gives the mean over its emitter of
// f_rad · the emitter's cosine · the reflected light): by adaptive cubature
// over the part of the emitter above the lit point's horizon, cut exactly.
//
// Cutting the emitter at the horizon (where N·L = 0 and the integrand has a
// kink) leaves an integrand that is smooth on what remains, apart from the
// specular lobe, which is narrow but whose axis is known: so a degree-7
// rule with an embedded degree-5 one (Genz and Malik's) converges fast
// where the integrand is smooth, and cells are split first where the lobe is.
#include "Scene.h"

#include <functional>
#include <optional>

namespace phongd::reference {

// Where the integrand is sharp: the direction from the lit point in which its
// specular peak lies, and the lobe's angular half width at half its maximum,
// in that direction's angle (0: no lobe to look for); and, where the lobe is
// zero on one side of a plane through P (Phong's R·V > 0 where L·R_V > 0, R_V
// being V mirrored about N), that plane's normal: the region is cut there too,
// so that no lobe lying in a corner of the emitter is missed.
struct SpecularLobe {
    glm::dvec3 axis{0.0, 0.0, 1.0};
    double halfWidth = 0.0;
    std::optional<glm::dvec3> support;
};

struct EmitterIntegral {
    glm::dvec3 mean{0.0};        // the mean over the whole emitter's area
    double errorEstimate = 0.0;  // the sum over cells of |degree 7 − degree 5|, per channel at its largest
    int evaluations = 0;         // how often f was called
};

// Evaluations at which the refinement stops, whatever its estimate: a
// pathological integrand costs at most this many per lit point.
constexpr int kMaxEmitterEvaluations = 20000;

// The mean over the light's whole surface of f(x), x a point of the emitter,
// where f is taken as 0 wherever N·(x − P) ≤ 0 (behind P's horizon) or P is not
// in front of the emitter; refined until the error estimate is within
// `tolerance` (or kMaxEmitterEvaluations).
EmitterIntegral meanOverEmitter(const AreaLight& light, const glm::dvec3& P, const glm::dvec3& N,
                                const SpecularLobe& lobe, double tolerance,
                                const std::function<glm::dvec3(const glm::dvec3&)>& f);

// The diffuse part alone, in one dimension: the mean over the light's surface of
// f_rad(d)·max(0, n_e·(−L))·max(0, N·L), as the integral of a smooth function
// along the visible part's boundary (the divergence theorem; for f_rad = 1/d²
// this is Lambert's formula for a polygon). Refined until Gauss and Kronrod
// agree within `tolerance` (as a mean); the same value in each channel.
EmitterIntegral diffuseMeanOverEmitter(const AreaLight& light, const glm::dvec3& P, const glm::dvec3& N,
                                       double tolerance);

}  // namespace phongd::reference
