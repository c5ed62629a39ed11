#include "ChordError.h"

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
// P and P' are also apart by at most (φ + d) radii of curvature, where L, V
// and f_rad differ a little: the planar terms' rates times that distance.

namespace {

constexpr double kPi = glm::pi<double>();

// The steepest slope of (cos α)^n over the lobe's values c = cos α ≤ cap,
// per radian of α: n·c^(n−1)·√(1 − c²) rises up to c* = √((n − 1)/n).
double lobeSlopeUpTo(double n, double cap) {
    if (cap <= 0.0) return 0.0;
    if (n <= 1.0) return 1.0;
    const double c = std::min(cap, std::sqrt((n - 1.0) / n));
    return n * std::pow(c, n - 1.0) * std::sqrt(std::max(0.0, 1.0 - c * c));
}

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

}  // namespace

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

double grazingRadiusPixels(const Object& object, const ViewTransform& transform, const BoundingSphere& bound,
                           double radiusPixels) {
    const double R = std::max(radiusPixels, 1.0);
    const auto* cylinder = std::get_if<Cylinder>(&object.shape);
    if (!cylinder) return R;
    // A cylinder of r pixels seen at ψ from its axis has N·V = sin ψ·cos ω
    // at the angle ω around it from the side's silhouette, k = r·(1 − sin ω)
    // pixels inside it: a pixel there is as grazing as on a sphere of
    // r / sin²ψ pixels.
    const glm::dmat3 linear(object.worldFromObject);
    const double across = cylinder->radius * std::max(glm::length(linear[0]), glm::length(linear[2]));
    const double tube = std::max(radiusPixels * std::min(1.0, across / std::max(bound.radius, 1e-12)), 1.0);
    const glm::dvec3 axis = glm::normalize(linear * glm::dvec3(0.0, 1.0, 0.0));
    const glm::dvec3 toCentre = bound.center - transform.eye;
    const double distance = glm::length(toCentre);
    const glm::dvec3 view = transform.orthographic || distance <= 0.0 ? transform.viewDirection : toCentre / distance;
    const double psi = std::acos(std::min(1.0, std::abs(glm::dot(view, axis))));
    const double spread = transform.orthographic ? 0.0 : std::asin(std::min(1.0, bound.radius / std::max(distance, 1e-12)));
    const double sine = std::sin(std::max(0.0, psi - spread));
    return std::min(tube / std::max(sine * sine, 1e-12), 1e9);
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
    const glm::dmat3 linear(object.worldFromObject);
    const double scale = std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
    // The radius of curvature across the terminator (world units), and the
    // one the chord's depth is in units of.
    double across = 0.0, depthUnit = 0.0;
    std::visit(Overloaded{
                   [&](const Sphere& sphere) { across = depthUnit = sphere.radius * scale; },
                   [&](const Cylinder& cylinder) { across = depthUnit = cylinder.radius * scale; },
                   [&](const Torus& torus) {
                       const double r = torus.minorRadius, R = torus.majorRadius;
                       across = r * scale;
                       depthUnit = std::max(std::min(r, R - r), 1e-3 * r) * scale;
                   },
                   [&](const auto&) {},
               },
               object.shape);
    // The pixel's ray meets the triangles at P', at most D = d·ρ under the
    // surface. On a sphere and a cylinder the normal it is shaded with is the
    // true normal at q, the point of the surface radially over P': within D
    // of P', so on screen within D of the pixel. The GL path's terminator is
    // the reference's moved by no more than that, plus what L turns between
    // P' and q (β = D/distance, moving the terminator by β radii). On a torus
    // the normal also strays from q's by the centre circle's sagitta over
    // the tube (chord.interpolation), mostly across the tube: ι tube radii,
    // taken twice over for what strays along it.
    const double depth = chord.depth * depthUnit;
    const double turn = depth * light.lightRate + 2.0 * chord.interpolation;
    return (depth + turn * across) * view.pixelsPerUnit;
}

double terminatorEdgePixels(const ObjectAtView& view) { return view.multisampled ? 0.25 : 0.5; }

ChordError chordError(const ObjectAtView& view, const Shape& shape, int level) {
    const ChordShape chord = chordShape(shape, level);
    const double R = std::max(view.grazingPixels, 1.0);
    const double lowest = R > 1.0 ? std::sqrt(2.0 / R - 1.0 / (R * R)) : 1.0;  // N·V one pixel inside the rim
    const double n = std::max(view.shininess, 1.0);
    const double normalWeight = view.blinn ? 1.0 : 2.0;
    const double directionWeight = view.blinn ? 0.5 : 1.0;  // the half-vector turns at half L's and V's rate
    // Elevations from the most grazing interior pixel up to 1, geometrically.
    constexpr int kSteps = 24;
    const double ratio = std::pow(1.0 / lowest, 1.0 / kSteps);
    const double steepest = lobeSlopeUpTo(n, 1.0);
    // Each interval of elevations bounds every pixel in it: one pixel has
    // one elevation, so the error is the largest over the intervals of what
    // every light's diffuse and highlight add there, not the sum of each
    // part's largest at elevations of its own.
    ChordError atStep[kSteps];
    for (const LightAtObject& light : view.lights) {
        const double psi = light.widestLightEye;
        double s = lowest;
        for (int i = 0; i < kSteps; ++i, s *= ratio) {
            const double sHigh = std::min(1.0, s * ratio);
            // φ falls with s where the ray reaches the depth d, and rises with
            // it (2·asin s) below that: the interval's largest either way.
            const double twice = 2.0 * chord.depth;
            const double phi = std::max(chordNormalAngle(s, chord.depth),
                                        s * s < twice ? 2.0 * std::asin(std::min(sHigh, std::sqrt(twice))) : 0.0) +
                               chord.interpolation;
            const double apart = (phi + chord.depth) * view.worldScale;  // P to P', world units
            const double turn = apart * (light.lightRate + light.viewRate);  // of L and V between P and P'
            // The largest R·V (or N·H) a pixel at N·V ≤ sHigh can have, its
            // shading normal up to φ away and L and V up to `turn`.
            const double nv = std::min(1.0, sHigh + phi);
            const double fromEye = std::acos(nv);  // the least angle between N and V
            const double widest = std::min(psi + turn, kPi);
            const double cap = view.blinn ? std::cos(std::max(0.0, fromEye - widest / 2.0))
                                          : 2.0 * nv * std::cos(std::max(0.0, fromEye - widest)) - std::cos(widest);
            const double slope = lobeSlopeUpTo(n, std::min(cap, 1.0));
            const double diffuse = light.diffuse * (phi + apart * (light.lightRate + light.attenuationRate));
            const double specular = light.specular * ((normalWeight * phi + directionWeight * turn) * slope +
                                                      apart * light.attenuationRate);
            // Once the ray reaches the depth d and the lobe's slope is at its
            // steepest, only φ falls: no higher s errs more, and this
            // interval's bound holds for every one above it.
            const bool last = s * s >= twice && (slope >= steepest || light.specular <= 0.0);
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

}  // namespace phongd
