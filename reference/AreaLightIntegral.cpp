#include "AreaLightIntegral.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <limits>
#include <vector>

namespace phongd::reference {

namespace {

// Where the integrand lives: the emitter cut by half-spaces (P's horizon; for
// Phong's R·V, the side the lobe is on), a convex region of the emitter's
// plane, as the pieces of its boundary: straight (the rectangle's sides and the
// cuts) or arcs of the disk's rim, each oriented counter-clockwise about the
// emitter's normal. Neither the cubature nor the boundary integral needs their
// order, only each piece and a point inside.
struct Piece {
    bool arc = false;
    glm::dvec3 p0{0.0}, p1{0.0};  // straight: from p0 to p1
    double phi0 = 0.0, phi1 = 0.0;  // arc: the rim from angle phi0 to phi1 > phi0
};

// Keep x where dot(normal, x) > offset.
struct Cut {
    glm::dvec3 normal;
    double offset;
};

struct Region {
    glm::dvec3 n{0.0}, e{0.0}, f{0.0};  // the emitter's normal, and (disk) the frame of its rim angles
    std::vector<Piece> pieces;
    glm::dvec3 inside{0.0};
    double area = 0.0;  // the whole emitter's

    glm::dvec3 rim(const AreaLight& light, double phi) const {
        return light.center + light.radius * (std::cos(phi) * e + std::sin(phi) * f);
    }
};

glm::dvec3 anyPerpendicular(const glm::dvec3& n) {
    const glm::dvec3 a = glm::abs(n);
    const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0) : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
    return glm::normalize(axis - glm::dot(axis, n) * n);
}

// The rectangle: its corners cut by each half-space in turn (Sutherland–Hodgman).
void cutRectangle(const AreaLight& light, const std::vector<Cut>& cuts, Region& region) {
    std::vector<glm::dvec3> polygon = {light.center - 0.5 * light.u - 0.5 * light.v, light.center + 0.5 * light.u - 0.5 * light.v,
                                       light.center + 0.5 * light.u + 0.5 * light.v, light.center - 0.5 * light.u + 0.5 * light.v};
    for (const Cut& cut : cuts) {
        std::vector<glm::dvec3> kept;
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const glm::dvec3 &p = polygon[i], &q = polygon[(i + 1) % polygon.size()];
            const double gp = glm::dot(cut.normal, p) - cut.offset, gq = glm::dot(cut.normal, q) - cut.offset;
            if (gp > 0.0) kept.push_back(p);
            if ((gp > 0.0) != (gq > 0.0)) kept.push_back(p + (q - p) * (gp / (gp - gq)));
        }
        polygon = std::move(kept);
        if (polygon.size() < 3) return;
    }
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        region.pieces.push_back({false, polygon[i], polygon[(i + 1) % polygon.size()]});
    }
}

// The disk: a cut is a chord, k·y > p for y the offset from the centre in the
// disk's plane. What is kept of the rim is the intersection of each cut's arc
// (k's angle ± acos(p/R)); of each chord, the part the other cuts keep.
void cutDisk(const AreaLight& light, const std::vector<Cut>& cuts, Region& region) {
    const double R = light.radius;
    struct Chord {
        glm::dvec3 k;
        double p;
    };
    std::vector<Chord> chords;
    for (const Cut& cut : cuts) {
        const glm::dvec3 inPlane = cut.normal - glm::dot(cut.normal, region.n) * region.n;
        const double slope = glm::length(inPlane), atCentre = glm::dot(cut.normal, light.center) - cut.offset;
        if (slope <= 1e-12 * glm::length(cut.normal) || atCentre >= slope * R) {
            if (atCentre <= 0.0) return;  // the disk lies all on the cut-off side
            continue;                     // or all on the kept one
        }
        const double p = -atCentre / slope;
        if (p >= R) return;
        chords.push_back({inPlane / slope, p});
    }
    // The rim: the intersection of the chords' arcs, at most two arcs for two chords.
    std::vector<std::pair<double, double>> arcs = {{-glm::pi<double>(), glm::pi<double>()}};
    for (const Chord& chord : chords) {
        const double centre = std::atan2(glm::dot(chord.k, region.f), glm::dot(chord.k, region.e));
        const double half = std::acos(chord.p / R);
        std::vector<std::pair<double, double>> kept;
        for (const auto& [a0, a1] : arcs) {
            for (const double shift : {-2.0 * glm::pi<double>(), 0.0, 2.0 * glm::pi<double>()}) {
                const double lo = std::max(a0, centre - half + shift), hi = std::min(a1, centre + half + shift);
                if (hi > lo) kept.push_back({lo, hi});
            }
        }
        arcs = std::move(kept);
    }
    for (const auto& [a0, a1] : arcs) {
        Piece piece;
        piece.arc = true;
        piece.phi0 = a0;
        piece.phi1 = a1;
        region.pieces.push_back(piece);
    }
    // The chords, run counter-clockwise (the region on their left): along −n × k.
    for (std::size_t i = 0; i < chords.size(); ++i) {
        const glm::dvec3 along = -glm::cross(region.n, chords[i].k);
        const double half = std::sqrt(R * R - chords[i].p * chords[i].p);
        double t0 = -half, t1 = half;
        for (std::size_t j = 0; j < chords.size(); ++j) {
            if (j == i) continue;
            // k_j·(p_i·k_i + t·along) > p_j.
            const double base = chords[i].p * glm::dot(chords[j].k, chords[i].k), rate = glm::dot(chords[j].k, along);
            if (std::fabs(rate) < 1e-15) {
                if (base <= chords[j].p) t1 = t0;
            } else if (rate > 0.0) {
                t0 = std::max(t0, (chords[j].p - base) / rate);
            } else {
                t1 = std::min(t1, (chords[j].p - base) / rate);
            }
        }
        if (t1 > t0) {
            const glm::dvec3 foot = light.center + chords[i].p * chords[i].k;
            region.pieces.push_back({false, foot + t0 * along, foot + t1 * along});
        }
    }
}

// The part of the emitter a cubature or boundary integral runs over.
Region cutEmitter(const AreaLight& light, const std::vector<Cut>& cuts) {
    Region region;
    if (light.shape == AreaLight::Shape::Rect) {
        region.n = glm::normalize(glm::cross(light.u, light.v));
        region.area = glm::length(glm::cross(light.u, light.v));
        cutRectangle(light, cuts, region);
    } else {
        region.n = glm::normalize(light.normal);
        region.e = anyPerpendicular(region.n);
        region.f = glm::cross(region.n, region.e);
        region.area = glm::pi<double>() * light.radius * light.radius;
        cutDisk(light, cuts, region);
    }
    // A point inside: the mean of points of a convex region's boundary.
    int count = 0;
    for (const Piece& piece : region.pieces) {
        if (piece.arc) {
            region.inside += region.rim(light, piece.phi0) + region.rim(light, 0.5 * (piece.phi0 + piece.phi1)) +
                             region.rim(light, piece.phi1);
            count += 3;
        } else {
            region.inside += piece.p0 + piece.p1;
            count += 2;
        }
    }
    if (count > 0) region.inside /= double(count);
    return region;
}

// The horizon of the lit point P: N·(x − P) > 0.
Cut horizon(const glm::dvec3& P, const glm::dvec3& N) { return {N, glm::dot(N, P)}; }

// A piece and a point O of the region (inside it, or a corner of a polygon) as a map of the unit square (a, b)
// onto the triangle (or, for an arc, the sector-like fan) between them, with
// the weight that makes its integral a share of the mean over the emitter:
// x = O + a·(p0 − O) + a·b·(p1 − p0) (Duffy's map, the side a = 0 collapsed
// onto O), or x = O + a·(rim(φ) − O), φ = φ0 + b·(φ1 − φ0). Both are
// x = O + a·(end(b) − O) with weight a·w(b): the points of a cubature cell
// that share b share end(b) and w(b) (a disk's sine and cosine among them),
// which are worked out once for them (FanEnd).
struct Mapped {
    glm::dvec3 x;
    double weight;
};

struct FanEnd {
    glm::dvec3 end;  // end(b) − O
    double weight;   // w(b)
};

FanEnd fanEnd(const AreaLight& light, const Region& region, const glm::dvec3& O, const Piece& piece, double b) {
    if (!piece.arc) {
        const glm::dvec3 side = piece.p0 - O, edge = piece.p1 - piece.p0;
        return {side + b * edge, std::fabs(glm::dot(glm::cross(side, edge), region.n)) / region.area};
    }
    const double span = piece.phi1 - piece.phi0, phi = piece.phi0 + b * span;
    const double c = std::cos(phi), s = std::sin(phi);
    const glm::dvec3 rim = light.center + light.radius * (c * region.e + s * region.f);
    const glm::dvec3 tangent = light.radius * (-s * region.e + c * region.f);
    return {rim - O, span * std::fabs(glm::dot(glm::cross(rim - O, tangent), region.n)) / region.area};
}

Mapped mapped(const glm::dvec3& O, const FanEnd& end, double a) { return {O + a * end.end, a * end.weight}; }

// fanEnd at b = centre + offsets[i]·half for each i, and at the centre: for
// an arc, the rim's cosine and sine at the centre rotated by each offset's
// angle (cos(φ ± δ) = cos φ·cos δ ∓ sin φ·sin δ), four sincos, not seven, a
// cubature cell; the same ends to rounding.
constexpr int kFanOffsets = 3;

void fanEnds(const AreaLight& light, const Region& region, const glm::dvec3& O, const Piece& piece, double centre,
             double half, const double (&offsets)[kFanOffsets], FanEnd& atCentre, FanEnd (&minus)[kFanOffsets],
             FanEnd (&plus)[kFanOffsets]) {
    if (!piece.arc) {
        atCentre = fanEnd(light, region, O, piece, centre);
        for (int i = 0; i < kFanOffsets; ++i) {
            minus[i] = fanEnd(light, region, O, piece, centre - offsets[i] * half);
            plus[i] = fanEnd(light, region, O, piece, centre + offsets[i] * half);
        }
        return;
    }
    const double span = piece.phi1 - piece.phi0, phi = piece.phi0 + centre * span;
    const double c = std::cos(phi), s = std::sin(phi);
    auto end = [&](double cosine, double sine) {
        const glm::dvec3 rim = light.center + light.radius * (cosine * region.e + sine * region.f);
        const glm::dvec3 tangent = light.radius * (-sine * region.e + cosine * region.f);
        return FanEnd{rim - O, span * std::fabs(glm::dot(glm::cross(rim - O, tangent), region.n)) / region.area};
    };
    atCentre = end(c, s);
    for (int i = 0; i < kFanOffsets; ++i) {
        const double delta = offsets[i] * half * span, cd = std::cos(delta), sd = std::sin(delta);
        minus[i] = end(c * cd + s * sd, s * cd - c * sd);
        plus[i] = end(c * cd - s * sd, s * cd + c * sd);
    }
}


// Genz and Malik's degree-7 rule on a square, with its embedded degree-5 rule
// (A. C. Genz, A. A. Malik, J. Comput. Appl. Math. 6 (1980)), for two
// dimensions: 17 points.
const double kLambda2 = std::sqrt(9.0 / 70.0), kLambda4 = std::sqrt(9.0 / 10.0), kLambda5 = std::sqrt(9.0 / 19.0);
constexpr double kW1 = -3816.0 / 19683.0, kW2 = 980.0 / 6561.0, kW3 = 1020.0 / 19683.0, kW4 = 200.0 / 19683.0,
                 kW5 = 6859.0 / 19683.0 / 4.0;
constexpr double kE1 = -971.0 / 729.0, kE2 = 245.0 / 486.0, kE3 = 65.0 / 1458.0, kE4 = 25.0 / 729.0;

struct Cell {
    int patch;  // the fan it is a cell of
    double a0, a1, b0, b1;
    glm::dvec3 integral;
    double error;
    int splitAxis;  // 0: a, 1: b — where the fourth difference is larger
};

double largest(const glm::dvec3& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }

}  // namespace

EmitterIntegral meanOverEmitter(const AreaLight& light, const glm::dvec3& P, const glm::dvec3& N,
                                const SpecularLobe& lobe, double tolerance,
                                const std::function<glm::dvec3(const glm::dvec3&)>& f) {
    EmitterIntegral result;
    const glm::dvec3 emitterNormal = light.shape == AreaLight::Shape::Rect ? glm::normalize(glm::cross(light.u, light.v))
                                                                           : glm::normalize(light.normal);
    // A point behind the emitter's plane (or in it) gets nothing from any of it.
    if (glm::dot(emitterNormal, P - light.center) <= 0.0) return result;
    std::vector<Cut> cuts = {horizon(P, N)};
    if (lobe.support) cuts.push_back({*lobe.support, glm::dot(*lobe.support, P)});
    const Region region = cutEmitter(light, cuts);
    if (region.pieces.empty()) return result;

    // The fans the cells divide: from the inside point to every piece, or for a
    // polygon from its first corner to the sides not at it (two triangles, not
    // four, for a rectangle).
    const bool polygon = std::none_of(region.pieces.begin(), region.pieces.end(), [](const Piece& p) { return p.arc; });
    const glm::dvec3 apex = polygon ? region.pieces[0].p0 : region.inside;
    std::vector<const Piece*> fans;
    for (const Piece& piece : region.pieces) {
        if (!polygon || (piece.p0 != apex && piece.p1 != apex)) fans.push_back(&piece);
    }
    auto value = [&](const FanEnd& end, double a) {
        const Mapped m = mapped(apex, end, a);
        ++result.evaluations;
        return m.weight * f(m.x);
    };
    auto evaluate = [&](Cell& cell) {
        const Piece& piece = *fans[std::size_t(cell.patch)];
        const double ca = 0.5 * (cell.a0 + cell.a1), cb = 0.5 * (cell.b0 + cell.b1);
        const double ha = 0.5 * (cell.a1 - cell.a0), hb = 0.5 * (cell.b1 - cell.b0);
        // The rule's seven values of b, each fan end once: the centre, and
        // ± λ2, λ4, λ5 half widths.
        static const double offsets[kFanOffsets] = {kLambda2, kLambda4, kLambda5};
        FanEnd at0, minus[kFanOffsets], plus[kFanOffsets];
        fanEnds(light, region, apex, piece, cb, hb, offsets, at0, minus, plus);
        const glm::dvec3 f0 = value(at0, ca);
        const glm::dvec3 a2p = value(at0, ca + kLambda2 * ha), a2m = value(at0, ca - kLambda2 * ha);
        const glm::dvec3 b2p = value(plus[0], ca), b2m = value(minus[0], ca);
        const glm::dvec3 a4p = value(at0, ca + kLambda4 * ha), a4m = value(at0, ca - kLambda4 * ha);
        const glm::dvec3 b4p = value(plus[1], ca), b4m = value(minus[1], ca);
        glm::dvec3 sum4(0.0), sum5(0.0);
        for (const double sa : {-1.0, 1.0}) {
            for (const FanEnd* at : {&minus[1], &plus[1]}) sum4 += value(*at, ca + sa * kLambda4 * ha);
            for (const FanEnd* at : {&minus[2], &plus[2]}) sum5 += value(*at, ca + sa * kLambda5 * ha);
        }
        const glm::dvec3 sum2 = a2p + a2m + b2p + b2m, sum3 = a4p + a4m + b4p + b4m;
        const double volume = 4.0 * ha * hb;
        cell.integral = volume * (kW1 * f0 + kW2 * sum2 + kW3 * sum3 + kW4 * sum4 + kW5 * sum5);
        const glm::dvec3 degree5 = volume * (kE1 * f0 + kE2 * sum2 + kE3 * sum3 + kE4 * sum4);
        cell.error = largest(cell.integral - degree5);
        // The fourth difference along each axis (the λ2 and λ4 second
        // differences, the λ2 one scaled by λ2²/λ4² = 1/7 removed): the axis
        // along which the integrand is least polynomial is split.
        const double fourthA = largest(a2p + a2m - 2.0 * f0 - (a4p + a4m - 2.0 * f0) / 7.0);
        const double fourthB = largest(b2p + b2m - 2.0 * f0 - (b4p + b4m - 2.0 * f0) / 7.0);
        cell.splitAxis = fourthB > fourthA ? 1 : 0;
    };

    // First, every fan quartered: a whole fan's degree-7 and degree-5 rules
    // can agree by chance while both are off by ten times the tolerance (a
    // broad highlight cut at R·V = 0 on a far rectangle; AreaLightIntegralTest,
    // HoldsItsToleranceWhereTheFirstCellsAgreeByChance), and then nothing is
    // refined. Then cells small enough near the lobe's axis that some of a
    // cell's points fall on the lobe: a cell whose angular radius seen from P
    // is over the lobe's half width and that reaches within 4 half widths of
    // its axis (where (cos α)^n has fallen to 2^-16 of its peak) is quartered.
    std::vector<Cell> cells;
    const glm::dvec3 axis = lobe.halfWidth > 0.0 ? glm::normalize(lobe.axis) : glm::dvec3(0.0);
    std::vector<std::pair<Cell, int>> pending;
    for (int i = 0; i < int(fans.size()); ++i) pending.push_back({Cell{i, 0.0, 1.0, 0.0, 1.0, glm::dvec3(0.0), 0.0, 0}, 0});
    constexpr int kMaxLobeDepth = 8;
    while (!pending.empty()) {
        auto [cell, depth] = pending.back();
        pending.pop_back();
        bool split = depth == 0;
        if (!split && lobe.halfWidth > 0.0 && depth < kMaxLobeDepth) {
            const Piece& piece = *fans[std::size_t(cell.patch)];
            const FanEnd ends[3] = {fanEnd(light, region, apex, piece, cell.b0), fanEnd(light, region, apex, piece, 0.5 * (cell.b0 + cell.b1)),
                                    fanEnd(light, region, apex, piece, cell.b1)};
            const glm::dvec3 centre = mapped(apex, ends[1], 0.5 * (cell.a0 + cell.a1)).x;
            double radius = 0.0;
            for (const double a : {cell.a0, cell.a1}) {
                for (const FanEnd* end : {&ends[0], &ends[2]}) radius = std::max(radius, glm::length(mapped(apex, *end, a).x - centre));
            }
            const double distance = glm::length(centre - P);
            // The maps bend a cell's sides a little: a quarter more than its corners say.
            const double angularRadius = distance > 0.0 ? std::atan(1.25 * radius / distance) : glm::pi<double>();
            const double offAxis = distance > 0.0 ? std::acos(std::clamp(glm::dot((centre - P) / distance, axis), -1.0, 1.0)) : 0.0;
            split = angularRadius > 2.0 * lobe.halfWidth && offAxis - angularRadius < 3.0 * lobe.halfWidth;
        }
        if (!split) {
            cells.push_back(cell);
            continue;
        }
        const double am = 0.5 * (cell.a0 + cell.a1), bm = 0.5 * (cell.b0 + cell.b1);
        for (const auto& [a0, a1] : {std::pair{cell.a0, am}, std::pair{am, cell.a1}}) {
            for (const auto& [b0, b1] : {std::pair{cell.b0, bm}, std::pair{bm, cell.b1}}) {
                pending.push_back({Cell{cell.patch, a0, a1, b0, b1, glm::dvec3(0.0), 0.0, 0}, depth + 1});
            }
        }
    }

    // Then the cell with the largest error estimate is halved, until the
    // estimates add up to within the tolerance.
    auto byError = [](const Cell& x, const Cell& y) { return x.error < y.error; };
    glm::dvec3 total(0.0);
    double error = 0.0;
    for (Cell& cell : cells) {
        evaluate(cell);
        total += cell.integral;
        error += cell.error;
    }
    std::make_heap(cells.begin(), cells.end(), byError);
    while (error > tolerance && result.evaluations < kMaxEmitterEvaluations) {
        std::pop_heap(cells.begin(), cells.end(), byError);
        const Cell worst = cells.back();
        cells.pop_back();
        Cell first = worst, second = worst;
        if (worst.splitAxis == 0) {
            first.a1 = second.a0 = 0.5 * (worst.a0 + worst.a1);
        } else {
            first.b1 = second.b0 = 0.5 * (worst.b0 + worst.b1);
        }
        evaluate(first);
        evaluate(second);
        total += first.integral + second.integral - worst.integral;
        error += first.error + second.error - worst.error;
        for (const Cell& half : {first, second}) {
            cells.push_back(half);
            std::push_heap(cells.begin(), cells.end(), byError);
        }
    }
    // The running sums drift by rounding: the estimate is summed afresh.
    result.errorEstimate = 0.0;
    result.mean = glm::dvec3(0.0);
    for (const Cell& cell : cells) {
        result.errorEstimate += cell.error;
        result.mean += cell.integral;
    }
    return result;
}

namespace {

// f_rad(s) = min(1, 1 / q(s)), q(s) = a0 + a1·s + a2·s², integrated against
// ds/s: the radial part of the diffuse integral below, in closed form. Each
// difference of logarithms or arctangents is written as one log1p or atan of
// the difference, so that a short interval loses no digits (the diffuse
// integral divides by ρ² near the lit point's foot).
struct Falloff {
    double a0, a1, a2;
    double clampEnd;  // s* where q(s*) = 1: f_rad = 1 on [0, s*] (∞: everywhere)

    explicit Falloff(const Attenuation& a) : a0(a.constant), a1(a.linear), a2(a.quadratic) {
        if (a0 >= 1.0) {
            clampEnd = 0.0;
        } else if (a2 > 0.0) {
            clampEnd = 2.0 * (1.0 - a0) / (a1 + std::sqrt(a1 * a1 + 4.0 * a2 * (1.0 - a0)));
        } else if (a1 > 0.0) {
            clampEnd = (1.0 - a0) / a1;
        } else {
            clampEnd = std::numeric_limits<double>::infinity();
        }
    }

    double q(double s) const { return a0 + a1 * s + a2 * s * s; }

    // ∫ ds / (s·q(s)) from lo to lo + delta, lo > 0, where q ≥ 1.
    double unclamped(double lo, double delta) const {
        const double hi = lo + delta;
        if (a0 > 0.0) {
            // 1/(s·q) = (1/a0)·[1/s − (q'/2 + a1/2)/q].
            const double logS = std::log1p(delta / lo);
            const double logQ = std::log1p(delta * (a1 + a2 * (hi + lo)) / q(lo));
            return (logS - 0.5 * logQ - 0.5 * a1 * inverseQ(lo, delta)) / a0;
        }
        if (a1 > 0.0) {
            // 1/(s²·(a1 + a2·s)) = 1/(a1·s²) − a2/(a1²·s) + a2²/(a1²·(a1 + a2·s)). The two
            // terms cancel where a2·s ≫ a1: there, Gauss–Legendre in ln s instead.
            if (a2 * hi > 1e3 * a1) return numerically(lo, hi);
            return delta / (a1 * lo * hi) - a2 / (a1 * a1) * std::log1p(a1 * delta / (lo * (a1 + a2 * hi)));
        }
        // 1/(a2·s³).
        return delta * (hi + lo) / (2.0 * a2 * lo * lo * hi * hi);
    }

    // ∫ ds / q(s) from lo to lo + delta.
    double inverseQ(double lo, double delta) const {
        if (a2 == 0.0) return a1 == 0.0 ? delta / a0 : std::log1p(a1 * delta / q(lo)) / a1;
        const double D = 4.0 * a0 * a2 - a1 * a1;
        const double Y0 = 2.0 * a2 * lo + a1, Y1 = 2.0 * a2 * (lo + delta) + a1, dY = 2.0 * a2 * delta;
        if (D > 0.0) {
            // (2/√D)·(atan(Y1/√D) − atan(Y0/√D)) = (2/√D)·atan(√D·dY / (D + Y0·Y1)).
            const double r = std::sqrt(D), X = dY / (D + Y0 * Y1), z = r * X;
            return 2.0 * X * (z < 1e-8 ? 1.0 : std::atan(z) / z);
        }
        // (1/r)·ln[(Y1 − r)(Y0 + r) / ((Y1 + r)(Y0 − r))], r = √−D < Y0.
        const double r = std::sqrt(-D), X = 2.0 * dY / ((Y1 + r) * (Y0 - r)), z = r * X;
        return X * (z < 1e-8 ? 1.0 : std::log1p(z) / z);
    }

    // ∫ f_rad(s)/s ds = ∫ 1/q(e^w) dw over [ln lo, ln hi], 20-point Gauss–Legendre.
    double numerically(double lo, double hi) const {
        static const std::array<double, 10> nodes = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
                                                     0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
                                                     0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
                                                     0.9931285991850949};
        static const std::array<double, 10> weights = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
                                                       0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
                                                       0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
                                                       0.0176140071391521};
        const double w0 = std::log(lo), half = 0.5 * std::log(hi / lo), mid = w0 + half;
        double sum = 0.0;
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            sum += weights[i] * (1.0 / q(std::exp(mid - half * nodes[i])) + 1.0 / q(std::exp(mid + half * nodes[i])));
        }
        return half * sum;
    }

    // ∫ f_rad(s)/s ds from h to d = √(h² + ρ²).
    double fromFoot(double h, double rho2) const {
        const double d = std::sqrt(h * h + rho2);
        double sum = 0.0;
        if (clampEnd > h) sum += d <= clampEnd ? 0.5 * std::log1p(rho2 / (h * h)) : std::log(clampEnd / h);
        const double lo = std::max(h, clampEnd);
        if (d > lo) sum += unclamped(lo, lo == h ? rho2 / (d + h) : d - lo);
        return sum;
    }
};

// 15-point Gauss–Kronrod with its 7-point Gauss rule, on [-1, 1] (QUADPACK's
// constants): the nodes ±x[i] and 0; the Gauss rule uses the odd ones.
constexpr std::array<double, 8> kKronrodNodes = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                                 0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                                 0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                                 0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrodWeights = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                                   0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                                   0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                                   0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kGaussWeights = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                                 0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// ∫ g over [t0, t1], halving where Kronrod and Gauss differ by more than the
// interval's share of `tolerance`.
template <class G>
double adaptiveKronrod(const G& g, double t0, double t1, double tolerance, int depth, int& evaluations) {
    const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
    double kronrod = kKronrodWeights[7] * g(mid), gauss = kGaussWeights[3] * g(mid);
    for (std::size_t i = 0; i < 7; ++i) {
        const double pair = g(mid - half * kKronrodNodes[i]) + g(mid + half * kKronrodNodes[i]);
        kronrod += kKronrodWeights[i] * pair;
        if (i % 2 == 1) gauss += kGaussWeights[i / 2] * pair;
    }
    evaluations += 15;
    kronrod *= half;
    gauss *= half;
    if (depth >= 30 || std::fabs(kronrod - gauss) <= tolerance) return kronrod;
    return adaptiveKronrod(g, t0, mid, tolerance / 2.0, depth + 1, evaluations) +
           adaptiveKronrod(g, mid, t1, tolerance / 2.0, depth + 1, evaluations);
}

}  // namespace

// The diffuse integral over the visible region R of the emitter's plane, P at
// height h over it, Q its foot, ρ = x − Q in the plane:
//   ∫_R f_rad(d)·(h/d)·N·(x − P)/d dA = ∫_R G(ρ)·(N·ρ + c0) dA,
//   G = f_rad(d)·h/d², d² = ρ² + h², c0 = −h·(N·n_e),
// and with H(ρ) = ∫_0^ρ G(r)·r dr = h·∫_h^d f_rad(s)/s ds (Falloff::fromFoot):
// ∇H = G·ρ and ∇·(ρ·H/ρ²) = G, so by the divergence theorem
//   = ∮_∂R H·(N·n̂ + c0·(ρ·n̂)/ρ²) ds,
// n̂ the outward normal of R's boundary: one dimension, and smooth.
EmitterIntegral diffuseMeanOverEmitter(const AreaLight& light, const glm::dvec3& P, const glm::dvec3& N,
                                       double tolerance) {
    EmitterIntegral result;
    const glm::dvec3 n = light.shape == AreaLight::Shape::Rect ? glm::normalize(glm::cross(light.u, light.v))
                                                                : glm::normalize(light.normal);
    const double h = glm::dot(n, P - light.center);
    if (h <= 0.0) return result;
    const Region region = cutEmitter(light, {horizon(P, N)});
    if (region.pieces.empty()) return result;
    const glm::dvec3 Q = P - h * n;
    const double c0 = -h * glm::dot(N, n);
    const Falloff falloff(light.attenuation);
    const double area = region.area;
    // The boundary's share of the tolerance, as an integral over the area.
    const double edgeTolerance = tolerance * area / 8.0;
    // The integrand at a boundary point x with outward normal nHat.
    auto boundary = [&](const glm::dvec3& x, const glm::dvec3& nHat) {
        const glm::dvec3 rho = x - Q;
        const double rho2 = glm::dot(rho, rho), normalPart = glm::dot(rho, nHat);
        const double H = h * falloff.fromFoot(h, rho2);
        return H * glm::dot(N, nHat) + (normalPart != 0.0 ? c0 * normalPart * (H / rho2) : 0.0);
    };
    auto straight = [&](const glm::dvec3& p0, const glm::dvec3& p1) {
        const double length = glm::length(p1 - p0);
        if (length <= 0.0) return 0.0;
        const glm::dvec3 along = (p1 - p0) / length, nHat = glm::cross(along, n);
        return adaptiveKronrod([&](double t) { return boundary(p0 + t * along, nHat); }, 0.0, length, edgeTolerance, 0,
                               result.evaluations);
    };
    double integral = 0.0;
    for (const Piece& piece : region.pieces) {
        if (!piece.arc) {
            integral += straight(piece.p0, piece.p1);
            continue;
        }
        const double R = light.radius;
        integral += R * adaptiveKronrod(
                            [&](double phi) {
                                const glm::dvec3 nHat = std::cos(phi) * region.e + std::sin(phi) * region.f;
                                return boundary(light.center + R * nHat, nHat);
                            },
                            piece.phi0, piece.phi1, edgeTolerance / R, 0, result.evaluations);
    }
    result.mean = glm::dvec3(integral / area);
    return result;
}

}  // namespace phongd::reference
