#pragma once
// How far an object drawn with a method at a tessellation level will be from
// the reference — predicted from the scene alone, without rendering anything
// (what it costs is CostEstimate.h's, the one cost model). The planner (Planner.h) searches these predictions.
//
// Errors are the interior max error `phongd compare` measures (linear
// intensity, worst channel, silhouettes excluded), as upper bounds. Each term
// is a physical size — how far the normal turns across a triangle, how fast
// diffuse, highlight, spot falloff and attenuation vary across it — times a
// constant calibrated against the reference (docs/error-budget.md; the sweep
// that measures them is bench/budget_calibration.py).
#include "ChordCells.h"
#include "PlanarLobe.h"
#include "Scene.h"
#include "ShapeTraits.h"
#include "SurfaceCrossings.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <optional>
#include <vector>

namespace phongd {

// What a light contributes at an object, bounded over the object.
struct LightAtObject {
    double diffuse = 0.0;   // kd·Od·Il·f_rad at the object's nearest point: the most N·L can scale
    double specular = 0.0;  // ks·Os·Il·f_rad likewise: the highlight's height
    double lightRate = 0.0;  // how fast L turns per world unit across the object: 1/distance (0: directional)
    double viewRate = 0.0;   // how fast V turns: 1/distance from the eye (0: orthographic)
    double attenuationRate = 0.0;  // |d f_rad/dd| / f_rad: its largest relative change per world unit over the object
    // Where f_rad is clamped at 1 at the object's nearest point and released
    // farther on (D = 1 at d*): the jump of its slope there, D'(d*); else 0.
    double attenuationKink = 0.0;
    double spotExponent = 0.0;     // spot lights: e of (cos α)^e
    double spotEdgeJump = 0.0;     // the step at the cone's edge where it crosses the object, else 0
    // How far the light is behind the object as the eye sees it: −cos of the
    // angle between the directions to the light and to the eye at its
    // centre, 0 where the light is on the eye's side. A light from behind
    // lights only the rim, where the view grazes the surface.
    double behind = 0.0;
    // The widest angle between L and V over the object's bound, as they turn
    // across it (ChordError.h's widestLightEyeAngle): where the chord's bound,
    // which must hold at every pixel, can find a highlight.
    double widestLightEye = 0.0;
    // The highlight's step where N·L crosses 0 (the reference and the GL
    // path both drop the specular term there): ks·Os·Il·f_rad·(R·V)^n at the
    // terminator, as large as a light from behind makes it (0: area lights,
    // whose terminator is smeared over the light).
    double terminatorStep = 0.0;
    // An area light whose own plane cuts the object: the object's diffuse
    // from it, since the emitter's cosine max(0, n_e·(−L)) has its kink
    // there, which per-vertex shading of a flat face misses to first order.
    double emitterKink = 0.0;
    // On an object of flat faces (FlatFaces.h) lit by a point, spot or
    // directional light, with Phong's R·V: the highlight's lobe over the
    // values R·V can take there (PlanarLobe.h), the largest over the
    // object's parts; none elsewhere, where the lobe's whole peak is charged.
    std::optional<LobeOnFace> faceLobe;
    int light = 0;                 // its index in scene.lights
};

// An object as the model sees it: its shape class, its size on screen, and
// the lights at it.
struct ObjectAtView {
    using Form = ShapeForm;  // curved, planar or mesh: its shape's ShapeTraits<S>::form
    Form form = Form::Curved;
    bool visible = false;
    double pixelsPerUnit = 0.0;  // at the object's nearest point
    double radiusPixels = 0.0;   // of its bounding sphere
    double coveredPixels = 0.0;  // an estimate of the pixels it covers
    double worldScale = 1.0;     // largest axis scale of its unit form
    double shininess = 1.0;
    double ambient = 0.0;     // ka·Ia·Od, worst channel
    double background = 0.0;  // the image's background, worst channel
    bool blinn = false;
    bool orthographic = false;
    bool multisampled = false;  // the image's samples > 1: a pixel is its footprint, not its centre
    int silhouetteLevel = 1;  // the coarsest level whose silhouette is within half a pixel
    // How grazing its interior can be seen, as a sphere's radius in pixels
    // (ChordError.h's grazingRadiusPixels): what the chord's error grows with.
    double grazingPixels = 0.0;
    double chordPathUnit = 0.0;     // world units: ChordError.h's chordPathUnit
    bool chordOnCircle = false;     // ChordError.h's chordOnCircle
    double boundRadius = 0.0;       // of its world bound: no path through it is longer than twice that
    // Its surface in cells, for the chord's bound at one point at a time
    // (ChordCells.h); none where that bound does not apply.
    ChordCells chordCells;
    // Mesh: a bound that holds for each of its triangles, as drawn (computed
    // normals included, MeshSummary): the largest angle between two of a
    // triangle's vertex normals, and its longest edge in world units.
    double meshNormalTurn = 0.0;
    double meshEdge = 0.0;
    std::vector<LightAtObject> lights;
    // Where its curved surface cuts through another visible object's
    // (SurfaceCrossings.h): the frame's analysis fills them in, once every
    // object is described; none from describeObject alone.
    std::vector<SurfaceCrossing> crossings;
};

// The view and the object's world bound as the frame's analysis has them
// (FrameAnalysis.h); the second form works them out, for tests and tools.
ObjectAtView describeObject(const Scene& scene, const Object& object, const ViewTransform& transform,
                            const BoundingSphere& bound, int maxLevel);
ObjectAtView describeObject(const Scene& scene, const Object& object, int maxLevel);

// The brightest the object can be shaded: its ambient plus every light's
// diffuse and highlight at their largest over it (a texel is at most 1).
double brightestShading(const ObjectAtView& view);

// Whether the curve where the object's surface meets the other's in
// `crossing`, drawn where their triangles meet, can stray past the pixel
// the interior leaves out beside the exact one at this level.
bool crossingStrays(const ObjectAtView& view, const Object& object, const SurfaceCrossing& crossing, int level);

// The predicted error in its parts: what the chord (a curved surface's
// triangles lying inside it) and the method itself add, each for diffuse and
// specular shading, and what none explains (a spot's edge, a silhouette below
// its level, float rounding). With calibrated false every constant is 1: the
// sizes the calibration sweep fits its constants to.
struct ErrorTerms {
    double chordDiffuse = 0.0, chordSpecular = 0.0;
    double methodDiffuse = 0.0, methodSpecular = 0.0;
    double fixed = 0.0;
    double total() const { return chordDiffuse + chordSpecular + methodDiffuse + methodSpecular + fixed; }
};
ErrorTerms errorTerms(const ObjectAtView& view, const Object& object, ShadingMethod method, int level,
                      bool calibrated = true);

// Method must be Flat, Gouraud or Phong: the sum of errorTerms().
double predictObjectError(const ObjectAtView& view, const Object& object, ShadingMethod method, int level);

// How far M points of the area light stray from the light's integral at a
// visible object.
double predictAreaLightError(const Scene& scene, const AreaLight& light, int samples, const Object& object);

// The sizes predictAreaLightError scales, at the object's nearest point to
// the light's centre (bench/area_light_sweep.py fits its constants on them).
struct AreaLightAtObject {
    double diffuse = 0.0;    // kd·Od·Il·f_rad: the most the diffuse part can be
    double specular = 0.0;   // ks·Os·Il·f_rad: the highlight's height
    double whole = 0.0;      // (kd·Od + ks·Os)·Il at f_rad = 1: no error can exceed it
    double spread = 0.0;     // the light's extent over its distance: its angular size, radians
    double lobeWidth = 0.0;  // the highlight lobe's angular width as the light's points see it
    // The largest the highlight can be on the object, lit from anywhere on
    // the light, as a share of its height (HighlightPeak.h): 1 on a curved
    // surface or a mesh, less on a flat face that can't mirror the light
    // toward the eye. The specular and horizon parts scale with it.
    double highlightPeak = 1.0;
    // The least distance any point of the light has from the object (≤ 0:
    // the light may touch it, and both changes below are 1).
    double nearest = 0.0;
    // The widest angle L turns across the light from a point of the object,
    // 2·atan(diagonal / 2·nearest) (π where the light may touch it).
    double across = 0.0;
    // The most the highlight can change across the light, its height a unit,
    // where it is smooth: the lobe's slope times the angle L turns across
    // the light, at most 1. The specular part scales with it.
    double lobeChange = 1.0;
    // The highlight's step where some point sees the light cross its horizon
    // (N·L = 0 inside the light, where the highlight is dropped), in the same
    // unit; 0 where no point can. The horizon part scales with it.
    double horizonStep = 0.0;
    // The same for the diffuse integrand (N·L, the emitter's cosine and f_rad
    // across the light), which has kinks but no step; the diffuse part
    // scales with it.
    double diffuseChange = 1.0;
};
AreaLightAtObject describeAreaLight(const Scene& scene, const AreaLight& light, const Object& object);

// The narrowest visible highlight on the object against one triangle of it at
// this level, in the same units: radians of normal turn on a curved surface or
// a mesh, world units on a planar face. Flat and Gouraud shading evaluate the
// highlight at the vertices only: one narrower than a triangle can fall
// between them and be lost, or drawn in the triangle's shape (docs/stability.md).
struct HighlightResolution {
    double highlightWidth = 0.0;  // full width where the highlight falls to half its peak; 0: none to see
    double triangleSpan = 0.0;
    bool belowResolution() const { return highlightWidth > 0.0 && triangleSpan > highlightWidth; }
};
HighlightResolution highlightResolution(const ObjectAtView& view, const Object& object, int level);

// normalTurn(shape, level), the largest angle the normal turns across one
// triangle of a primitive at a level, is ShapeTraits.h's.

}  // namespace phongd
