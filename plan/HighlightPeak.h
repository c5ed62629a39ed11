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
#include "ViewTransform.h"

#include <optional>

namespace phongd {

// In [0, 1]; 1 where nothing tighter is known.
double highlightPeak(const Scene& scene, const AreaLight& light, const Object& object);

// The same geometry for a point, spot or directional light, the light one
// point (or one direction, at infinity): the least deflection δ, R·V = cos δ,
// over every flat face of the object (FlatFaces.h), so that R·V ≤ cos δ
// everywhere on it and the highlight is at most cos(δ)^n there (how fast it
// can change there is PlanarLobe.h's). π where no point of a face can have a
// highlight from the light; 0 where nothing tighter is known of a face; none
// for an object without flat faces, or an area light (highlightPeak's).
std::optional<double> leastHighlightDeflection(const Light& light, const Object& object, const ViewTransform& view,
                                               bool twoSided);

}  // namespace phongd
