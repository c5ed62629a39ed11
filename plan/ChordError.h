#pragma once
// The chord's error: how far a curved primitive drawn as triangles is shaded
// from the true surface the reference intersects, for every method (the part
// of ErrorModel.h's errorTerms that per-fragment shading keeps). Derived from
// the geometry, not fitted (the argument is in ChordError.cpp and
// docs/error-budget.md), so that it bounds the error on any scene, not only on
// the scenes a constant was measured on.
#include "ErrorModel.h"
#include "Scene.h"
#include "ViewTransform.h"

namespace phongd {

// The chord's diffuse and specular parts at this level, each summed over the
// lights, for a curved primitive (sphere, cylinder, torus).
struct ChordError {
    double diffuse = 0.0;
    double specular = 0.0;
};
ChordError chordError(const ObjectAtView& view, const Shape& shape, int level);

// How far, in pixels on screen, the chord can move a light's terminator
// (where N·L = 0) on the object at this level, shaded per fragment: the GL
// path shades a pixel with the true normal of a point of the surface near
// the one the reference sees there (ChordError.cpp). Where that is under
// terminatorEdgePixels, every pixel on which the two sides of the
// terminator disagree lies beside the terminator the reference sees, which
// the comparison leaves out with a light's own discontinuities
// (ReferenceFrame::lightEdgeMask): the highlight's step there is no error
// of the interior.
double terminatorShiftPixels(const ObjectAtView& view, const Object& object, int level, const LightAtObject& light);
// The comparison leaves out the pixels within one pixel of the terminator
// (an 8-neighbour across it): half a pixel leaves the other half to the
// terminator's curve on screen; a multisampled pixel reaches √½ from its
// centre, which leaves a quarter.
double terminatorEdgePixels(const ObjectAtView& view);

// The largest angle (radians) between the normal a pixel is shaded with on
// the triangles and the true normal where the same ray meets the surface, at
// a pixel whose true normal has N·V = elevation, for triangles that lie up to
// `depth` inside the surface (in units of its smallest radius of curvature).
double chordNormalAngle(double elevation, double depth);

// How grazing the interior of a curved primitive can be seen, as the radius
// in pixels of the sphere that would be seen as grazing a pixel inside its
// silhouette (N·V = √(2/R − 1/R²) there): the object's own radius in pixels
// for a sphere, more for a cylinder seen toward its axis, whose whole side
// is then seen at a grazing angle.
double grazingRadiusPixels(const Object& object, const ViewTransform& transform, const BoundingSphere& bound,
                           double radiusPixels);

// The widest angle between L and V at any point of the object's bound, for
// a light toward `toLight` from its centre (`lightDistance` 0: a direction;
// `lightRadius`: an area light's extent about its centre) and the eye toward
// `toEye` (`eyeDistance` 0: orthographic).
double widestLightEyeAngle(const glm::dvec3& toEye, double eyeDistance, const glm::dvec3& toLight,
                           double lightDistance, double lightRadius, double boundRadius);

}  // namespace phongd
