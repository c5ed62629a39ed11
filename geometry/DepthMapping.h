#pragma once
// How view depth becomes the depth buffer's value (docs/programs.md, "Depth and
// coordinates"). A 24-bit fixed-point buffer fed the usual projection resolves
// about z²/near · 2⁻²⁴ at distance z: two planes 2 mm apart at 4 m are one
// value once near is 10⁻⁴. Reversed-Z — depth near/z, 1 at near and 0 at far —
// into a 32-bit float buffer with the clip volume's z in [0, w] spends the
// float's exponent where near/z is small, so the step is about z · 2⁻²³ at
// every distance, whatever near and far. It needs glClipControl (GL 4.5 or
// ARB_clip_control): under GL's own [−w, w] the window depth is ½ + ½·z/w,
// and the ½ throws those low bits away again.
#include "Scene.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <vector>

#include <glm/glm.hpp>

namespace phongd {

enum class DepthConvention {
    Reversed,  // clip z in [0, w], 1 at near, 0 at far; GL_GREATER, cleared to 0
    Standard,  // GL's [−w, w], 0 at near, 1 at far; GL_LESS, cleared to 1
};

// The projection the GL path draws with: the same x, y and w as
// ViewTransform::clipFromView (the same pixels, the same near and far clipping),
// z mapped by `convention`, between nearPlane and farPlane.
struct DepthInterval {
    double nearPlane;
    double farPlane;
};

// For the standard convention, where the step is about z²/near · 2⁻²⁴: the
// camera's [near, far] narrowed to the view depths the visible objects'
// bounding spheres span. Nothing lies outside the narrowed interval that lay
// inside the camera's, so clipping stays as the camera says (the user's near
// still clips a camera inside an object: its sphere reaches behind the eye).
DepthInterval fittedDepthRange(const Camera& camera, const ViewTransform& view,
                               const std::vector<BoundingSphere>& visible);

glm::dmat4 drawingClipFromView(const Camera& camera, double aspect, DepthConvention convention, double nearPlane,
                               double farPlane);

}  // namespace phongd
