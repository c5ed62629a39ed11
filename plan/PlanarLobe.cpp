#include "PlanarLobe.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace phongd {

namespace {

constexpr double kHalfPi = glm::half_pi<double>();
const double kLargestK = 2.0 / std::sqrt(3.0);  // the bound on |L''|·r², where k stops growing

// The curvature's two parts at δ, each of which is unimodal on [0, π/2]:
//   F1 = (n − 1)·cos^(n−2)δ·sin²δ, rising up to cos²δ = (n − 2)/n, then falling;
//   F2 = k(δ)·cos^(n−1)δ, rising at most until k reaches 2/√3 (cos δ + sin δ
//        = 2/√3 at δ = asin(√(2/3)) − π/4, about 0.17) and falling after it.
// Over [lo, hi] each cosine is at least its value at hi and at most at lo,
// each sine the other way round: the largest either part can be there.
double curvatureOver(double n, double lo, double hi) {
    const double cosLo = std::cos(lo), sinHi = std::sin(hi);
    const double f1 = (n - 1.0) * std::pow(cosLo, n - 2.0) * sinHi * sinHi;
    const double f2 = std::min(cosLo + sinHi, kLargestK) * std::pow(cosLo, n - 1.0);
    return f1 + f2;
}

double curvatureAt(double n, double delta) { return curvatureOver(n, delta, delta); }

// The largest (n − 1)·c^(n−2)·s² + k·c^(n−1) over δ ≥ from. Past both parts'
// peaks the sum only falls, so its value at max(from, the later peak) is
// the largest; before them, the interval is cut into pieces narrow against
// the lobe's width (1/√n), each bounded by curvatureOver, which overshoots
// the true largest by 5 % at most, and the search stops once
// nothing farther can be larger: past δ, both parts are at most
// (n − 1)·cos^(n−2)δ + (2/√3)·cos^(n−1)δ.
double largestCurvature(double n, double from) {
    const double peakF1 = std::acos(std::sqrt((n - 2.0) / n));
    const double peakF2 = std::asin(std::sqrt(2.0 / 3.0)) - glm::quarter_pi<double>();
    const double falling = std::max(peakF1, peakF2);
    if (from >= falling) return curvatureAt(n, from);
    const double step = 0.05 / std::sqrt(n);
    double largest = curvatureAt(n, falling);
    for (double lo = from; lo < falling; lo += step) {
        const double c = std::cos(lo);
        if ((n - 1.0) * std::pow(c, n - 2.0) + kLargestK * std::pow(c, n - 1.0) <= largest) break;
        largest = std::max(largest, curvatureOver(n, lo, std::min(lo + step, falling)));
    }
    return largest;
}

}  // namespace

std::optional<LobeOnFace> lobeOnFace(double shininess, double leastDeflection) {
    const double n = shininess;
    if (!(n == 1.0 || n >= 2.0) || !std::isfinite(n)) return std::nullopt;
    if (leastDeflection >= kHalfPi) return LobeOnFace{0.0, 0.0, 0.0};  // R·V ≤ 0 everywhere: S = 0
    const double from = std::max(leastDeflection, 0.0);
    LobeOnFace lobe;
    lobe.height = std::pow(std::cos(from), n);
    // n·c^(n−1)·s rises until cos²δ = (n − 1)/n (δ = π/2 for n = 1), then falls.
    const double steepest = std::max(from, std::atan(1.0 / std::sqrt(n - 1.0)));
    lobe.slope = n * std::pow(std::cos(steepest), n - 1.0) * std::sin(steepest);
    if (n == 1.0) {
        // f'' = 0: only f'·c'' is left, k at its largest beyond `from`
        // (2/√3 until cos δ + sin δ falls below it again, at about 1.40).
        const double kFalls = glm::quarter_pi<double>() + std::acos(kLargestK / std::sqrt(2.0));
        lobe.curvature = from <= kFalls ? kLargestK : std::cos(from) + std::sin(from);
        return lobe;
    }
    lobe.curvature = n * largestCurvature(n, from);
    return lobe;
}

}  // namespace phongd
