#include "ChordError.h"

#include "ChordCells.h"
#include "Overloaded.h"
#include "ShapeTraits.h"
#include "Tessellation.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace phongd {

// --- The argument
//
// A pixel's ray meets the true surface at P (the reference's point, normal N)
// and the triangles at P', up to a depth D inside the surface (the triangles'
// vertices lie on it; D is the most a triangle's plane sinks below the
// surface between them). The normal a pixel is shaded with at P' is the
// vertices' normals interpolated at P' and renormalised: on a sphere and a
// cylinder that is exactly the surface's normal at the point of the surface
// radially over P' (the vertex normals are the vertices' directions from the
// centre or the axis, and interpolation is linear in world space); on a torus
// it is the direction from a point on a chord of the tube's centre circle,
// off by at most that chord's sagitta over the tube's radius.
//
// So the shading normal differs from N by how far the surface's normal turns
// between P and the point over P'. Let N·V = s at P (the ray's elevation over
// the tangent plane is asin s), κ the largest curvature of the surface and
// d = κ·D the depth in units of its smallest radius of curvature. Along the
// ray, at a distance u past P, the ray is u·s − κ·u²·(1 − s²)/2 deep at most.
// It meets the triangle's plane before it reaches the depth D (the plane lies
// no deeper than D, so every point that deep is past it), at a tangential
// distance x whose normal turn κ·x is at most s − √(s² − 2d) (exact to second order, largest where the ray is
// most tangent), which is about d/s: the chord's error grows as the surface is
// seen more grazing. The interior leaves out the pixels within one pixel of a
// silhouette (ReferenceFrame::silhouetteMask), so on a sphere of R pixels
// the most grazing interior pixel, one pixel inside the rim, has
// s = √(2/R − 1/R²). (Where s² < 2d the ray may never reach the depth d,
// and a triangle's plane tilted against it may be crossed anywhere along its
// path through the surface: up to 2·asin s, the whole path.)
//
// On a sphere the ray, P and the centre lie in one plane, where the surface is
// a circle and the point the ray reaches at the depth d is known exactly
// (chordNormalAngleOnCircle): a steep ray's lies almost straight under P, and
// its normal turn is d·√(1 − s²)/s, not d/s. A circular cylinder's triangles
// are strips along its axis, so ray, surface and triangles meet as their
// projections on the cross-section do: the same circle, at the elevation of
// the ray's projection (grazingRadiusPixels).
//
// What that normal turn φ costs in intensity: the diffuse term max(N·L, 0)
// changes by at most φ (its slope per radian is at most 1); the specular lobe
// max(R·V, 0)^n by at most 2φ (R turns twice as fast as N) times the lobe's
// steepest slope, n·c^(n−1)·√(1 − c²) at c = cos α, over the lobe's values the
// pixel can have. Near the rim that slope is small unless the light is behind
// the object: R·V = 2(N·L)(N·V) − L·V, and with N·V = s and ψ the angle
// between L and V, N is at least acos s − ψ from L, so
// R·V ≤ 2s·cos(max(0, acos s − ψ)) − cos ψ, which grows with ψ: at a grazing
// pixel only a light from behind can put a highlight's flank there (for
// Blinn's N·H, H is ψ/2 from V: N·H ≤ cos(max(0, acos s − ψ/2))). The bound is the
// largest, over the elevations an interior pixel can have, of φ(s) times that
// slope (φ falls with s, the slope's cap rises with it: taken over intervals
// of s, each at φ of its lowest end and the slope of its highest, which is an
// upper bound on every s within it).
//
// P and P' are also apart by at most (φ + d) radii of curvature, where L and
// f_rad differ a little: the planar terms' rates times that distance. V does
// not: P' lies on P's own ray from the eye, so the GL path's V at P' is the
// reference's at P.
//
// That bound takes, per elevation, the steepest lobe any normal of that
// elevation could have with L and V at their widest apart over the object.
// ChordCells.cpp bounds the same per-pixel cost point by point instead (each
// cell of the surface with its own normals, L and V); where it applies both
// are bounds on every interior pixel, and chordError charges the smaller.

namespace {

constexpr double kPi = glm::pi<double>();

// How deep the triangles lie inside the surface (units of its smallest
// radius of curvature) and how far the interpolated normal strays apart from
// that (radians), at a level.
struct ChordShape {
    double depth = 0.0;
    double interpolation = 0.0;
};

ChordShape chordShape(const Shape& shape, int level) {
    ChordShape chord;
    std::visit(Overloaded{
                   [&](const Sphere&) {
                       // A cell's legs turn the normal by at most θ each; a
                       // triangle of two legs is held by the circle on its
                       // hypotenuse, radius θ/√2.
                       chord.depth = 1.0 - std::cos(normalTurn(shape, level) / std::sqrt(2.0));
                   },
                   [&](const Cylinder&) {
                       // Straight along the axis: only the slice's sagitta.
                       chord.depth = 1.0 - std::cos(normalTurn(shape, level) / 2.0);
                   },
                   [&](const Torus& torus) {
                       const double r = torus.minorRadius, R = torus.majorRadius;
                       const double tube = 2.0 * kPi / torusMinorSegments(level);
                       const double around = 2.0 * kPi / aroundSegments(level);
                       // The smallest radius of curvature: the tube's, or the
                       // inner equator's R − r around the axis where that is less.
                       const double rc = std::max(std::min(r, R - r), 1e-3 * r);
                       const double sagitta = R * (1.0 - std::cos(around / 2.0));  // of the centre circle's chord
                       chord.depth = (r * (1.0 - std::cos(tube / 2.0)) + (R + r) * (1.0 - std::cos(around / 2.0))) / rc;
                       chord.interpolation = sagitta / std::max(r - sagitta, 1e-9);
                   },
                   [&](const auto&) {},
               },
               shape);
    return chord;
}

// The radius of curvature across the terminator (world units), and the one
// the chord's depth is in units of: the smallest, over which a tangential
// distance x turns the normal by at most x / depthUnit.
struct CurvatureRadii {
    double acrossTerminator = 0.0, depthUnit = 0.0;
};
CurvatureRadii curvatureRadii(const Object& object) {
    const glm::dmat3 linear(object.worldFromObject);
    const double scale = std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
    CurvatureRadii radii;
    std::visit(Overloaded{
                   [&](const Sphere& sphere) { radii.acrossTerminator = radii.depthUnit = sphere.radius * scale; },
                   [&](const Cylinder& cylinder) { radii.acrossTerminator = radii.depthUnit = cylinder.radius * scale; },
                   [&](const Torus& torus) {
                       const double r = torus.minorRadius, R = torus.majorRadius;
                       radii.acrossTerminator = r * scale;
                       radii.depthUnit = std::max(std::min(r, R - r), 1e-3 * r) * scale;
                   },
                   [&](const auto&) {},
               },
               object.shape);
    return radii;
}

}  // namespace

bool conformal(const glm::dmat3& linear) {
    const double x = glm::length(linear[0]), y = glm::length(linear[1]), z = glm::length(linear[2]);
    constexpr double kTolerance = 1e-9;
    const double largest = std::max({x, y, z});
    return std::abs(x - y) <= kTolerance * largest && std::abs(x - z) <= kTolerance * largest &&
           std::abs(glm::dot(linear[0], linear[1])) <= kTolerance * x * y &&
           std::abs(glm::dot(linear[0], linear[2])) <= kTolerance * x * z &&
           std::abs(glm::dot(linear[1], linear[2])) <= kTolerance * y * z;
}

double lobeSlopeOver(double n, double low, double high) {
    if (high <= 0.0) return 0.0;
    const double c = std::clamp(std::sqrt(std::max(0.0, (n - 1.0) / n)), std::max(low, 0.0), std::min(high, 1.0));
    return n * std::pow(c, n - 1.0) * std::sqrt(std::max(0.0, 1.0 - c * c));
}

double chordNormalAngle(double elevation, double depth) {
    const double s = std::clamp(elevation, 0.0, 1.0), twice = 2.0 * depth;
    // A ray too grazing to reach the depth d may still cross a tilted
    // triangle's plane anywhere along its path through the surface, up to
    // where it leaves: a normal turn of 2·asin s.
    if (s * s < twice) return 2.0 * std::asin(s);
    // The third-order terms: on a sphere the ray's point is u·s nearer the
    // centre, which widens the angle it subtends by 1/(1 − u·s), u·s ≤ 2d.
    const double margin = 1.0 / std::max(1.0 - twice, 0.5);
    return (s - std::sqrt(s * s - twice)) * margin;
}

double chordNormalAngleOnCircle(double elevation, double depth) {
    const double s = std::clamp(elevation, 0.0, 1.0), c = std::sqrt(1.0 - s * s);
    // On the unit circle through P (the plane of the ray and P's normal
    // holds the centre), the ray's point at a distance u past P is
    // |P − u·V|² = 1 − 2us + u² from the centre: it reaches the depth d at
    // u = s − √(s² − (2d − d²)), where it has turned atan(u·c / (1 − u·s))
    // around the centre from P. Its depth grows up to there (u ≤ s), so it
    // meets the plane, which lies no deeper, no later.
    const double reach = 2.0 * depth - depth * depth;
    if (s * s < reach) return 2.0 * std::asin(s);  // as chordNormalAngle: anywhere along the path
    // u in the form that keeps its digits where s² ≫ 2d.
    const double u = reach / (s + std::sqrt(s * s - reach));
    return std::atan2(u * c, 1.0 - u * s);
}

double lowestInteriorElevation(double grazingPixels) {
    const double R = std::max(grazingPixels, 1.0);
    return R > 1.0 ? std::sqrt(2.0 / R - 1.0 / (R * R)) : 1.0;
}

double chordNormalAngleOver(double low, double high, double depth, bool onCircle) {
    const double reach = onCircle ? 2.0 * depth - depth * depth : 2.0 * depth;
    const double atLow = onCircle ? chordNormalAngleOnCircle(low, depth) : chordNormalAngle(low, depth);
    return std::max(atLow, low * low < reach ? 2.0 * std::asin(std::min({high, std::sqrt(reach), 1.0})) : 0.0);
}

namespace {

// A cylinder whose cross-section is a circle (its radius axes orthogonal to
// each other and to its axis, of one length): its chord error is the
// cross-section's, seen at the ray's elevation within that plane.
bool circularCylinder(const Object& object) {
    if (!std::holds_alternative<Cylinder>(object.shape)) return false;
    const glm::dmat3 linear(object.worldFromObject);
    const double x = glm::length(linear[0]), y = glm::length(linear[1]), z = glm::length(linear[2]);
    constexpr double kTolerance = 1e-9;
    return std::abs(x - z) <= kTolerance * std::max(x, z) &&
           std::abs(glm::dot(linear[0], linear[1])) <= kTolerance * x * y &&
           std::abs(glm::dot(linear[0], linear[2])) <= kTolerance * x * z &&
           std::abs(glm::dot(linear[1], linear[2])) <= kTolerance * y * z;
}

// The least sin ψ over the directions from the eye to the object's bound,
// ψ the angle between a view ray and the cylinder's axis.
double leastAxisSine(const Object& object, const ViewTransform& transform, const BoundingSphere& bound) {
    const glm::dmat3 linear(object.worldFromObject);
    const glm::dvec3 axis = glm::normalize(linear * glm::dvec3(0.0, 1.0, 0.0));
    const glm::dvec3 toCentre = bound.center - transform.eye;
    const double distance = glm::length(toCentre);
    const glm::dvec3 view = transform.orthographic || distance <= 0.0 ? transform.viewDirection : toCentre / distance;
    const double psi = std::acos(std::min(1.0, std::abs(glm::dot(view, axis))));
    const double spread = transform.orthographic ? 0.0 : std::asin(std::min(1.0, bound.radius / std::max(distance, 1e-12)));
    return std::sin(std::max(0.0, psi - spread));
}

// The cylinder's tube: its radius in pixels across the axis, which the view
// does not foreshorten.
double tubePixels(const Object& object, const BoundingSphere& bound, double radiusPixels) {
    const auto& cylinder = std::get<Cylinder>(object.shape);
    const glm::dmat3 linear(object.worldFromObject);
    const double across = cylinder.radius * std::max(glm::length(linear[0]), glm::length(linear[2]));
    return std::max(radiusPixels * std::min(1.0, across / std::max(bound.radius, 1e-12)), 1.0);
}

}  // namespace

double grazingRadiusPixels(const Object& object, const ViewTransform& transform, const BoundingSphere& bound,
                           double radiusPixels) {
    const double R = std::max(radiusPixels, 1.0);
    if (!std::holds_alternative<Cylinder>(object.shape)) return R;
    const double tube = tubePixels(object, bound, radiusPixels);
    // A circular cylinder's side is straight along its axis and its
    // triangles are strips parallel to it, so the ray, the surface and the
    // triangles meet as their projections on the cross-section do: a circle
    // of r pixels (the view does not shorten it across the axis) and its
    // chords. A pixel at the angle ω around from the side's silhouette lies
    // r·(1 − cos ω) pixels inside it, and its ray's elevation within the
    // cross-section is sin ω, as on a sphere of r pixels: the chord's normal
    // turn is that sphere's, however grazing the view along the axis
    // (N·V = sin ψ·sin ω is smaller, which the bound's cap on the highlight
    // may take at sin ω). Only the path between P and P' is longer in space
    // than in the cross-section (chordPathUnit).
    if (circularCylinder(object)) return tube;
    // An elliptic or sheared cylinder, as a whole: seen at ψ from its axis
    // it has N·V = sin ψ·cos ω at the angle ω around it from the side's
    // silhouette, k = r·(1 − sin ω) pixels inside it: a pixel there is as
    // grazing as on a sphere of r / sin²ψ pixels.
    const double sine = leastAxisSine(object, transform, bound);
    return std::min(tube / std::max(sine * sine, 1e-12), 1e9);
}

bool chordOnCircle(const Object& object) {
    return circularCylinder(object) ||
           (std::holds_alternative<Sphere>(object.shape) && conformal(glm::dmat3(object.worldFromObject)));
}

double chordPathUnit(const Object& object, const ViewTransform& transform, const BoundingSphere& bound,
                     double worldScale) {
    // Where the transform keeps angles the depth's unit is the primitive's
    // smallest radius of curvature in the world; else its largest axis,
    // the form's unit radius stretched most.
    const double unit = conformal(glm::dmat3(object.worldFromObject)) ? curvatureRadii(object).depthUnit : worldScale;
    if (!circularCylinder(object)) return unit;
    // The ray's path from P to P' projects onto the cross-section at sin ψ of its length.
    return unit / std::max(leastAxisSine(object, transform, bound), 1e-9);
}

double widestLightEyeAngle(const glm::dvec3& toEye, double eyeDistance, const glm::dvec3& toLight,
                           double lightDistance, double lightRadius, double boundRadius) {
    if (glm::length(toEye) <= 0.0 || glm::length(toLight) <= 0.0) return kPi;
    const double atCentre = std::acos(std::clamp(glm::dot(glm::normalize(toEye), glm::normalize(toLight)), -1.0, 1.0));
    // From another point of the bound, L and V turn by at most the bound's
    // angular radius as the light and the eye see it (and L by the light's own).
    auto spread = [&](double distance, double extra) {
        if (distance <= 0.0) return 0.0;  // at infinity: the same everywhere
        return distance <= boundRadius + extra ? kPi : std::asin((boundRadius + extra) / distance);
    };
    return std::min(kPi, atCentre + spread(eyeDistance, 0.0) + spread(lightDistance, lightRadius));
}

double terminatorShiftPixels(const ObjectAtView& view, const Object& object, int level, const LightAtObject& light) {
    const ChordShape chord = chordShape(object.shape, level);
    const double across = curvatureRadii(object).acrossTerminator;
    // The pixel's ray meets the triangles at P', at most D = d·ρ under the
    // surface. On a sphere and a cylinder the normal it is shaded with is the
    // true normal at q, the point of the surface radially over P': within D
    // of P', so on screen within D of the pixel. The GL path's terminator is
    // the reference's moved by no more than that, plus what L turns between
    // P' and q (β = D/distance, moving the terminator by β radii). On a torus
    // the normal also strays from q's by the centre circle's sagitta over
    // the tube (chord.interpolation), mostly across the tube: ι tube radii,
    // taken twice over for what strays along it.
    const double depth = chordDepthWorld(object, level);
    const double turn = depth * light.lightRate + 2.0 * chord.interpolation;
    return (depth + turn * across) * view.pixelsPerUnit;
}

double chordDepthWorld(const Object& object, int level) {
    return chordShape(object.shape, level).depth * curvatureRadii(object).depthUnit;
}

double terminatorEdgePixels(const ObjectAtView& view) { return view.multisampled ? 0.25 : 0.5; }

namespace {

// The bound over the whole object at each elevation (the argument above).
ChordError wholeObjectChordError(const ObjectAtView& view, const ChordShape& chord) {
    const double lowest = lowestInteriorElevation(view.grazingPixels);  // N·V one pixel inside the rim
    const double n = std::max(view.shininess, 1.0);
    const double normalWeight = view.blinn ? 1.0 : 2.0;
    const double directionWeight = view.blinn ? 0.5 : 1.0;  // the half-vector turns at half L's and V's rate
    // Elevations from the most grazing interior pixel up to 1, geometrically.
    constexpr int kSteps = 24;
    const double ratio = std::pow(1.0 / lowest, 1.0 / kSteps);
    const double steepest = lobeSlopeOver(n, 0.0, 1.0);
    // Each interval of elevations bounds every pixel in it: one pixel has
    // one elevation, so the error is the largest over the intervals of what
    // every light's diffuse and highlight add there, not the sum of each
    // part's largest at elevations of its own.
    // The normal turn at an elevation: exact on a circle of curvature (a
    // sphere, a circular cylinder's cross-section), else to second order
    // with a margin; below the elevation whose ray just reaches the depth,
    // anywhere along the path.
    const double reach = view.chordOnCircle ? 2.0 * chord.depth - chord.depth * chord.depth : 2.0 * chord.depth;
    ChordError atStep[kSteps];
    for (const LightAtObject& light : view.lights) {
        const double psi = light.widestLightEye;
        double s = lowest;
        for (int i = 0; i < kSteps; ++i, s *= ratio) {
            const double sHigh = std::min(1.0, s * ratio);
            // φ falls with s where the ray reaches the depth d, and rises with
            // it (2·asin s) below that: the interval's largest either way.
            const double phi = chordNormalAngleOver(s, sHigh, chord.depth, view.chordOnCircle) + chord.interpolation;
            // P to P', world units: (φ + d) radii of curvature, across a
            // cylinder's axis and as much longer along it as the ray runs
            // (chordPathUnit), which no path through the object's bound can be.
            const double apart = std::min((phi + chord.depth) * view.chordPathUnit, 2.0 * view.boundRadius);
            // L turns between P and P'; V does not: P' lies on P's ray from the eye.
            const double turn = apart * light.lightRate;
            // The largest R·V (or N·H) a pixel at N·V ≤ sHigh can have, its
            // shading normal up to φ away and L and V up to `turn`.
            const double nv = std::min(1.0, sHigh + phi);
            const double fromEye = std::acos(nv);  // the least angle between N and V
            const double widest = std::min(psi + turn, kPi);
            const double cap = view.blinn ? std::cos(std::max(0.0, fromEye - widest / 2.0))
                                          : 2.0 * nv * std::cos(std::max(0.0, fromEye - widest)) - std::cos(widest);
            const double slope = lobeSlopeOver(n, 0.0, std::min(cap, 1.0));
            const double diffuse = light.diffuse * (phi + apart * (light.lightRate + light.attenuationRate));
            const double specular = light.specular * ((normalWeight * phi + directionWeight * turn) * slope +
                                                      apart * light.attenuationRate);
            // Once the ray reaches the depth d and the lobe's slope is at its
            // steepest, only φ falls: no higher s errs more, and this
            // interval's bound holds for every one above it.
            const bool last = s * s >= reach && (slope >= steepest || light.specular <= 0.0);
            for (int j = i; j < (last ? kSteps : i + 1); ++j) {
                atStep[j].diffuse += diffuse;
                atStep[j].specular += specular;
            }
            if (last) break;
        }
    }
    ChordError error;
    for (const ChordError& step : atStep) {
        if (step.diffuse + step.specular > error.diffuse + error.specular) error = step;
    }
    return error;
}

}  // namespace

ChordError chordError(const ObjectAtView& view, const Shape& shape, int level) {
    const ChordShape chord = chordShape(shape, level);
    const ChordError whole = wholeObjectChordError(view, chord);
    if (view.chordCells.empty()) return whole;
    // Both are bounds on every interior pixel: the smaller holds.
    const ChordError cellwise = cellwiseChordError(view, chord.depth, chord.interpolation);
    return cellwise.diffuse + cellwise.specular < whole.diffuse + whole.specular ? cellwise : whole;
}

}  // namespace phongd
