#include "HighlightPeak.h"

#include "FlatFaces.h"
#include "ObjectMaterials.h"
#include "Overloaded.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

namespace phongd {

namespace {

constexpr double kPi = glm::pi<double>();

// A cylinder's two caps, each held by the square about its disk (unit
// radius at y = ±½ in the unit form), carried to the world.
std::vector<FlatFace> capFaces(const Object& object) {
    const glm::dmat4 worldFromUnit = object.worldFromObject * shapeFromUnit(object.shape);
    const glm::dmat3 normalFromUnit = glm::transpose(glm::inverse(glm::dmat3(worldFromUnit)));
    std::vector<FlatFace> faces;
    for (double y : {-0.5, 0.5}) {
        FlatFace face;
        face.normal = glm::normalize(normalFromUnit * glm::dvec3(0.0, y, 0.0));
        for (const auto& [x, z] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
            face.corners.emplace_back(worldFromUnit * glm::dvec4(x, y, z, 1.0));
        }
        faces.push_back(face);
    }
    return faces;
}

std::vector<FlatFace> facesOf(const Object& object) {
    if (std::holds_alternative<Cylinder>(object.shape)) return capFaces(object);
    return flatFaces(object);
}

// The light as a convex polygon that holds it: a rectangle's corners, a
// disk's circumscribed octagon.
std::vector<glm::dvec3> lightPolygon(const AreaLight& light) {
    if (light.shape == AreaLight::Shape::Rect) {
        const glm::dvec3 u = 0.5 * light.u, v = 0.5 * light.v;
        return {light.center - u - v, light.center + u - v, light.center + u + v, light.center - u + v};
    }
    const glm::dvec3 n = glm::normalize(light.normal);
    const glm::dvec3 x = perpendicular(n), y = glm::cross(n, x);
    const double reach = light.radius / std::cos(kPi / 8.0);
    std::vector<glm::dvec3> corners;
    for (int k = 0; k < 8; ++k) {
        const double phi = kPi / 4.0 * k;
        corners.push_back(light.center + reach * (std::cos(phi) * x + std::sin(phi) * y));
    }
    return corners;
}

// The part of a convex polygon strictly on the positive side of a plane
// (signed distance `side(p)`), itself convex: one Sutherland–Hodgman step.
template <typename Side>
std::vector<glm::dvec3> clipped(const std::vector<glm::dvec3>& polygon, Side side) {
    std::vector<glm::dvec3> kept;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec3& p = polygon[i];
        const glm::dvec3& q = polygon[(i + 1) % polygon.size()];
        const double sp = side(p), sq = side(q);
        if (sp > 0.0) kept.push_back(p);
        if ((sp > 0.0) != (sq > 0.0)) kept.push_back(p + (sp / (sp - sq)) * (q - p));
    }
    return kept;
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The cosine of the angle from the direction a to the great-circle arc
// from b1 to b2 (unit vectors, less than π apart): the largest a·x over the
// arc's points x. Cosines, so that the search takes one acos at its end.
double cosineToArc(const glm::dvec3& a, const glm::dvec3& b1, const glm::dvec3& b2) {
    const glm::dvec3 m = glm::cross(b1, b2);
    const double endpoints = std::max(glm::dot(a, b1), glm::dot(a, b2));
    if (!(glm::length(m) > 1e-12)) return endpoints;
    const glm::dvec3 axis = glm::normalize(m);
    const glm::dvec3 foot = a - glm::dot(a, axis) * axis;  // a's projection on the arc's great circle
    const bool onArc = glm::dot(glm::cross(b1, foot), axis) >= 0.0 && glm::dot(glm::cross(foot, b2), axis) >= 0.0 &&
                       glm::dot(foot, b1 + b2) > 0.0;
    // a·(foot / |foot|) = |foot|, a being unit.
    return onArc ? std::max(endpoints, glm::length(foot)) : endpoints;
}

// Whether the direction a lies inside the convex spherical polygon (its
// corners in order, within one open hemisphere).
bool insideSpherical(const glm::dvec3& a, const std::vector<glm::dvec3>& polygon) {
    bool positive = false, negative = false;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const double s = glm::dot(a, glm::cross(polygon[i], polygon[(i + 1) % polygon.size()]));
        positive |= s > 0.0;
        negative |= s < 0.0;
    }
    return !(positive && negative);
}

// Whether two arcs, all four ends within one open hemisphere, cross.
bool arcsCross(const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& q1, const glm::dvec3& q2) {
    const glm::dvec3 p = glm::cross(p1, p2), q = glm::cross(q1, q2);
    return glm::dot(q1, p) * glm::dot(q2, p) < 0.0 && glm::dot(p1, q) * glm::dot(p2, q) < 0.0;
}

// The least angle between the directions to two convex polygons, seen from
// one point, both within one open hemisphere of it: 0 where they overlap,
// else the least from a corner of one to an edge of the other (the nearest
// points of two disjoint convex spherical polygons, one of them a corner).
// b may be a single direction (a point light's): it holds no corner of a.
double leastAngleBetweenPolygons(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    for (const glm::dvec3& p : a) {
        if (b.size() > 1 && insideSpherical(p, b)) return 0.0;
    }
    for (const glm::dvec3& q : b) {
        if (insideSpherical(q, a)) return 0.0;
    }
    double nearest = -1.0;  // the cosine of the least angle
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (std::size_t j = 0; j < b.size(); ++j) {
            const glm::dvec3 &a1 = a[i], &a2 = a[(i + 1) % a.size()], &b1 = b[j], &b2 = b[(j + 1) % b.size()];
            if (arcsCross(a1, a2, b1, b2)) return 0.0;
            nearest = std::max({nearest, cosineToArc(a1, b1, b2), cosineToArc(b1, a1, a2)});
        }
    }
    return std::acos(std::clamp(nearest, -1.0, 1.0));
}

// The least deflection δ over the face and the light, where R·V = cos δ at a
// point x of the face lit from a point p of the light: R·V = L·V', V' the
// reflection of V in the face's plane, which points from E', the eye's
// mirror image in that plane, through x; so δ is the angle at x between
// x − E' and p − x, the exterior angle of the triangle E'·x·p, the sum of
// its angles at E' and at p, and so at least its angle at E' between x and
// p: at least the least angle, seen from E', between the face and the
// light. With two-sided lighting N faces the eye, so a light point beyond
// the face's plane (on E''s side) has N·L < 0 and no highlight: only the
// light's part on the eye's side counts. With the viewer at infinity V' is
// one direction, δ the angle between it and L, bounded by the cone from a
// sphere holding the face to one holding the light. 0 where nothing tighter
// is known; π where no light point can light the face's highlight.
double leastDeflection(const FlatFace& face, const std::vector<glm::dvec3>& light, const ViewTransform& view,
                       bool twoSided) {
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& c : face.corners) centre += c / double(face.corners.size());
    const glm::dvec3 n = face.normal;
    if (view.orthographic) {
        const glm::dvec3 v = -view.viewDirection;
        const glm::dvec3 mirrored = 2.0 * glm::dot(n, v) * n - v;  // V'
        glm::dvec3 lightCentre(0.0);
        for (const glm::dvec3& p : light) lightCentre += p / double(light.size());
        double reach = 0.0;
        for (const glm::dvec3& c : face.corners) reach = std::max(reach, glm::length(c - centre));
        double lightReach = 0.0;
        for (const glm::dvec3& p : light) lightReach = std::max(lightReach, glm::length(p - lightCentre));
        const glm::dvec3 toLight = lightCentre - centre;
        const double d = glm::length(toLight);
        if (!(d > reach + lightReach)) return 0.0;
        return std::max(0.0, angleBetween(toLight, mirrored) - std::asin((reach + lightReach) / d));
    }
    const double eyeHeight = glm::dot(view.eye - face.corners[0], n);
    if (!(std::abs(eyeHeight) > 1e-9)) return 0.0;  // the eye in the face's plane
    const glm::dvec3 mirroredEye = view.eye - 2.0 * eyeHeight * n;
    // Signed distance from the plane toward the eye's side.
    auto eyeSide = [&](const glm::dvec3& p) { return glm::dot(p - face.corners[0], n) * (eyeHeight > 0.0 ? 1.0 : -1.0); };
    std::vector<glm::dvec3> lit = twoSided ? clipped(light, eyeSide) : light;
    if (lit.empty()) return kPi;
    // Seen from E', the face's plane lies |eyeHeight| ahead: every point not
    // behind E' itself is within the open hemisphere the polygons' test needs.
    for (const glm::dvec3& p : lit) {
        if (!(eyeSide(p) + std::abs(eyeHeight) > 0.0)) return 0.0;
    }
    std::vector<glm::dvec3> faceDirections, lightDirections;
    for (const glm::dvec3& c : face.corners) faceDirections.push_back(glm::normalize(c - mirroredEye));
    for (const glm::dvec3& p : lit) lightDirections.push_back(glm::normalize(p - mirroredEye));
    return leastAngleBetweenPolygons(faceDirections, lightDirections);
}

// The same least deflection from a light at infinity along the unit
// direction l: with V' from E' through x, δ is the angle between V' and l,
// so the least angle seen from E' between the face and the direction l
// (l's point at infinity); with the viewer at infinity too, the one angle
// between V' and l. With two-sided lighting, l must point to the eye's side
// of the face's plane, or N·L < 0 and no point has a highlight (π); without
// it, an l to the other side leaves the hemisphere the polygon's test
// needs, and nothing tighter is known (0).
double leastDeflectionFromDirection(const FlatFace& face, const glm::dvec3& l, const ViewTransform& view, bool twoSided) {
    const glm::dvec3 n = face.normal;
    const glm::dvec3 v = view.orthographic ? -view.viewDirection : view.eye - face.corners[0];
    const double eyeSide = glm::dot(v, n) > 0.0 ? 1.0 : -1.0;
    if (twoSided && !(glm::dot(l, n) * eyeSide > 0.0)) return kPi;
    if (view.orthographic) {
        const glm::dvec3 mirrored = 2.0 * glm::dot(n, v) * n - v;  // V', the same everywhere
        return angleBetween(l, mirrored);
    }
    const double eyeHeight = glm::dot(view.eye - face.corners[0], n);
    if (!(std::abs(eyeHeight) > 1e-9) || !(glm::dot(l, n) * eyeSide > 0.0)) return 0.0;
    const glm::dvec3 mirroredEye = view.eye - 2.0 * eyeHeight * n;
    std::vector<glm::dvec3> faceDirections;
    for (const glm::dvec3& c : face.corners) faceDirections.push_back(glm::normalize(c - mirroredEye));
    return leastAngleBetweenPolygons(faceDirections, {l});
}

// The range [lo, hi] of num/den over num in [numLo, numHi] and den in
// [denLo, denHi], denLo > 0, as a cosine: within [-1, 1].
std::pair<double, double> quotientRange(double numLo, double numHi, double denLo, double denHi) {
    const double lo = numLo / (numLo < 0.0 ? denLo : denHi), hi = numHi / (numHi > 0.0 ? denLo : denHi);
    return {std::clamp(lo, -1.0, 1.0), std::clamp(hi, -1.0, 1.0)};
}

// A cylinder's side, whose normals are all perpendicular to its axis a (so
// under any transform, the normals going by the inverse transpose): over
// such N the largest R·V is cos(α_L + α_V), α the signed angle of L or V out
// of the plane across the axis (asin(L·a), asin(V·a)); and N·H at most
// √(1 − (H·a)²), |H·a| ≥ |L·a + V·a| / 2. Bounded from the ranges of L·a
// and V·a over the object's bound and the light's corners. 1 where the light
// or the eye may be inside the bound.
double cylinderSidePeak(const Object& object, const std::vector<glm::dvec3>& light, const ViewTransform& view,
                        bool blinn, double n) {
    const glm::dmat3 linear(object.worldFromObject * shapeFromUnit(object.shape));
    const glm::dvec3 axis = glm::normalize(linear * glm::dvec3(0.0, 1.0, 0.0));
    const BoundingSphere bound = worldBoundingSphere(object);
    // x·a over the side: the unit form's points (sin φ, y, cos φ)·r, |y| ≤ ½.
    const glm::dvec3 w = glm::transpose(linear) * axis;
    const double along = glm::dot(bound.center, axis);
    const double reach = 0.5 * std::abs(w.y) + std::sqrt(w.x * w.x + w.z * w.z);
    const double xLo = along - reach, xHi = along + reach;
    glm::dvec3 lightCentre(0.0);
    for (const glm::dvec3& p : light) lightCentre += p / double(light.size());
    double pLo = std::numeric_limits<double>::infinity(), pHi = -pLo, lightReach = 0.0;
    for (const glm::dvec3& p : light) {
        pLo = std::min(pLo, glm::dot(p, axis));
        pHi = std::max(pHi, glm::dot(p, axis));
        lightReach = std::max(lightReach, glm::length(p - lightCentre));
    }
    const double lightDistance = glm::length(lightCentre - bound.center);
    const double nearLight = lightDistance - lightReach - bound.radius;
    if (!(nearLight > 0.0)) return 1.0;
    double lLo, lHi, vLo, vHi;  // not a structured binding: a lambda below takes them (C++17)
    std::tie(lLo, lHi) = quotientRange(pLo - xHi, pHi - xLo, nearLight, lightDistance + lightReach + bound.radius);
    if (view.orthographic) {
        vLo = vHi = glm::dot(-view.viewDirection, axis);
    } else {
        const double eyeDistance = glm::length(view.eye - bound.center);
        if (!(eyeDistance > bound.radius)) return 1.0;
        const double e = glm::dot(view.eye, axis);
        std::tie(vLo, vHi) = quotientRange(e - xHi, e - xLo, eyeDistance - bound.radius, eyeDistance + bound.radius);
    }
    // The least |f(L·a) + f(V·a)| for f increasing: 0 where the range holds 0.
    auto least = [&](auto f) {
        const double lo = f(lLo) + f(vLo), hi = f(lHi) + f(vHi);
        return lo <= 0.0 && hi >= 0.0 ? 0.0 : std::min(std::abs(lo), std::abs(hi));
    };
    if (blinn) {
        const double m = least([](double c) { return c; }) / 2.0;
        return std::pow(std::max(0.0, 1.0 - m * m), n / 2.0);
    }
    const double gamma = least([](double c) { return std::asin(c); });
    return gamma < kPi / 2.0 ? std::pow(std::cos(gamma), n) : 0.0;
}

}  // namespace

double highlightPeak(const Scene& scene, const AreaLight& light, const Object& object) {
    const bool cylinder = std::holds_alternative<Cylinder>(object.shape);
    const std::vector<FlatFace> faces = facesOf(object);
    if (faces.empty() && !cylinder) return 1.0;
    // The broadest lobe of the object's parts is the highest at a given angle.
    double n = std::numeric_limits<double>::infinity();
    for (const Material* material : surfaceMaterials(object)) n = std::min(n, material->shininess);
    if (!(n > 0.0) || !std::isfinite(n)) return 1.0;  // x^0 = 1: the whole height wherever it is lit
    const std::vector<glm::dvec3> polygon = lightPolygon(light);
    const ViewTransform view = makeViewTransform(scene.camera, scene.image.width, scene.image.height);
    const bool blinn = scene.render.specular == SpecularModel::Blinn;
    double peak = cylinder ? cylinderSidePeak(object, polygon, view, blinn, n) : 0.0;
    for (const FlatFace& face : faces) {
        if (peak >= 1.0) break;
        const double delta = leastDeflection(face, polygon, view, scene.render.twoSided);
        // Phong: R·V = cos δ. Blinn: wherever N·L > 0 (elsewhere S = 0) the
        // angle between N and H is at least δ/2, with equality where N lies
        // in the plane of L and V, so N·H ≤ cos(δ/2).
        const double cosine = blinn ? std::cos(delta / 2.0) : std::cos(delta);
        peak = std::max(peak, cosine > 0.0 ? std::pow(cosine, n) : 0.0);
    }
    return std::min(peak, 1.0);
}

std::optional<double> leastHighlightDeflection(const Light& light, const Object& object, const ViewTransform& view,
                                               bool twoSided) {
    if (std::holds_alternative<AreaLight>(light)) return std::nullopt;  // highlightPeak's, with the whole light
    const std::vector<FlatFace> faces = flatFaces(object);
    if (faces.empty()) return std::nullopt;
    double least = kPi;
    for (const FlatFace& face : faces) {
        const double delta = std::visit(
            Overloaded{[&](const DirectionalLight& d) { return leastDeflectionFromDirection(face, -glm::normalize(d.direction), view, twoSided); },
                       [&](const PointLight& p) { return leastDeflection(face, {p.position}, view, twoSided); },
                       [&](const SpotLight& s) { return leastDeflection(face, {s.position}, view, twoSided); },
                       [](const AreaLight&) { return 0.0; }},
            light);
        least = std::min(least, delta);
        if (least <= 0.0) break;
    }
    return least;
}

}  // namespace phongd
