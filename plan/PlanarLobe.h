#pragma once
// The highlight's lobe on a flat face lit by a point, spot or directional
// light, bounded over the values its R·V can take there: what the planar
// method terms of Gouraud and flat shading scale (ErrorModel.cpp).
//
// On a face of one normal N, R·V = L·V', V' the reflection of V in N's line,
// which points from the eye's mirror image in the face's plane through the
// point (HighlightPeak.h): so R·V = c = cos δ, δ the angle between L and V',
// and across the face δ never falls below the least deflection δmin that
// HighlightPeak.h's leastHighlightDeflection finds. Along a straight path of
// unit speed across the face, L and V' turn at most at a = 1/r_L and
// b = 1/r_E (r the distance to the light and to the eye), so
//   |c'| = sin δ·|δ'| ≤ s·(a + b),
// and, since a unit vector L = w/|w| moved by w' = −u has L'' = −|L'|²·L plus
// a part across L of at most 2|L·u|·|L'|/r ≤ 1/r², and |L''| ≤ (2/√3)/r²,
//   |c''| = |L''·V' + 2 L'·V'' + L·V'''| ≤ min(c + s, 2/√3)·(a² + b²) + 2ab
//         ≤ k(δ)·(a + b)²,   k(δ) = min(cos δ + sin δ, 2/√3).
// The highlight S = f(c) = max(c, 0)^n then has
//   |dS/dt|   ≤ n·c^(n−1)·s·(a + b)                                 (flat shading's slope)
//   |d²S/dt²| ≤ n·[(n − 1)·c^(n−2)·s² + k·c^(n−1)]·(a + b)²         (Gouraud's curvature)
// at c = cos δ; their largest over δ ≥ δmin are what LobeOnFace holds, per
// (a + b) and (a + b)². At δmin = 0 the curvature is up to 1.33·n (n = 2),
// 1.31·n (n = 5 … 20), 1.26·n (n = 150): the lobe's own n, where its peak
// is, and more on its flanks, where c'' adds to f''. Far from the mirror
// line both fall as cos(δmin)^(n−2).
//
// Phong's R·V only, for n = 1 and n ≥ 2: below 2 (but 1) f'' grows without
// bound at c = 0, and Blinn's N·H turns with the half-vector, at a rate that
// needs its own argument; neither is given a LobeOnFace.

#include <optional>

namespace phongd {

struct LobeOnFace {
    double height = 1.0;     // the largest S: cos(δmin)^n
    double slope = 0.0;      // the largest n·c^(n−1)·s
    double curvature = 0.0;  // the largest n·[(n − 1)·c^(n−2)·s² + k·c^(n−1)]
};

// The lobe of shininess n over δ ≥ leastDeflection (radians; ≥ π/2: no
// highlight on the face, all 0); none where the bounds above do not hold.
std::optional<LobeOnFace> lobeOnFace(double shininess, double leastDeflection);

}  // namespace phongd
