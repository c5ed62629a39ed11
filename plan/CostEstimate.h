#pragma once
// What a scene will cost before it is drawn: pixels × lights × area samples ×
// an overdraw estimate from the objects' projected areas, and triangles, in
// milliseconds on the machine the constants were measured on
// (docs/programs.md, "Cost and deadlines"). Two uses:
//  - refusing, with a Scene error and the pointer of what makes it costly, a
//    scene that clearly cannot finish within its control's deadline (predicted
//    beyond kHopelessFactor × the time left), before any work is done;
//  - sizing the chunks a frame is drawn in, so that a render checks its
//    control about every kChunkMs however heavy the scene.
// An estimate, not a promise: fitted on measured frames to err as often low
// as high (GlCostConstants.h); the refusal's factor and floor keep an
// ordinary scene far from refused, and the chunks bound a scene it underrates.
#include "Admission.h"
#include "Limits.h"
#include "Planner.h"
#include "RenderControl.h"
#include "Scene.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <string>
#include <vector>

namespace phongd {

// The GL work of a frame or of one object in it, counted: what the cost
// model's constants (GlCostConstants.h) price, and what bench/cost_fit.py
// fits them on. Evaluations count an area light's samples.
struct GlWork {
    double frames = 0.0;
    double pixels = 0.0;  // the image's: cleared, resolved, read back
    double draws = 0.0;   // objects drawn
    double fragments = 0.0;
    double fragmentLightEvaluations = 0.0;  // Phong: fragments × light evaluations
    // Phong: light evaluations in the fragments triangles' edges add.
    // llvmpipe shades whole 2×2 quads, so each triangle that covers pixels
    // shades more than it covers: a sphere's Phong frame at level 128 costs
    // some 3 to 4 times its level-4 one under a 64-point light, on the same pixels.
    double triangleLightEvaluations = 0.0;
    double triangles = 0.0;
    double vertices = 0.0;                // vertex shader runs
    double vertexLightEvaluations = 0.0;  // flat and Gouraud: vertices × light evaluations
    GlWork& operator+=(const GlWork& other);
};

// The nanoseconds the constants give `work` (parts and textures aside).
double glWorkNs(const GlWork& work);

// Work predicted for one frame. GL figures are one worker's wall time on
// llvmpipe; the reference figure is for `threads` cores.
struct CostEstimate {
    double pixels = 0.0;
    double fragments = 0.0;      // rasterised pixel-layers: pixels × overdraw, MSAA not counted
    double lightEvaluations = 0.0;  // per lit point: point, directional, spot lights count 1, an area light its samples
    long long triangles = 0;
    GlWork work;  // what glMs prices, parts and textures aside

    double glFragmentMs = 0.0;
    double glVertexMs = 0.0;
    double glPartMs = 0.0;           // meshes' parts and textures: draw calls, uploads, sampling
    double glMs = 0.0;               // fragment + vertex + parts + readback
    std::vector<double> objectGlMs;  // per scene object, 0 where not drawn
    std::vector<double> objectVertexMs;
    std::string glPointer;  // what dominates the GL cost: "/image", "/lights/3/samples", "/objects/2"

    double referenceMs = 0.0;
    std::string referencePointer;  // "/image" or "/render/reference_samples"
};

// The reference's part, as renderReference takes it (reference/ReferenceRenderer.h).
inline PredictedWork referenceWork(const CostEstimate& cost) { return {cost.referenceMs, cost.referencePointer}; }

struct FrameAnalysis;

// The plan's methods, levels and area samples priced from the frame's
// analysis (FrameAnalysis.h), which the plan was made from. Objects wholly
// outside the view cost nothing. The reference's threads (0: every core) and
// rays a pixel per axis (0: the scene's render.reference_samples).
CostEstimate estimateCost(const Scene& scene, const FrameAnalysis& analysis, const ScenePlan& plan,
                          int referenceThreads = 0, int referenceSamples = 0);
// The same for a scene alone, analysed and planned here with these limits:
// for tools and tests; a frame being drawn has its PlannedFrame's.
CostEstimate estimateCost(const Scene& scene, const Limits& limits, int referenceThreads = 0,
                          int referenceSamples = 0);

// The points at which scene light `index` is evaluated for each lit point:
// an area light's planned samples, 1 for any other light.
int lightEvaluations(const Light& light, std::size_t index, const ScenePlan& plan);

// One object's GL milliseconds: its triangles set up and lit per vertex
// (flat, Gouraud) and its pixels shaded (per light where Phong), with its
// parts and textures; `lightEvaluations` counts an area light's samples. The
// planner prices its choices with it, estimateCost sums it.
struct ObjectCost {
    GlWork work;
    double vertexMs = 0.0;
    double totalMs = 0.0;  // vertex, fragment, parts
    double partMs = 0.0;
    double fragmentMs = 0.0;
};
ObjectCost objectGlCost(const Object& object, double pixels, ShadingMethod method, long long triangles,
                        double lightEvaluations);
// The work objectGlCost prices, parts and textures aside.
GlWork objectGlWork(double pixels, ShadingMethod method, long long triangles, double lightEvaluations);

// Pixels the object may cover, each layer counted: from its bounding
// sphere's projection (the whole image where the camera is in it or near),
// and for a mesh from its triangles' own areas on screen where those say more.
double projectedPixels(const Object& object, const BoundingSphere& bound, const Camera& camera,
                       const ViewTransform& transform, int width, int height);

}  // namespace phongd
