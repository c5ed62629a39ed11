#pragma once
// The largest the highlight S (DESIGN.md §1: (R·V)^n, or (N·H)^n for Blinn)
// can be anywhere on an object lit from anywhere on an area light, as a
// share of its height ks·Os·Il·f_rad: what the area-light term's specular and
// horizon parts scale (ErrorModel.h's AreaLightAtObject::highlightPeak). A
// sphere's or a mesh's normals point everywhere, so some point of it may see
// the light's mirror image: 1. A flat face (a plane's, a box's, a cylinder's
// cap, a small mesh's flat-shaded triangle) has one normal, and only its
// points from which the eye's mirror image in its plane lines up with the
// light can; a cylinder's side has only the normals across its axis, which
// mirror the light toward the eye only where L and V leave that plane at
// opposite angles. Where none can, the highlight is bounded below its peak,
// to 0 far from the mirror line.
#include "Scene.h"

namespace phongd {

// In [0, 1]; 1 where nothing tighter is known.
double highlightPeak(const Scene& scene, const AreaLight& light, const Object& object);

}  // namespace phongd
