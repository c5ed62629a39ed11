#include "ChordCells.h"

#include "ChordError.h"
#include "ErrorModel.h"
#include "Overloaded.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phongd {

// --- The argument
//
// ChordError.cpp bounds what the chord costs a pixel of elevation s = N·V:
// its shading normal N' is up to φ(s) from the true N, its light L' up to
// `turn` from L, its V the same (P' lies on P's ray). The diffuse term
// max(N·L, 0) then changes by at most (φ + turn) times the largest sin θ,
// θ = ∠(N, L), along the way from (N, L) to (N', L') where θ < 90° (the
// slope of cos θ; nothing where both are unlit), and the highlight
// max(R·V, 0)^n by at most (2φ + turn) times the lobe's steepest slope over
// the values of R·V along the way (Blinn's N·H: φ + turn / (2·cos(ψ/2)),
// H = normalize(L + V) turning at |dL| / |L + V|). The bound over the whole
// object takes the most grazing elevation's φ with the steepest lobe any
// elevation allows. Here every quantity is taken at one point of the surface:
// the surface is cut into cells in the primitive's own parameters, and a
// cell's points have
//   - normals within δN of its centre's normal N_c (from the cell's extent in
//     its parameters: along a meridian or the tube the normal turns by the
//     parameter's change, along a circle of latitude by at most that change
//     times the sine of its angle from the axis; by the triangle
//     inequality on the sphere of directions, a point's normal is within the
//     sum of the two of the centre's),
//   - positions within ρ of its centre (each arc at most its radius times
//     its angle),
//   - so V within δV = asin(ρ / |eye − c|) of V_c (0 orthographic), L within
//     δL = asin(ρ / |light − c|) of L_c (0 for a directional light; an area
//     light's own extent adds asin(extent / (|light − c| − ρ))),
//   - θ within δN + δL of θ_c, ∠(R, V) within 2δN + δL + δV of its value at
//     the centre (R = 2(N·L)N − L turns by twice N's turn plus L's), ∠(N, H)
//     within δN + (δL + δV) / (2·cos(ψ_max/2)), ψ = ∠(L, V) within δL + δV
//     of ψ_c,
//   - and an elevation between the cosines of ∠(N_c, V_c) ± (δN + δV); on a
//     circular cylinder the elevation is the ray's within the cross-section
//     (ChordError.cpp), ∠ between N_c and V's projection across the axis,
//     which turns by asin(ρ⊥ / distance across the axis) over the cell, ρ⊥ the
//     cell's extent across it.
// At a pixel of the cell, φ is at most its largest over the cell's
// elevations (chordNormalAngleOver), P' within (φ + d) radii of curvature of
// P as in ChordError.cpp, and θ, ∠(R, V) move by φ + turn and 2φ + turn
// further between P and P'; so the slopes are their largest over those
// widened intervals, the diffuse slope 0 and the highlight's 0 where N·L ≤ 0
// (or R·V ≤ 0) throughout. What f_rad changes between P and P' scales with
// N·L (or the lobe) at its largest there.
//
// A pixel lies in one cell and has one elevation, in one of the bands the
// bound over the whole object steps through; the lights add at that pixel.
// So the bound is the largest, over the bands, of the band's φ times, summed
// over the lights, the largest slope of the cells with points in the band.
// That largest slope needs no pass over the cells per level: the lobe's slope
// is unimodal in α (steepest at α*, cos α* = √((n − 1)/n)), so over intervals
// each widened by w it is the slope at the point nearest α*: kept per band
// as the highest upper end below α*, the lowest lower end above it, and
// whether one holds it; sin θ rises to 90° (the highest θ), N·L and the lobe
// are largest at the lowest θ and α. Which cells may be lit at all depends on
// the widening (a cell at θ > 90° is lit once θ moves past 90°), so a band
// keeps those extremes per class of widening, each class holding the cells
// lit at its widening or less, and a level reads the class at or above its
// own. Every step is an inequality, none a fit; only the grid's size (how
// tight, at what cost) is chosen, by the object's size on screen. Only the visible cells count: on a closed surface seen from outside
// (the near plane clear of it) a visible point faces the eye, N·V > 0, and an
// interior pixel is at least as steep as ChordError.cpp's most grazing one.

namespace {

constexpr double kPi = glm::pi<double>();

// The angle between two unit vectors, with its digits near 0 and π.
double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// How far the direction toward a point `distance` away turns as the
// viewpoint moves within `radius` of where it was taken: π where the point
// may lie within that radius.
double turnWithin(double radius, double distance) { return distance > radius ? std::asin(radius / distance) : kPi; }

// One cell: its centre's point and normal (world); how far any of its
// points' normals is from the centre's (radians); how far any of its points
// is from the centre, and across a cylinder's axis (world units).
struct SurfaceCell {
    glm::dvec3 point, normal;
    double normalSpread = 0.0, radius = 0.0, radiusAcross = 0.0;
};

// The cells across the other parameter, for `around` cells around.
int sphereRings(int around) { return std::max(around / 4, 4); }
int cylinderRows(int around) { return std::clamp(around / 4, 4, 16); }
int torusTubeCells(int around) { return std::clamp(around / 2, 8, 64); }

// Cells around the primitive: more where it covers more pixels, so that a
// cell's own extent stays small against the chord's terms; fewer where the
// object has many lights, so that a frame of many objects and lights (each
// cell is visited once per light) stays cheap to plan. At most 256 cells ×
// lights: the textbook sphere (one light) is planned in 0.17 ms, where 16384
// took 1.1 ms of its 8 ms frame; on 3000 random scenes the over-prediction's
// median is 8.11× against 7.88× with 16384 (8.38× without cells).
constexpr long kCellLightBudget = 256;
int cellsAround(const Shape& shape, double radiusPixels, std::size_t lights) {
    int around = std::clamp(static_cast<int>(std::ceil(12.0 * std::sqrt(std::max(radiusPixels, 1.0)))), 64, 128);
    auto count = [&](int a) {
        const int across = std::holds_alternative<Sphere>(shape)     ? sphereRings(a)
                           : std::holds_alternative<Cylinder>(shape) ? cylinderRows(a)
                                                                     : torusTubeCells(a);
        return long(a) * across * long(lights);
    };
    while (around > 16 && count(around) > kCellLightBudget) around /= 2;
    return around;
}

// The least and largest cos v, and the largest |cos v|, over v0 … v1 (within −2π … 2π).
struct CosineRange {
    double lowest, highest, largestMagnitude;
};
CosineRange cosineRange(double v0, double v1) {
    const double a = std::cos(v0), b = std::cos(v1);
    CosineRange range{std::min(a, b), std::max(a, b), 0.0};
    for (double k = -2.0; k <= 2.0; k += 1.0) {
        const double extreme = k * kPi;  // cos is 1 or −1 there
        if (extreme > v0 && extreme < v1) {
            range.highest = std::max(range.highest, std::cos(extreme));
            range.lowest = std::min(range.lowest, std::cos(extreme));
        }
    }
    range.largestMagnitude = std::max(std::abs(range.lowest), std::abs(range.highest));
    return range;
}

glm::dvec3 worldPoint(const Object& object, const glm::dvec3& p) { return glm::dvec3(object.worldFromObject * glm::dvec4(p, 1.0)); }

// A sphere's facing hemisphere in rings around the direction toward the eye
// (its frame is free: the sphere and its bound are the same in any): a point
// faces the eye only within 90° of it, N·(eye − centre) > radius.
std::vector<SurfaceCell> sphereCells(const Object& object, const Sphere& sphere, const ViewTransform& transform,
                                     int around) {
    const double scale = glm::length(glm::dmat3(object.worldFromObject)[0]);
    const glm::dvec3 centre = worldPoint(object, sphere.center);
    const double r = sphere.radius * scale;
    const glm::dvec3 pole = transform.orthographic ? -transform.viewDirection : glm::normalize(transform.eye - centre);
    const glm::dvec3 side = std::abs(pole.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 e1 = glm::normalize(glm::cross(pole, side)), e2 = glm::cross(pole, e1);
    const int rings = sphereRings(around);
    const double du = 2.0 * kPi / around, dv = 0.5 * kPi / rings;
    std::vector<SurfaceCell> cells;
    for (int ring = 0; ring < rings; ++ring) {
        const double v = (ring + 0.5) * dv;
        // Along the meridian the normal turns by the polar angle's change, along
        // the circle of latitude by the azimuth's times its sine, at most sin v1.
        const double spread = dv / 2.0 + du / 2.0 * std::sin((ring + 1) * dv);
        for (int a = 0; a < around; ++a) {
            const double u = (a + 0.5) * du;
            const glm::dvec3 n = std::sin(v) * (std::cos(u) * e1 + std::sin(u) * e2) + std::cos(v) * pole;
            cells.push_back({centre + r * n, n, spread, r * spread, r * spread});
        }
    }
    return cells;
}

// A circular cylinder's side: its normal turns with the azimuth alone.
std::vector<SurfaceCell> cylinderCells(const Object& object, const Cylinder& cylinder, int around) {
    const glm::dmat3 linear(object.worldFromObject);
    const double across = glm::length(linear[0]), along = glm::length(linear[1]);
    const int rows = cylinderRows(around);
    const double du = 2.0 * kPi / around, dy = cylinder.height / rows;
    const double radiusAcross = across * cylinder.radius * du / 2.0;
    const double radius = std::hypot(radiusAcross, along * dy / 2.0);
    std::vector<SurfaceCell> cells;
    for (int row = 0; row < rows; ++row) {
        const double y = -cylinder.height / 2.0 + (row + 0.5) * dy;
        for (int a = 0; a < around; ++a) {
            const double u = (a + 0.5) * du;
            const glm::dvec3 outward(std::cos(u), 0.0, std::sin(u));
            cells.push_back({worldPoint(object, cylinder.center + cylinder.radius * outward + glm::dvec3(0.0, y, 0.0)),
                             glm::normalize(linear * outward), du / 2.0, radius, radiusAcross});
        }
    }
    return cells;
}

// A torus: u around its axis, v around its tube; N = (cos v·cos u, sin v, cos v·sin u).
std::vector<SurfaceCell> torusCells(const Object& object, const Torus& torus, int around) {
    const glm::dmat3 linear(object.worldFromObject);
    const double scale = glm::length(linear[0]);
    const double R = torus.majorRadius, r = torus.minorRadius;
    const int tube = torusTubeCells(around);
    const double du = 2.0 * kPi / around, dv = 2.0 * kPi / tube;
    std::vector<SurfaceCell> cells;
    for (int t = 0; t < tube; ++t) {
        const double v0 = -kPi + t * dv, v = v0 + dv / 2.0;
        const CosineRange cosine = cosineRange(v0, v0 + dv);
        // Along the tube the normal turns by v's change; around the axis by
        // u's times |cos v|, the share of the normal across the axis.
        const double spread = dv / 2.0 + du / 2.0 * cosine.largestMagnitude;
        // The circle around the axis has radius R + r·cos v.
        const double circle = std::max(std::abs(R + r * cosine.highest), std::abs(R + r * cosine.lowest));
        const double radius = scale * (r * dv / 2.0 + circle * du / 2.0);
        for (int a = 0; a < around; ++a) {
            const double u = (a + 0.5) * du;
            const glm::dvec3 n(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u));
            const glm::dvec3 p = torus.center + glm::dvec3((R + r * std::cos(v)) * std::cos(u), r * std::sin(v),
                                                            (R + r * std::cos(v)) * std::sin(u));
            cells.push_back({worldPoint(object, p), glm::normalize(linear * n), spread, radius, radius});
        }
    }
    return cells;
}

// Where a light is as a cell sees it: the direction to it from the cell's
// centre and how far (radians) that direction turns over the cell.
struct LightSeen {
    glm::dvec3 toLight;
    double spread;
};
LightSeen lightSeen(const Light& light, const SurfaceCell& cell) {
    auto toPoint = [&](const glm::dvec3& position, double extent) {
        const glm::dvec3 to = position - cell.point;
        const double distance = glm::length(to);
        if (!(distance > cell.radius)) return LightSeen{glm::dvec3(0.0, 0.0, 1.0), kPi};
        const double own = extent > 0.0 ? turnWithin(extent, distance - cell.radius) : 0.0;
        return LightSeen{to / distance, std::min(kPi, turnWithin(cell.radius, distance) + own)};
    };
    return std::visit(Overloaded{[&](const DirectionalLight& d) { return LightSeen{-glm::normalize(d.direction), 0.0}; },
                                 [&](const PointLight& p) { return toPoint(p.position, 0.0); },
                                 [&](const SpotLight& s) { return toPoint(s.position, 0.0); },
                                 [&](const AreaLight& a) {
                                     // Every point of the light lies within this of its centre.
                                     const double extent = a.shape == AreaLight::Shape::Rect
                                                               ? 0.5 * std::max(glm::length(a.u + a.v), glm::length(a.u - a.v))
                                                               : a.radius;
                                     return toPoint(a.center, extent);
                                 }},
                      light);
}

// The bands of elevation: geometric from the most grazing interior pixel's
// up to 1, as the bound over the whole object steps them, so that the bands
// are narrow where φ changes fast.
constexpr int kBands = 24;

// The lobe's slope (cos α)^n per radian at one angle α: n·c^(n−1)·√(1 − c²), c = cos α ≥ 0.
double lobeSlopeAt(double n, double alpha) {
    const double c = std::cos(std::clamp(alpha, 0.0, kPi));
    return lobeSlopeOver(n, c, c);
}

// The lowest class whose widening is at least `widening`.
int wideningClass(double widening) {
    int k = 0;
    while (k + 1 < kChordWidenings && chordWidening(k) < widening) ++k;
    return k;
}

// A float no more (or no less) than x.
float floatDown(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) <= x ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float floatUp(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) >= x ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}

// Merges what one cell (or a lower class) can have into a band's record.
void merge(ChordBandLight& into, const ChordBandLight& from) {
    if (!from.lit) return;
    into.lit = true;
    into.lightLow = std::min(into.lightLow, from.lightLow);
    into.lightHigh = std::max(into.lightHigh, from.lightHigh);
    into.lobeLow = std::min(into.lobeLow, from.lobeLow);
    into.lobeBelow = std::max(into.lobeBelow, from.lobeBelow);
    into.lobeAbove = std::min(into.lobeAbove, from.lobeAbove);
    into.lobeSteepest = into.lobeSteepest || from.lobeSteepest;
    into.lightEyeHigh = std::max(into.lightEyeHigh, from.lightEyeHigh);
}

}  // namespace

double chordWidening(int k) { return kPi * std::ldexp(1.0, k + 1 - kChordWidenings); }

ChordCells chordCells(const Scene& scene, const Object& object, const ViewTransform& transform,
                      const BoundingSphere& bound, const ObjectAtView& view) {
    ChordCells cells;
    if (!view.visible || view.form != ObjectAtView::Form::Curved || view.lights.empty()) return cells;
    const bool cylinder = std::holds_alternative<Cylinder>(object.shape);
    const bool applies = view.chordOnCircle || (std::holds_alternative<Torus>(object.shape) &&
                                                conformal(glm::dmat3(object.worldFromObject)));
    // The near plane clear of the bound: every visible point is seen from outside.
    const double ahead = glm::dot(bound.center - transform.eye, transform.viewDirection) - bound.radius;
    if (!applies || !(ahead > scene.camera.nearPlane)) return cells;

    const int around = cellsAround(object.shape, view.radiusPixels, view.lights.size());
    const std::vector<SurfaceCell> surface = std::visit(
        Overloaded{[&](const Sphere& s) { return sphereCells(object, s, transform, around); },
                   [&](const Cylinder& c) { return cylinderCells(object, c, around); },
                   [&](const Torus& t) { return torusCells(object, t, around); },
                   [](const auto&) { return std::vector<SurfaceCell>{}; }},
        object.shape);
    const glm::dvec3 axis = glm::normalize(glm::dmat3(object.worldFromObject)[1]);
    const double lowest = lowestInteriorElevation(view.grazingPixels);
    const double ratio = std::pow(1.0 / lowest, 1.0 / kBands);
    cells.lightCount = view.lights.size();
    for (int b = 0; b <= kBands; ++b) cells.edges.push_back(b == kBands ? 1.0 : lowest * std::pow(ratio, b));
    cells.occupied.assign(kBands, false);
    cells.bands.assign(std::size_t(kBands) * cells.lightCount * kChordWidenings, ChordBandLight{});
    // The lobe's steepest angle: cos α* = √((n − 1)/n).
    const double n = std::max(view.shininess, 1.0);
    const double steepest = std::acos(std::sqrt((n - 1.0) / n));
    for (const SurfaceCell& cell : surface) {
        const glm::dvec3 toEye = transform.orthographic ? -transform.viewDirection : transform.eye - cell.point;
        const glm::dvec3 V = glm::normalize(toEye);
        const double eyeSpread = transform.orthographic ? 0.0 : turnWithin(cell.radius, glm::length(toEye));
        // The elevation the chord's normal turn depends on, from below and above.
        double elevationLow = 0.0, elevationHigh = 1.0;
        if (cylinder) {
            // Within the cross-section: V's part across the axis, which turns by
            // the cell's extent across the axis over its distance across it.
            const glm::dvec3 across = toEye - glm::dot(toEye, axis) * axis;
            const double distance = glm::length(across);
            const double spread = transform.orthographic ? 0.0 : turnWithin(cell.radiusAcross, distance);
            if (distance > 1e-12 * glm::length(toEye)) {
                const double angle = angleBetween(cell.normal, across / distance);
                elevationLow = std::cos(std::min(kPi, angle + cell.normalSpread + spread));
                elevationHigh = std::cos(std::max(0.0, angle - cell.normalSpread - spread));
            }
        } else {
            const double angle = angleBetween(cell.normal, V);
            elevationLow = std::cos(std::min(kPi, angle + cell.normalSpread + eyeSpread));
            elevationHigh = std::cos(std::max(0.0, angle - cell.normalSpread - eyeSpread));
        }
        if (elevationHigh < lowest) continue;  // no interior pixel: it faces away, or lies by the rim
        // The bands its elevations reach (a point's band is one of them).
        auto band = [&](double s) {
            return std::clamp(static_cast<int>(std::floor(std::log(std::max(s, lowest) / lowest) / std::log(ratio))), 0, kBands - 1);
        };
        const int first = std::max(band(elevationLow) - 1, 0), last = std::min(band(elevationHigh) + 1, kBands - 1);
        for (std::size_t j = 0; j < cells.lightCount; ++j) {
            const LightSeen light = lightSeen(scene.lights[static_cast<std::size_t>(view.lights[j].light)], cell);
            const glm::dvec3& L = light.toLight;
            ChordBandLight seen;
            seen.lit = true;
            const double theta = angleBetween(cell.normal, L), thetaSpread = cell.normalSpread + light.spread;
            const double lightLow = std::max(0.0, theta - thetaSpread);
            seen.lightLow = floatDown(lightLow);
            seen.lightHigh = floatUp(std::min(kPi, theta + thetaSpread));
            const double lightEyeHigh = std::min(kPi, angleBetween(L, V) + light.spread + eyeSpread);
            seen.lightEyeHigh = floatUp(lightEyeHigh);
            double lobe, lobeSpread;
            if (view.blinn) {
                const bool opposite = lightEyeHigh >= kPi || glm::length(L + V) <= 1e-12;
                lobe = opposite ? kPi / 2.0 : angleBetween(cell.normal, glm::normalize(L + V));
                lobeSpread = opposite ? kPi : cell.normalSpread + (light.spread + eyeSpread) / (2.0 * std::cos(lightEyeHigh / 2.0));
            } else {
                const glm::dvec3 R = 2.0 * glm::dot(cell.normal, L) * cell.normal - L;
                lobe = angleBetween(glm::normalize(R), V);
                lobeSpread = 2.0 * cell.normalSpread + light.spread + eyeSpread;
            }
            const double lobeLow = std::max(0.0, lobe - lobeSpread), lobeHigh = std::min(kPi, lobe + lobeSpread);
            seen.lobeLow = floatDown(lobeLow);
            if (lobeHigh < steepest) seen.lobeBelow = floatUp(lobeHigh);
            else if (lobeLow > steepest) seen.lobeAbove = floatDown(lobeLow);
            else seen.lobeSteepest = true;
            // The least widening of θ that may light some point of the cell.
            const int widening = wideningClass(lightLow - kPi / 2.0);
            for (int b = first; b <= last; ++b) {
                if (cells.edges[std::size_t(b)] > elevationHigh || cells.edges[std::size_t(b) + 1] < std::max(elevationLow, lowest)) continue;
                cells.occupied[std::size_t(b)] = true;
                merge(cells.bands[(std::size_t(b) * cells.lightCount + j) * kChordWidenings + std::size_t(widening)], seen);
            }
        }
    }
    // A class holds every cell of the classes below it.
    for (std::size_t i = 0; i < cells.bands.size(); i += kChordWidenings) {
        for (int k = 1; k < kChordWidenings; ++k) merge(cells.bands[i + std::size_t(k)], cells.bands[i + std::size_t(k) - 1]);
    }
    return cells;
}

ChordError cellwiseChordError(const ObjectAtView& view, double depth, double interpolation) {
    const ChordCells& cells = view.chordCells;
    const double n = std::max(view.shininess, 1.0);
    const double steepest = std::acos(std::sqrt((n - 1.0) / n));
    ChordError worst;
    for (std::size_t b = 0; b + 1 < cells.edges.size(); ++b) {
        if (!cells.occupied[b]) continue;
        const double phi = chordNormalAngleOver(cells.edges[b], cells.edges[b + 1], depth, view.chordOnCircle) + interpolation;
        // P to P', world units, as in the bound over the whole object.
        const double apart = std::min((phi + depth) * view.chordPathUnit, 2.0 * view.boundRadius);
        ChordError here;
        for (std::size_t j = 0; j < cells.lightCount; ++j) {
            const LightAtObject& light = view.lights[j];
            const double turn = apart * light.lightRate;  // L's turn from P to P'
            // θ = ∠(N, L) moves by up to φ + turn from P to P'; ∠(R, V) by
            // 2φ + turn; ∠(N, H) by φ and H's turn, at |dL| / |L + V| = |dL| / (2·cos(ψ/2)).
            const double moved = phi + turn;
            const ChordBandLight& seen = cells.at(b, j, wideningClass(moved));
            if (!seen.lit) continue;
            const double litHigh = std::cos(std::max(0.0, seen.lightLow - moved));
            if (litHigh <= 0.0) continue;  // unlit at both: no diffuse, no highlight
            // The largest sin θ where lit.
            const double diffuseSlope = seen.lightHigh + moved >= kPi / 2.0 ? 1.0 : std::sin(seen.lightHigh + moved);
            here.diffuse += light.diffuse * (moved * diffuseSlope + apart * light.attenuationRate * litHigh);
            if (light.specular <= 0.0) continue;
            const double psi = seen.lightEyeHigh + turn;
            const double lobeMoved = std::min(
                kPi, view.blinn ? phi + (psi < kPi ? turn / (2.0 * std::cos(psi / 2.0)) : kPi) : 2.0 * phi + turn);
            const double lobeHigh = std::cos(std::max(0.0, seen.lobeLow - lobeMoved));
            if (lobeHigh <= 0.0) continue;  // R·V ≤ 0 at both: no highlight
            // The slope at the point of the widened intervals nearest α*.
            double slope = seen.lobeSteepest ? lobeSlopeAt(n, steepest) : 0.0;
            if (seen.lobeBelow >= 0.0) slope = std::max(slope, lobeSlopeAt(n, std::min(steepest, seen.lobeBelow + lobeMoved)));
            if (seen.lobeAbove <= kPi) slope = std::max(slope, lobeSlopeAt(n, std::max(steepest, seen.lobeAbove - lobeMoved)));
            here.specular += light.specular * (lobeMoved * slope + apart * light.attenuationRate * std::pow(lobeHigh, n));
        }
        if (here.diffuse + here.specular > worst.diffuse + worst.specular) worst = here;
    }
    return worst;
}

}  // namespace phongd
