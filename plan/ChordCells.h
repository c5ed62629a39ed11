#pragma once
// The chord's bound cell by cell (ChordCells.cpp has the argument): a curved
// primitive's surface cut into a grid of cells in its own parameters, and for
// each cell the ranges its points' elevation and angles to each light and to
// the eye can have, so that the chord's error is bounded by what it can cost
// at the points themselves, not by each elevation's normal turn times the
// steepest highlight any normal of that elevation could have with L and V at
// their widest over the object (ChordError.cpp's bound over the whole
// object). The cells are gathered into bands of elevation once per object,
// so that each level's bound costs a pass over the bands, not the cells.
#include "Scene.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <cstddef>
#include <vector>

namespace phongd {

struct ObjectAtView;
struct ChordError;

// What one light can make of the cells that have points in one band of
// elevations, as angles (radians) at those points before the chord moves
// anything: the cells whose points may be lit once the angles are widened by
// up to the band's widening class (chordWidening), with the extremes of
// their angles that the slopes need. Kept as floats rounded outward (a least
// down, a largest up), so that a frame of many objects and lights holds
// little: a float's range is still a range of the angles.
struct ChordBandLight {
    bool lit = false;                            // some cell may be lit
    float lightLow = 1e9f, lightHigh = -1e9f;    // θ = ∠(N, L): least and largest
    float lobeLow = 1e9f;                        // α = ∠(R, V) ("phong") or ∠(N, H) ("blinn"): least
    // Of the cells' α intervals, the largest upper end of those wholly below
    // the lobe's steepest angle α*, the least lower end of those wholly above
    // it, and whether one holds it: the slope (unimodal in α) is largest
    // at the point of a widened interval nearest α*.
    float lobeBelow = -1e9f, lobeAbove = 1e9f;
    bool lobeSteepest = false;
    float lightEyeHigh = 0.0f;                   // ψ = ∠(L, V) at its widest
};

// The widening classes: a band's record for class k holds every cell that
// may be lit once θ is widened by chordWidening(k), π/128 … π doubling.
constexpr int kChordWidenings = 8;
double chordWidening(int k);

// The bands of elevation (the one the chord's normal turn depends on: N·V on
// a sphere or a torus, on a circular cylinder the ray's elevation within the
// cross-section) from the most grazing interior pixel's up to 1, and per
// band, light (of ObjectAtView::lights, in that order) and widening class
// what the cells with points in the band can have.
struct ChordCells {
    std::vector<double> edges;        // bands + 1 elevations, rising
    std::vector<bool> occupied;       // per band: some cell has points in it
    std::vector<ChordBandLight> bands;  // band by band, light by light, class by class
    std::size_t lightCount = 0;
    bool empty() const { return edges.empty(); }
    const ChordBandLight& at(std::size_t band, std::size_t light, int widening) const {
        return bands[(band * lightCount + light) * kChordWidenings + static_cast<std::size_t>(widening)];
    }
};

// The cells of the object as `view` (describeObject, its lights filled in)
// sees it; none where the cellwise bound does not apply: not a sphere, a
// circular cylinder or a torus under a transform that keeps angles, or the
// near plane may cut the object (its inside may be seen). A cylinder's caps
// are flat and have no chord: only its side has cells.
ChordCells chordCells(const Scene& scene, const Object& object, const ViewTransform& transform,
                      const BoundingSphere& bound, const ObjectAtView& view);

// The chord's error over view.chordCells, which must not be empty, for
// triangles `depth` inside the surface (units of its smallest radius of
// curvature) whose interpolated normal strays `interpolation` more (radians).
ChordError cellwiseChordError(const ObjectAtView& view, double depth, double interpolation);

}  // namespace phongd
