#include "ErrorModel.h"

#include "ObjectMaterials.h"

#include "AreaLightSampling.h"
#include "ChordError.h"
#include "FlatFaces.h"
#include "HighlightPeak.h"
#include "MeshFacts.h"
#include "PlanarLobe.h"
#include "Overloaded.h"
#include "ViewTransform.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace phongd {

namespace {

constexpr double kPi = glm::pi<double>();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The calibrated constants, one per term of the model: each is the largest
// measured/modelled ratio of its term over the calibration sweep
// (bench/budget_calibration.py --fit), times a margin of 1.25, so the model
// stays an upper bound on every case of the sweep. Each term is a diffuse and
// a specular part (ErrorTerms), since the two err in different places: the
// diffuse term at grazing views and at the terminator, the specular term at
// the highlight's flanks.
struct TermConstants {
    double diffuse;
    double specular;
};
struct Calibration {
    // (Every method on a curved surface errs by its chord: ChordError.h,
    // derived from the geometry, with no constant to fit.)
    // Gouraud: intensity interpolated linearly across a triangle misses its
    // curvature (θ²); and where max(N·L, 0) has its kink, the terminator, its slope (θ).
    TermConstants gouraud{0.3656, 0.2365};  // diffuse: the terminator's kink; specular: the curvature
    // Flat: one value per triangle misses the first derivative across it.
    TermConstants flatSlope{0.8854, 0.8977};
    // The same on planar faces, from the variation of L, V, f_rad and the
    // spot falloff across a cell of h world units. Derived, not fitted: a
    // cell is two right triangles of legs h, the smallest circle holding one
    // has radius R = h/√2, and linear interpolation over a triangle errs by at
    // most R²/2 times the largest second derivative along the face (the
    // curvature the rates bound), h²/4. Flat shading lights the centroid,
    // √5·h/3 from the farthest corner: at most that times the largest slope.
    // (A mesh triangle of longest edge h is held by a circle of radius at most
    // h/√3, its centroid within h/√3 of every corner: the same bounds hold.)
    // The fitted 0.093 and 0.072 of h² broke on random floors drawn per
    // vertex at 2 … 7 cells (bench/auto_promise.sh, seed 999172149: 17 of its 30).
    TermConstants gouraudPlanar{0.25, 0.25};
    TermConstants flatPlanar{0.7454, 0.7454};
    // Per-fragment shading of a planar face: only float rounding remains.
    // Per-vertex shading rounds as much on top of what it misses (a floor
    // whose highlight the face cannot mirror is otherwise predicted at
    // 1e-7/255 and measured at the 1e-5/255 of float rounding).
    double phongPlanar = 0.05 / 255.0;
    // Area lights: M Hammersley points against the light's integral, a
    // diffuse and a specular part, each c · size · a^p / M^q with a the
    // light's angular size at the object (bench/area_light_fit.py, on
    // bench/AreaLightSweep.cpp's sweep of 1500 random scenes from seed
    // 300000: near and far, small and large, rect and disk, 4 … 256 points,
    // the points' own error measured against the densest pattern, so that
    // Phong's error at level 128 no longer hides the small ones of many
    // points). The specular size is the highlight's height where it can be
    // reached on the object (HighlightPeak.h), fitted as such.
    struct AreaTerm {
        double constant, angleExponent, samplesExponent;
    };
    AreaTerm areaDiffuse{0.3402, 0.62, 0.79};
    AreaTerm areaSpecular{0.6018, 0.38, 0.79};
    // The highlight's step where the light crosses a point's horizon: a
    // discontinuity along a line, which crosses about √M of the M cells
    // that each hold one point (the pattern is a net), each off by up to the
    // step: c · step / √M at the most, whatever the light's size. Only the
    // constant is fitted; the exponent is that worst case's.
    AreaTerm areaHorizon{0.2431, 0.0, 0.5};
};
constexpr Calibration kCalibration;


double maxChannel(const Color& c) { return std::max({c.r, c.g, c.b}); }

// f_rad = 1 / max(1, D(d)): its denominator D = c + l·d + q·d² and D's slope.
double attenuationDenominator(const Attenuation& a, double d) { return a.constant + a.linear * d + a.quadratic * d * d; }
double attenuationSlope(const Attenuation& a, double d) { return a.linear + 2.0 * a.quadratic * d; }

double attenuationAt(const Attenuation& a, double d) {
    const double denominator = attenuationDenominator(a, d);
    return denominator > 0.0 ? std::min(1.0, 1.0 / denominator) : 1.0;
}

// Where f_rad is clamped at 1 at the distance d, the farther distance d* at
// which D reaches 1 and f_rad starts to fall (d itself where it is not
// clamped there; infinity where it never falls: D ≤ 1 everywhere).
double clampReleased(const Attenuation& a, double d) {
    const double denominator = attenuationDenominator(a, d);
    if (denominator > 1.0) return d;
    if (a.quadratic > 0.0) {
        const double l = a.linear, q = a.quadratic;
        return std::max(d, (std::sqrt(l * l + 4.0 * q * (1.0 - a.constant)) - l) / (2.0 * q));
    }
    if (a.linear > 0.0) return std::max(d, (1.0 - a.constant) / a.linear);
    return std::numeric_limits<double>::infinity();
}

// The largest relative rate |f'|/f = D'/D of f_rad at any distance from d on
// (every point of the object is at least d from the light): 0 where f_rad is
// 1 throughout; from where the clamp releases (clampReleased) where it is
// clamped at d, since beyond it f_rad falls though at d it is flat. D'/D is
// not always largest at the nearest distance: with a constant term it rises
// to a peak at d_s = (√(4qc − l²) − l) / 2q before it falls.
double attenuationRate(const Attenuation& a, double d) {
    const double from = clampReleased(a, d);
    if (!std::isfinite(from)) return 0.0;
    auto rate = [&](double x) { return attenuationSlope(a, x) / std::max(attenuationDenominator(a, x), 1.0); };
    double largest = rate(from);
    const double l = a.linear, q = a.quadratic, c = a.constant;
    if (q > 0.0 && 4.0 * q * c > l * l) {
        const double peak = (std::sqrt(4.0 * q * c - l * l) - l) / (2.0 * q);
        if (peak > from) largest = std::max(largest, rate(peak));
    }
    return largest;
}

// Where f_rad is clamped at the nearest distance and released farther on, its
// slope jumps there from 0 to D'(d*) (f_rad = 1 at the release): a kink
// across the object that linear interpolation misses to first order, as it
// misses the output's clamp. 0 where f_rad is not clamped at d or never falls.
double attenuationKink(const Attenuation& a, double d) {
    const double released = clampReleased(a, d);
    if (released == d || !std::isfinite(released)) return 0.0;
    return attenuationSlope(a, released);
}

double largestScale(const Object& object) {
    const glm::dmat3 linear(object.worldFromObject * shapeFromUnit(object.shape));
    return std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
}

// The nearest any point of the object may come to p: the plane's own
// distance for a plane (its bound is loose along it), else its bound's.
double nearestDistance(const Object& object, const BoundingSphere& bound, const glm::dvec3& p) {
    if (auto plane = std::get_if<Plane>(&object.shape)) {
        const glm::dmat3 normalFromObject = glm::transpose(glm::inverse(glm::dmat3(object.worldFromObject)));
        const glm::dvec3 n = glm::normalize(normalFromObject * plane->normal);
        const glm::dvec3 c(object.worldFromObject * glm::dvec4(plane->center, 1.0));
        return std::max(std::abs(glm::dot(p - c, n)), 1e-3 * bound.radius);
    }
    return std::max(glm::length(p - bound.center) - bound.radius, 1e-3 * bound.radius);
}

// The highlight's lobe on an object of flat faces lit by a point, spot or
// directional light (PlanarLobe.h), at every part's own shininess: with the
// highlight far from the mirror line a broad lobe is the higher, so the
// envelope's largest n would not bound it. None where some part's bounds
// are not known, or the object has no flat faces.
std::optional<LobeOnFace> lobeOnFaces(const Scene& scene, const Light& light, const Object& object, const ViewTransform& view) {
    const std::optional<double> delta = leastHighlightDeflection(light, object, view, scene.render.twoSided);
    if (!delta) return std::nullopt;
    LobeOnFace largest{0.0, 0.0, 0.0};
    for (const Material* material : surfaceMaterials(object)) {
        const std::optional<LobeOnFace> lobe = lobeOnFace(material->shininess, *delta);
        if (!lobe) return std::nullopt;
        largest.height = std::max(largest.height, lobe->height);
        largest.slope = std::max(largest.slope, lobe->slope);
        largest.curvature = std::max(largest.curvature, lobe->curvature);
    }
    return largest;
}

}  // namespace

ObjectAtView describeObject(const Scene& scene, const Object& object, int maxLevel) {
    return describeObject(scene, object, makeViewTransform(scene.camera, scene.image.width, scene.image.height),
                          worldBoundingSphere(object), maxLevel);
}

ObjectAtView describeObject(const Scene& scene, const Object& object, const ViewTransform& transform,
                            const BoundingSphere& bound, int maxLevel) {
    ObjectAtView view;
    view.form = shapeForm(object.shape);
    if (const auto* mesh = std::get_if<TriangleMesh>(&object.shape)) {
        // Its own normals and edges, measured once per mesh and kept (MeshFacts.h).
        const MeshFacts facts = worldMeshFacts(MeshFactsCache::shared().facts(*mesh), *mesh, object.worldFromObject);
        view.meshNormalTurn = facts.normalTurn;
        view.meshEdge = facts.longestEdge;
    }
    view.visible = transform.mayBeVisible(bound.center, bound.radius);
    view.worldScale = largestScale(object);
    // Every part's terms at once, each at its largest (ObjectMaterials.h).
    const Material m = envelopeMaterial(object);
    view.shininess = m.shininess;
    view.ambient = m.ka * maxChannel(scene.ambient) * maxChannel(m.color);
    view.background = maxChannel(scene.image.background);
    view.blinn = scene.render.specular == SpecularModel::Blinn;
    view.orthographic = scene.camera.projection == Projection::Orthographic;
    view.multisampled = scene.image.samples > 1;
    view.silhouetteLevel = autoTessellationLevel(object, scene.camera, scene.image.height, maxLevel);

    // Pixels per world unit at the nearest point, as autoTessellationLevel.
    const double imageHeight = scene.image.height;
    double viewDistance;
    if (view.orthographic) {
        view.pixelsPerUnit = imageHeight / scene.camera.height;
        viewDistance = glm::length(bound.center - transform.eye);
    } else {
        const double depth = std::max(glm::dot(bound.center - transform.eye, transform.viewDirection) - bound.radius,
                                      scene.camera.nearPlane);
        view.pixelsPerUnit = imageHeight / (2.0 * depth * std::tan(glm::radians(scene.camera.fovY) / 2.0));
        viewDistance = std::max(glm::length(bound.center - transform.eye) - bound.radius, scene.camera.nearPlane);
    }
    view.radiusPixels = std::min(bound.radius * view.pixelsPerUnit, 4.0 * imageHeight);
    view.grazingPixels = grazingRadiusPixels(object, transform, bound, view.radiusPixels);
    view.chordPathUnit = chordPathUnit(object, transform, bound, view.worldScale);
    view.chordOnCircle = chordOnCircle(object);
    view.boundRadius = bound.radius;
    const double imagePixels = double(scene.image.width) * scene.image.height;
    view.coveredPixels = std::min(kPi * view.radiusPixels * view.radiusPixels, imagePixels);

    const double diffuseReflectance = m.kd * maxChannel(m.color);
    const double specularReflectance = m.ks * maxChannel(m.specularColor);
    auto atDistance = [&](const Color& intensity, const Attenuation& attenuation, double d) {
        LightAtObject light;
        const double f = attenuationAt(attenuation, d);
        light.diffuse = diffuseReflectance * maxChannel(intensity) * f;
        light.specular = specularReflectance * maxChannel(intensity) * f;
        light.lightRate = 1.0 / d;
        light.viewRate = view.orthographic ? 0.0 : 1.0 / viewDistance;
        light.attenuationRate = attenuationRate(attenuation, d);
        light.attenuationKink = attenuationKink(attenuation, d);
        return light;
    };
    for (const Light& light : scene.lights) {
        const std::size_t before = view.lights.size();
        std::visit(
            Overloaded{
                [&](const PointLight& point) {
                    view.lights.push_back(atDistance(point.intensity, point.attenuation,
                                                     nearestDistance(object, bound, point.position)));
                },
                [&](const DirectionalLight& directional) {
                    LightAtObject at;
                    at.diffuse = diffuseReflectance * maxChannel(directional.intensity);
                    at.specular = specularReflectance * maxChannel(directional.intensity);
                    at.viewRate = view.orthographic ? 0.0 : 1.0 / viewDistance;  // L is the same everywhere
                    view.lights.push_back(at);
                },
                [&](const SpotLight& spot) {
                    const double d = nearestDistance(object, bound, spot.position);
                    LightAtObject at = atDistance(spot.intensity, spot.attenuation, d);
                    // Where the cone lies against the object's bound, seen from the light.
                    const glm::dvec3 toObject = bound.center - spot.position;
                    const double centreDistance = glm::length(toObject);
                    const double axisAngle =
                        centreDistance > 0.0 ? std::acos(std::clamp(glm::dot(toObject / centreDistance, glm::normalize(spot.direction)), -1.0, 1.0)) : 0.0;
                    const double halfWidth = centreDistance > bound.radius ? std::asin(bound.radius / centreDistance) : kPi;
                    const double cutoff = glm::radians(spot.cutoff);
                    if (axisAngle - halfWidth > cutoff) return;  // wholly outside the cone: it adds nothing
                    if (std::abs(axisAngle - cutoff) < halfWidth) {
                        at.spotEdgeJump = (at.diffuse + at.specular) * std::pow(std::cos(cutoff), spot.exponent);
                    }
                    at.spotExponent = spot.exponent;
                    view.lights.push_back(at);
                },
                [&](const AreaLight& area) {
                    LightAtObject at = atDistance(area.intensity, area.attenuation, nearestDistance(object, bound, area.center));
                    const double side = glm::dot(bound.center - area.center, areaLightNormal(area));
                    if (std::abs(side) < bound.radius) at.emitterKink = at.diffuse;
                    view.lights.push_back(at);
                }},
            light);
        if (view.lights.size() > before) {
            LightAtObject& at = view.lights.back();
            at.light = static_cast<int>(&light - scene.lights.data());
            const glm::dvec3 toEye = view.orthographic ? -transform.viewDirection : transform.eye - bound.center;
            const glm::dvec3 toLight = std::visit(
                Overloaded{[&](const DirectionalLight& d) { return -d.direction; },
                           [&](const PointLight& p) { return p.position - bound.center; },
                           [&](const SpotLight& s) { return s.position - bound.center; },
                           [&](const AreaLight& a) { return a.center - bound.center; }},
                light);
            if (glm::length(toEye) > 0.0 && glm::length(toLight) > 0.0) {
                at.behind = std::max(0.0, -glm::dot(glm::normalize(toEye), glm::normalize(toLight)));
            }
            const double lightRadius = std::visit(
                Overloaded{[](const AreaLight& a) {
                               return a.shape == AreaLight::Shape::Rect
                                          ? 0.5 * std::max(glm::length(a.u + a.v), glm::length(a.u - a.v))
                                          : a.radius;
                           },
                           [](const auto&) { return 0.0; }},
                light);
            at.widestLightEye = widestLightEyeAngle(toEye, view.orthographic ? 0.0 : glm::length(toEye), toLight,
                                       std::holds_alternative<DirectionalLight>(light) ? 0.0 : glm::length(toLight),
                                       lightRadius, bound.radius);
            if (!std::holds_alternative<AreaLight>(light)) {
                // At N·L = 0, R = −L, so R·V = −L·V, the light's "behind"; N·H
                // is at most sin of half the angle between L and V. Both at
                // their largest over the object, where the terminator may lie
                // (a broad lobe lit from the side: tests/AutoPromiseGLTest's seed 179506850).
                const double behindMost = std::max(0.0, -std::cos(at.widestLightEye));
                const double atTerminator = view.blinn ? std::sin(at.widestLightEye / 2.0) : behindMost;
                at.terminatorStep = at.specular * std::pow(atTerminator, std::max(view.shininess, 1.0));
                if (!view.blinn && view.form != ObjectAtView::Form::Curved) at.faceLobe = lobeOnFaces(scene, light, object, transform);
            }
        }
    }
    view.chordCells = chordCells(scene, object, transform, bound, view);
    return view;
}

namespace {

// The derivatives of the lit intensity the terms scale, summed over the
// lights (index 0 diffuse, 1 specular): per radian of normal turn, and per
// world unit across a face (how L, V, f_rad and the spot falloff change).
struct IntensityRates {
    double slopeAngle[2] = {}, curvatureAngle[2] = {}, slopeWorld[2] = {}, curvatureWorld[2] = {};
    double edgeJump = 0.0, brightest = 0.0;
    // The lobe max(R·V, 0)^n at n = 1 has a kink where R·V = 0, a jump of
    // its slope that linear interpolation misses to first order, as at the
    // terminator: per radian of normal turn and per world unit across a face.
    double lobeKinkAngle = 0.0, lobeKinkWorld = 0.0;
};

// Per vertex, across a cell of h world units: where a light is nearer than
// the cell is wide (h · 1/d over kNearLightCell), L swings across the cell by
// tens of degrees and f_rad by a large factor, the Taylor terms above no
// longer bound what interpolation misses, and the bound is the light's whole
// contribution there.
constexpr double kNearLightCell = 0.25;
double nearLightBound(const ObjectAtView& view, double cell) {
    double bound = 0.0;
    for (const LightAtObject& light : view.lights) {
        if (cell * std::max(light.lightRate, light.attenuationRate) > kNearLightCell) bound += light.diffuse + light.specular;
    }
    return bound;
}

// The steepest slope of the lobe, max over α of |d/dα cos^n α|: at
// cos²α = (n−1)/n it is n·cos^(n−1)α·sin α (1 for n = 1), about 0.61 √n
// for large n, which falls short by up to 1.6× for the small n of a broad lobe.
double lobeSlope(double n) {
    if (n <= 1.0) return 1.0;
    const double c = std::sqrt((n - 1.0) / n), sine = std::sqrt(1.0 / n);
    return n * std::pow(c, n - 1.0) * sine;
}

IntensityRates intensityRates(const ObjectAtView& view) {
    IntensityRates r;
    const double n = std::max(view.shininess, 1.0);
    const double slope = lobeSlope(n);
    // The highlight turns twice as fast as the normal for Phong's R·V, as fast
    // for Blinn's N·H; the half-vector turns at half L's and V's rate.
    const double normalWeight = view.blinn ? 1.0 : 2.0;
    const double directionWeight = view.blinn ? 0.5 : 1.0;
    for (const LightAtObject& light : view.lights) {
        const double lit = light.diffuse + light.specular;
        r.brightest += lit;
        r.slopeAngle[0] += light.diffuse;
        r.slopeAngle[1] += slope * normalWeight * light.specular;
        r.curvatureAngle[0] += light.diffuse;
        r.curvatureAngle[1] += n * normalWeight * normalWeight * light.specular;
        // Across a planar face N·L follows L alone, the highlight L and V, the
        // spot's falloff the direction from the light (counted with diffuse).
        const double highlightRate = directionWeight * (light.lightRate + light.viewRate);
        r.slopeWorld[0] += light.diffuse * (light.lightRate + light.attenuationRate) +
                           lit * (light.spotExponent > 0.0 ? lobeSlope(light.spotExponent) : 0.0) * light.lightRate;
        // On flat faces whose R·V is bounded (PlanarLobe.h): the lobe's own
        // slope and curvature over the values it can take there, in place
        // of its steepest anywhere and its curvature at the peak.
        const std::optional<LobeOnFace>& onFace = light.faceLobe;
        r.slopeWorld[1] += (onFace ? onFace->slope : slope) * highlightRate * light.specular;
        r.curvatureWorld[0] += light.diffuse * (2.0 * light.lightRate * light.lightRate +
                                                2.0 * light.attenuationRate * light.attenuationRate) +
                               lit * light.spotExponent * light.lightRate * light.lightRate;
        r.curvatureWorld[1] += (onFace ? onFace->curvature : n) * highlightRate * highlightRate * light.specular;
        r.edgeJump += light.spotEdgeJump;
        if (view.shininess == 1.0) {
            r.lobeKinkAngle += normalWeight * light.specular;
            // Where R·V stays below 0 on the face there is no highlight, nor its kink.
            if (!onFace || onFace->height > 0.0) r.lobeKinkWorld += highlightRate * light.specular;
        } else if (view.shininess > 0.0 && view.shininess < 1.0) {
            // Below 1 the lobe's slope at R·V = 0 is unbounded: per-vertex
            // shading may miss its whole height there, as a cone's edge.
            r.edgeJump += light.specular;
        }
    }
    return r;
}

// Where an area light's plane cuts a flat face, the emitter's cosine turns
// to 0 along a line with a kink: linear interpolation across it misses its
// slope, the diffuse times how fast L turns, to first order as flat shading
// does (tests/AutoPromiseGLTest's seed 134: a floor beside a small tilted rect).
double emitterKinkSlope(const ObjectAtView& view) {
    double slope = 0.0;
    for (const LightAtObject& light : view.lights) slope += light.emitterKink * light.lightRate;
    return slope;
}

// Where f_rad's clamp releases on the object, its slope jumps
// (attenuationKink): what it lights there, times the jump.
double attenuationKinkSlope(const ObjectAtView& view) {
    double slope = 0.0;
    for (const LightAtObject& light : view.lights) slope += (light.diffuse + light.specular) * light.attenuationKink;
    return slope;
}

// Where the lit intensity may pass 1, the output's clamp min(1, I) has its
// kink on the face, which linear interpolation misses to first order
// (tests/AutoPromiseGLTest's seed 44: a floor saturated under a disk light
// and a directional one).
double clampKinkSlope(const ObjectAtView& view, const IntensityRates& rates) {
    return view.ambient + rates.brightest > 1.0 ? rates.slopeWorld[0] : 0.0;
}

// A mesh is its own surface: the reference intersects the same triangles and
// interpolates the same normals, so there is no chord, and per-fragment
// shading leaves float rounding alone. Per-vertex shading misses what changes
// within a triangle: the normal's turn (a curved surface's terms at θ) and L,
// V, f_rad and the spot's falloff across its world size (a planar face's
// terms at its longest edge). Those grow with the lobe's and the falloff's
// exponents, so a spot's disc or a highlight narrower than a triangle is
// predicted far over any budget: no separate "lost" term is needed
// (MeshTermsGLTest has a scene of each).
ErrorTerms meshTerms(const ObjectAtView& view, ShadingMethod method, bool calibrated) {
    ErrorTerms terms;
    auto k = [calibrated](double constant) { return calibrated ? constant : 1.0; };
    const Calibration& c = kCalibration;
    if (method == ShadingMethod::Phong) {
        terms.fixed = c.phongPlanar;
        return terms;
    }
    const IntensityRates r = intensityRates(view);
    const double theta = view.meshNormalTurn, h = view.meshEdge;
    if (method == ShadingMethod::Gouraud) {
        terms.methodDiffuse = k(c.gouraud.diffuse) * theta * r.slopeAngle[0] +
                              k(c.gouraudPlanar.diffuse) * h * h * r.curvatureWorld[0] +
                              k(c.flatPlanar.diffuse) * h * (emitterKinkSlope(view) + clampKinkSlope(view, r) + attenuationKinkSlope(view));
        terms.methodSpecular = k(c.gouraud.specular) * theta * theta * r.curvatureAngle[1] +
                               k(c.gouraudPlanar.specular) * h * h * r.curvatureWorld[1] +
                               k(c.gouraud.diffuse) * theta * r.lobeKinkAngle + k(c.flatPlanar.specular) * h * r.lobeKinkWorld;
    } else {
        terms.methodDiffuse = k(c.flatSlope.diffuse) * theta * r.slopeAngle[0] + k(c.flatPlanar.diffuse) * h * r.slopeWorld[0];
        terms.methodSpecular =
            k(c.flatSlope.specular) * theta * r.slopeAngle[1] + k(c.flatPlanar.specular) * h * r.slopeWorld[1];
    }
    // The cone's edge crosses triangles wherever it crosses the mesh.
    terms.fixed = r.edgeJump + nearLightBound(view, h) + c.phongPlanar;
    return terms;
}

}  // namespace

ErrorTerms errorTerms(const ObjectAtView& view, const Object& object, ShadingMethod method, int level,
                      bool calibrated) {
    ErrorTerms terms;
    if (!view.visible) return terms;
    // Uncalibrated: every constant 1, so that the sweep can fit them.
    auto k = [calibrated](double constant) { return calibrated ? constant : 1.0; };
    const Calibration& c = kCalibration;
    if (view.form == ObjectAtView::Form::Mesh) return meshTerms(view, method, calibrated);
    const IntensityRates rates = intensityRates(view);
    const auto& [slopeAngle, curvatureAngle, slopeWorld, curvatureWorld, edgeJump, brightest, lobeKinkAngle, lobeKinkWorld] = rates;

    if (view.form == ObjectAtView::Form::Planar) {
        const double cell = cellSize(object.shape, view.worldScale, level);
        switch (method) {
        case ShadingMethod::Phong: terms.fixed = c.phongPlanar; break;
        case ShadingMethod::Gouraud:
            terms.methodDiffuse = k(c.gouraudPlanar.diffuse) * cell * cell * curvatureWorld[0] +
                                  k(c.flatPlanar.diffuse) * cell * (emitterKinkSlope(view) + clampKinkSlope(view, rates) + attenuationKinkSlope(view));
            terms.methodSpecular = k(c.gouraudPlanar.specular) * cell * cell * curvatureWorld[1] +
                                   k(c.flatPlanar.specular) * cell * lobeKinkWorld;
            terms.fixed = edgeJump + nearLightBound(view, cell) + c.phongPlanar;
            break;
        default:
            terms.methodDiffuse = k(c.flatPlanar.diffuse) * cell * slopeWorld[0];
            terms.methodSpecular = k(c.flatPlanar.specular) * cell * slopeWorld[1];
            terms.fixed = edgeJump + nearLightBound(view, cell) + c.phongPlanar;
            break;
        }
        return terms;
    }

    // Where the surface cuts through another object and the curve they meet
    // on can stray past the pixel left out beside it, the pixels between the
    // two curves show the other object: their whole contrast.
    double crossingStep = 0.0;
    for (const SurfaceCrossing& crossing : view.crossings) {
        if (crossingStrays(view, object, crossing, level)) crossingStep = std::max(crossingStep, crossing.contrast);
    }
    // Below the silhouette's level whole pixels change between object and
    // background: as wrong as the brighter of the two.
    if (view.form == ObjectAtView::Form::Curved && level < view.silhouetteLevel) {
        terms.fixed = std::max(brightest + view.ambient, view.background) + crossingStep;
        return terms;
    }
    const double theta = normalTurn(object.shape, level);
    // The chord's error is derived, not fitted (ChordError.cpp): it holds
    // calibrated or not.
    const ChordError chord = chordError(view, object.shape, level);
    terms.chordDiffuse = chord.diffuse;
    terms.chordSpecular = chord.specular;
    // Per-vertex shading draws the cone's edge in its triangles' shape. Per
    // fragment, the chord moves it by what it moves the silhouette, under half
    // a pixel at these levels: onto the pixels next to the edge, which the
    // comparison leaves out (ReferenceFrame::lightEdgeMask).
    terms.fixed = (theta > 0.0 && method != ShadingMethod::Phong ? edgeJump : 0.0) + crossingStep;
    // The highlight's step at the terminator: a pixel beside it flips between
    // the highlight and nothing (a low shininess lit from behind: seeds 50,
    // 212). Per vertex the step is spread over the triangles across the
    // terminator. Per fragment the chord moves the terminator; once it moves
    // it by under terminatorEdgePixels, it flips only pixels the
    // comparison leaves out beside the light's discontinuity
    // (ReferenceFrame::lightEdgeMask), as at a cone's edge.
    for (const LightAtObject& light : view.lights) {
        if (method != ShadingMethod::Phong || terminatorShiftPixels(view, object, level, light) > terminatorEdgePixels(view)) {
            terms.fixed += light.terminatorStep;
        }
    }
    switch (method) {
    case ShadingMethod::Phong: break;
    case ShadingMethod::Gouraud:
        terms.methodDiffuse = k(c.gouraud.diffuse) * theta * slopeAngle[0];
        terms.methodSpecular = k(c.gouraud.specular) * theta * theta * curvatureAngle[1] +
                               k(c.gouraud.diffuse) * theta * lobeKinkAngle;
        break;
    default:
        terms.methodDiffuse = k(c.flatSlope.diffuse) * theta * slopeAngle[0];
        terms.methodSpecular = k(c.flatSlope.specular) * theta * slopeAngle[1];
        break;
    }
    return terms;
}

double brightestShading(const ObjectAtView& view) {
    double brightest = view.ambient;
    for (const LightAtObject& light : view.lights) brightest += light.diffuse + light.specular;
    return brightest;
}

bool crossingStrays(const ObjectAtView& view, const Object& object, const SurfaceCrossing& crossing, int level) {
    // The interior leaves out the pixels one of whose 8 neighbours shows the
    // other object in the reference: as at the terminator, half a pixel of
    // stray (a quarter multisampled) keeps every pixel the two disagree on
    // among them, the other half left to the curve's own bend on screen.
    const double allowed = terminatorEdgePixels(view);
    // Where the surfaces may meet tangentially no level keeps the curve.
    if (!std::isfinite(crossing.pixelsPerDepth)) return true;
    const double own = chordDepthWorld(object, level) * crossing.pixelsPerDepth;
    // Where the other side's level is the planner's, each is held to half:
    // planned apart, the two stay within it together.
    const double other = crossing.otherShares ? allowed / 2.0 : crossing.otherDepth * crossing.pixelsPerDepth;
    return own + other > allowed;
}

HighlightResolution highlightResolution(const ObjectAtView& view, const Object& object, int level) {
    HighlightResolution resolution;
    if (!view.visible) return resolution;
    // Below one 8-bit step a lost highlight is not seen.
    constexpr double kVisibleHighlight = 1.0 / 255.0;
    // (cos α)^n falls to half its peak at α = acos(2^(-1/n)), about √(2 ln 2 / n).
    const double halfAngle = std::acos(std::pow(0.5, 1.0 / std::max(view.shininess, 1.0)));
    // As in errorTerms: R·V turns twice as fast as the normal, N·H as fast; on
    // a planar face the lobe's axis turns with L and V.
    const double normalWeight = view.blinn ? 1.0 : 2.0;
    const double directionWeight = view.blinn ? 0.5 : 1.0;
    const bool planar = view.form == ObjectAtView::Form::Planar;
    for (const LightAtObject& light : view.lights) {
        if (light.specular < kVisibleHighlight) continue;
        const double rate = planar ? directionWeight * (light.lightRate + light.viewRate) : normalWeight;
        if (rate <= 0.0) continue;  // a directional light seen orthographically: the same everywhere on the face
        const double width = 2.0 * halfAngle / rate;
        if (resolution.highlightWidth == 0.0 || width < resolution.highlightWidth) resolution.highlightWidth = width;
    }
    if (planar) resolution.triangleSpan = cellSize(object.shape, view.worldScale, level);
    else if (view.form == ObjectAtView::Form::Mesh) resolution.triangleSpan = view.meshNormalTurn;
    else resolution.triangleSpan = normalTurn(object.shape, level);
    return resolution;
}

double predictObjectError(const ObjectAtView& view, const Object& object, ShadingMethod method, int level) {
    return errorTerms(view, object, method, level).total();
}

namespace {

// Whether some point of the object can have the light straddle its horizon
// (N·L = 0 somewhere on the light), where the highlight is dropped: a step in
// the integrand wherever the lobe is. On a flat face N·L at any of its points
// is the light point's signed distance from the face's plane, so the light
// wholly on one side of every face's plane (a plane's, a box's, a flat
// mesh's: FlatFaces.h) keeps N·L's sign over the whole light; a curved
// surface turns its normal through the light's directions somewhere, so it
// is taken to straddle. Where none straddles, the least gap between the
// light and a face's plane: no point of the object is nearer the light than that.
std::optional<double> lightClearOfFacePlanes(const Object& object, const AreaLight& light) {
    const std::vector<FlatFace> faces = flatFaces(object);
    if (faces.empty()) return std::nullopt;
    double clearance = std::numeric_limits<double>::infinity();
    for (const FlatFace& face : faces) {
        const glm::dvec3& n = face.normal;
        // How far the light reaches along n either side of its centre.
        const double reach = light.shape == AreaLight::Shape::Rect
                                 ? 0.5 * (std::abs(glm::dot(n, light.u)) + std::abs(glm::dot(n, light.v)))
                                 : light.radius * std::sqrt(std::max(0.0, 1.0 - std::pow(glm::dot(n, glm::normalize(light.normal)), 2.0)));
        const double gap = std::abs(glm::dot(n, light.center - face.corners[0])) - reach;
        if (gap <= reach * 1e-9 + 1e-9) return std::nullopt;
        clearance = std::min(clearance, gap);
    }
    return clearance;
}

// The most the diffuse integrand kd·Od·Il·f_rad·max(N·L, 0)·max(cos θ_e, 0)
// can change across the light as one point of the object sees it, in units
// of the diffuse part's size (its height at d, the object's distance from
// the light's centre). Each cosine is of L's angle to a direction fixed at
// that point (its normal; the emitter's), and a clamp at 0 changes nothing
// faster: each changes by at most the angle L turns across the light,
// 2·atan(diagonal / 2r) at the nearest distance r any light point has from
// the object, whether the light crosses the point's horizon or not. f_rad falls with distance at the relative rate
// (a1 + 2·a2·s)/(a0 + a1·s + a2·s²), every coefficient ≥ 0: over the
// distances s = r … r + diagonal the light's points span, at most the
// numerator at the far end over the denominator at the near one, and at
// most 2/s (the numerator is at most twice a1·s + a2·s², over s); so f_rad
// changes by at most its value times the lesser of that rate times the
// diagonal and 2·ln(1 + diagonal / r). A product of such factors changes by
// at most the sum, times the largest f_rad, f_rad(r).
double diffuseChangeAcross(const AreaLight& light, double d, double diagonal, double clearance) {
    const double r = std::max(clearance, d - 0.5 * diagonal);
    if (!(r > 0.0)) return 1.0;
    const double turn = 2.0 * std::atan(diagonal / r / 2.0);
    const Attenuation& a = light.attenuation;
    const bool attenuated = a.linear > 0.0 || a.quadratic > 0.0;
    const double steepest = attenuationSlope(a, r + diagonal) / attenuationDenominator(a, r);
    const double falloff = attenuated ? std::min(steepest * diagonal, 2.0 * std::log1p(diagonal / r)) : 0.0;
    const double height = attenuationAt(a, r) / attenuationAt(a, d);
    return std::min(1.0, height * (2.0 * turn + falloff));
}

}  // namespace

AreaLightAtObject describeAreaLight(const Scene& scene, const AreaLight& light, const Object& object) {
    const BoundingSphere bound = worldBoundingSphere(object);
    const double d = nearestDistance(object, bound, light.center);
    const double extent = light.shape == AreaLight::Shape::Rect ? std::max(glm::length(light.u), glm::length(light.v))
                                                                : 2.0 * light.radius;
    const Material m = envelopeMaterial(object);  // every part's terms at their largest
    const double f = attenuationAt(light.attenuation, d);
    const double il = maxChannel(light.intensity);
    AreaLightAtObject at;
    at.diffuse = m.kd * maxChannel(m.color) * il * f;
    at.specular = m.ks * maxChannel(m.specularColor) * il * f;
    at.whole = (m.kd * maxChannel(m.color) + m.ks * maxChannel(m.specularColor)) * il;
    at.spread = extent / d;
    // (cos α)^n falls to half at α = acos(2^(-1/n)); R turns as L does, the
    // half-vector at half L's rate.
    const double n = std::max(m.shininess, 1.0);
    const double halfAngle = std::acos(std::pow(0.5, 1.0 / n));
    const bool blinn = scene.render.specular == SpecularModel::Blinn;
    at.lobeWidth = 2.0 * halfAngle * (blinn ? 2.0 : 1.0);
    if (at.specular > 0.0) at.highlightPeak = highlightPeak(scene, light, object);  // no highlight: nothing to bound
    // The points' error on an integrand is at most its variation over the
    // light times the points' discrepancy (Koksma–Hlawka), so it scales with
    // how far the integrand changes across the light: lobeChange for the
    // highlight (its whole height where it rises and falls within the
    // light), diffuseChange for N·L, the emitter's cosine and f_rad. Both are
    // bounded from the least distance any point of the light has from the
    // object: its clearance from a flat object's face planes, else its
    // centre's distance less half its diagonal; across that, L turns by at
    // most 2·atan(diagonal / 2r).
    const double diagonal = light.shape == AreaLight::Shape::Rect
                                ? std::max(glm::length(light.u + light.v), glm::length(light.u - light.v))
                                : 2.0 * light.radius;
    const std::optional<double> clearance = lightClearOfFacePlanes(object, light);
    at.nearest = std::max(clearance.value_or(0.0), d - 0.5 * diagonal);
    // L and V at their widest apart over the object, for the half-vector's
    // rate and the highlight's step at the horizon.
    const ViewTransform transform = makeViewTransform(scene.camera, scene.image.width, scene.image.height);
    const bool orthographic = scene.camera.projection == Projection::Orthographic;
    const glm::dvec3 toEye = orthographic ? -transform.viewDirection : transform.eye - bound.center;
    const glm::dvec3 toLight = light.center - bound.center;
    const double widest = widestLightEyeAngle(toEye, orthographic ? 0.0 : glm::length(toEye), toLight,
                                              glm::length(toLight), 0.5 * diagonal, bound.radius);
    // Where the light can cross the horizon of some point (N·L = 0 inside
    // it: any curved surface or mesh, whose normals turn through the light's
    // directions, or a face whose plane cuts the light), the highlight is
    // dropped there: a step of its value at N·L = 0, where R = −L and R·V =
    // −L·V, N·H at most sin(ψ/2); at its largest where L and V are widest
    // apart. A broad lobe lit from behind steps by its whole height, a narrow
    // one or a light on the eye's side by nothing. N·L's clamp and the
    // emitter's are kinks, not steps: they change by no more than L turns.
    at.horizonStep = clearance ? 0.0 : std::pow(blinn ? std::sin(widest / 2.0) : std::max(0.0, -std::cos(widest)), n);
    at.across = kPi;
    if (!(at.nearest > 0.0)) return at;  // the light reaches the object: the changes charged in full
    const double across = at.across = 2.0 * std::atan(diagonal / at.nearest / 2.0);
    // A lobe changes across the light by at most its steepest slope per
    // radian of R (or H) times the angle L turns. R turns as L does; H =
    // normalize(L + V) at |dL| / |L + V|, and |L + V| = 2·cos(ψ/2) at an
    // angle ψ between L and V.
    const double halfVectorRate = widest < kPi ? 1.0 / (2.0 * std::cos(widest / 2.0)) : kInfinity;
    const double lobeTurn = lobeSlope(n) * (blinn ? halfVectorRate : 1.0) * across;
    at.lobeChange = std::min(1.0, lobeTurn);
    at.diffuseChange = diffuseChangeAcross(light, d, diagonal, at.nearest);
    return at;
}

double predictAreaLightError(const Scene& scene, const AreaLight& light, int samples, const Object& object) {
    const AreaLightAtObject at = describeAreaLight(scene, light, object);
    // The light's angular size: its extent over its distance, up to π for a
    // light that surrounds the object's nearest point.
    const double angle = 2.0 * std::atan(at.spread / 2.0);
    const double m = std::max(samples, 1);
    auto part = [&](const Calibration::AreaTerm& term, double size) {
        return term.constant * size * std::pow(angle, term.angleExponent) / std::pow(m, term.samplesExponent);
    };
    // Neither the M points nor the integral can exceed the light's whole
    // contribution at f_rad = 1, so neither can their difference.
    // The highlight's parts are of its height where it can be reached: on a
    // flat face or a cylinder that can't mirror the light toward the eye,
    // below its peak.
    return std::min(at.whole, part(kCalibration.areaDiffuse, at.diffuse) * at.diffuseChange +
                                  at.highlightPeak * part(kCalibration.areaSpecular, at.specular) * at.lobeChange +
                                  at.highlightPeak * part(kCalibration.areaHorizon, at.specular) * at.horizonStep);
}

}  // namespace phongd
