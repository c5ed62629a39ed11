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
// How far, in world units, the triangles of a curved primitive at this level
// can lie from its true surface: the chord's depth times the radius it is in
// units of (the largest axis scale where the transform does not keep angles).
double chordDepthWorld(const Object& object, int level);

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
// The same where the surface is a circle in the plane of the ray and the
// normal (a sphere; a circular cylinder's cross-section, at the ray's
// elevation within it): exact, so that a ray steep to the surface, whose
// point under it moves little along it, is charged that little (the
// general bound takes the whole path as tangential).
double chordNormalAngleOnCircle(double elevation, double depth);

// The largest normal turn over the elevations low … high (high ≥ low): φ
// falls with the elevation where the ray reaches the depth, and rises with it
// (2·asin s, the whole path) below that. On a circle of curvature
// (chordNormalAngleOnCircle) where onCircle, else chordNormalAngle.
double chordNormalAngleOver(double low, double high, double depth, bool onCircle);

// The steepest slope of the lobe (cos α)^n, n ≥ 1, per radian of α, over the
// lobe's values c = cos α in low … high: n·c^(n−1)·√(1 − c²) rises up to
// c* = √((n − 1)/n) and falls after it; 0 where high ≤ 0 (the lobe is clamped at 0).
double lobeSlopeOver(double n, double low, double high);

// The elevation N·V of the most grazing interior pixel, one inside the rim
// of a sphere of R = grazingPixels pixels: √(2/R − 1/R²).
double lowestInteriorElevation(double grazingPixels);

// Whether chordNormalAngleOnCircle holds for the object: a sphere under a
// transform that keeps angles, or a circular cylinder.
bool chordOnCircle(const Object& object);

// Whether a transform keeps angles (its axes orthogonal, of one length), so
// that a primitive's radii of curvature are its own times that length.
bool conformal(const glm::dmat3& linear);

// How grazing the interior of a curved primitive can be seen, as the chord
// sees it: the radius in pixels of the sphere whose most grazing interior
// pixel, one inside its silhouette, has the same elevation s = √(2/R − 1/R²)
// over the surface the chord lies in. The object's own radius in pixels for
// a sphere or torus; for a circular cylinder its tube's, since its chords
// lie across the axis and the elevation that counts is the ray's within the
// cross-section, however grazing the view along the axis; for an elliptic
// or sheared one, r / sin²ψ seen at ψ from its axis.
double grazingRadiusPixels(const Object& object, const ViewTransform& transform, const BoundingSphere& bound,
                           double radiusPixels);

// The world length of one unit of the chord's depth (a radius of curvature)
// along a ray's path from the surface to the triangles: the primitive's
// smallest radius of curvature where its transform keeps angles (else
// worldScale, its largest axis), times 1/sin ψ for a circular cylinder seen
// at ψ from its axis, whose cross-section holds only the path's projection.
double chordPathUnit(const Object& object, const ViewTransform& transform, const BoundingSphere& bound,
                     double worldScale);

// The widest angle between L and V at any point of the object's bound, for
// a light toward `toLight` from its centre (`lightDistance` 0: a direction;
// `lightRadius`: an area light's extent about its centre) and the eye toward
// `toEye` (`eyeDistance` 0: orthographic).
double widestLightEyeAngle(const glm::dvec3& toEye, double eyeDistance, const glm::dvec3& toLight,
                           double lightDistance, double lightRadius, double boundRadius);

}  // namespace phongd
