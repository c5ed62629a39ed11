#pragma once
// One frame's facts, worked out once per request with the limits of whoever
// draws it: the view, and per object its bound, whether it can be seen, the
// pixels it may cover, and the error model's description of it (for a mesh,
// a summary of its triangles). The planner (Planner.h) chooses from it, the
// cost estimate (CostEstimate.h) prices the plan from it, and the GL path,
// the comparison's admission and the reference's chunking all use the same
// one (PlannedFrame below), so a frame is never costed on a plan it will not
// draw.
//
// Plain data, built from the scene alone: no GL. Thread: any.
#include "CostEstimate.h"
#include "ErrorModel.h"
#include "Limits.h"
#include "Planner.h"
#include "Scene.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <vector>

namespace phongd {

struct ObjectAnalysis {
    BoundingSphere bound;
    bool visible = false;  // false: wholly outside the view volume, not drawn
    double pixels = 0.0;   // the fragments it may cover, each layer counted (CostEstimate.h)
    ObjectAtView view;     // as the error model sees it, with unplanned area-light samples
};

struct FrameAnalysis {
    Limits limits;
    ViewTransform view;
    std::vector<ObjectAnalysis> objects;  // one per scene object, in order
};

FrameAnalysis analyseFrame(const Scene& scene, const Limits& limits);

// A frame ready to draw: its analysis, the plan made from it, and that plan's
// cost (the reference's part for every core and the scene's own samples).
struct PlannedFrame {
    FrameAnalysis analysis;
    ScenePlan plan;
    CostEstimate cost;
};

PlannedFrame planFrame(const Scene& scene, const Limits& limits);

}  // namespace phongd
