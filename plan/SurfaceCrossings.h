#pragma once
// Where a curved primitive's surface cuts through another object's. The GL
// path draws the curve where the two objects meet where their triangles
// meet, the reference where the exact surfaces meet; a tessellated surface
// lies up to its chord's depth δ inside the true one, and two surfaces that
// meet at an angle θ between their normals meet, each moved by up to δ along
// its normal, up to (δ_A + δ_B)/sin θ away along them (exactly so for two
// planes; to first order for curved ones). Between the two curves the pixels
// show the other object: an error of the two objects' whole contrast, of
// which the interior leaves out only the pixels beside the reference's curve.
//
// Worked out once per frame (FrameAnalysis.h): for each pair of visible
// objects whose bounds overlap, one of them curved, the curved surface is cut
// into cells in its own parameters and each cell is tested against the other
// object's surface (a cell whose points all lie farther from it than the
// cell is wide cannot hold the crossing); the cells that may hold it are
// split until the angle between the two normals there is known to a quarter
// of itself, and each bounds sin θ from below and the footprint from above. What
// is kept per crossing is one number, the pixels the curve can move per world
// unit of chord depth, so that each level the planner tries costs a
// multiplication (ErrorModel.cpp's errorTerms).
//
// Plain data, from the scene alone. Thread: any.
#include "Scene.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <cstddef>
#include <vector>

namespace phongd {

// One crossing of an object's curved surface with another object's, as the
// object that carries it sees it.
struct SurfaceCrossing {
    int other = -1;  // the other object's index in the scene
    // How far on screen, in pixels, the drawn curve can stray from the exact
    // one per world unit of the two chords' depths together: the largest, over
    // the cells that may hold the crossing, of the footprint (pixels per world
    // unit, at the cell's nearest depth) over sin θ's least there. Infinite
    // where the surfaces may meet tangentially.
    double pixelsPerDepth = 0.0;
    // The other side's chord: where its level is the scene's (forced), its
    // depth at that level in world units; where the planner chooses it
    // (`otherShares`), none here: each side is held to half of what the
    // interior leaves out, so the two planned apart stay within it together.
    // 0 for a flat face or a mesh, whose triangles are their own surface.
    double otherDepth = 0.0;
    bool otherShares = false;
    // A bound on the step between the two objects' shading: the brighter of
    // the two at its brightest (both are ≥ 0, so neither can differ from the
    // other by more).
    double contrast = 0.0;
};

// The most pairs one frame examines, and the most cells one ordered pair
// tests (a pair of two curved objects is sampled from each side): a frame of
// many objects costs at most 2 · kMostCrossingPairs · kMostCrossingCells cell
// tests (each a point of the surface against the other's pieces near it),
// however many pairs of objects it has. Pairs past the first
// kMostCrossingPairs (in scene order) are not examined, and a mesh with more
// than kMostCrossingTriangles triangles near the curved object is not either.
constexpr std::size_t kMostCrossingPairs = 64;
constexpr std::size_t kMostCrossingCells = 3072;
constexpr std::size_t kMostCrossingTriangles = 512;

// What one sampled pair found: `pixelsPerDepth` as above for the curved
// object `curved`'s surface against `other`'s whole surface, 0 where the two
// cannot cross (no cell can hold a point of both). `cells` is how many cells
// were tested (at most kMostCrossingCells).
struct CrossingSample {
    double pixelsPerDepth = 0.0;
    std::size_t cells = 0;
};
CrossingSample sampleCrossing(const Scene& scene, const ViewTransform& view, const Object& curved, const Object& other);

// What the frame's analysis knows of each scene object, in scene order.
struct CrossingObject {
    BoundingSphere bound;
    bool visible = false;
    double brightest = 0.0;  // ErrorModel.h's brightestShading
};
// For every scene object, the crossings of its curved surface with the
// others' (none for a flat or a mesh object, whose triangles are its surface).
std::vector<std::vector<SurfaceCrossing>> surfaceCrossings(const Scene& scene, const ViewTransform& view,
                                                           const std::vector<CrossingObject>& objects);

}  // namespace phongd
