#pragma once
// The error budget: for every "auto" in a scene — an object's method, its
// tessellation level, an area light's samples — the cheapest choice whose
// predicted interior error (ErrorModel.h) keeps the image within
// render.max_error. Fixed choices are kept, and predicted too, so a plan says
// how far every object is expected to be from the reference.
//
// Decided from the scene alone, in well under a millisecond for ordinary
// scenes; no GL, no rendering. Thread: any.
#include "ErrorModel.h"
#include "Limits.h"
#include "Scene.h"

#include <string>
#include <vector>

namespace phongd {

struct ObjectPlan {
    ShadingMethod method = ShadingMethod::Phong;  // flat, Gouraud or Phong
    int level = 1;
    bool visible = true;        // false: outside the view, not drawn
    bool methodChosen = false;  // the planner's (the scene said "auto")
    bool levelChosen = false;
    double predictedError = 0.0;  // the object's own, plus the area lights' at it
    double areaLightError = 0.0;  // the area lights' part of it
    double predictedCostMs = 0.0;
    ErrorTerms sizes;  // the model's terms with unit constants, for calibration
};

struct AreaLightPlan {
    int light = 0;  // index into scene.lights
    int samples = 1;
    bool chosen = false;
    double predictedError = 0.0;  // the worst at any visible object
};

struct ScenePlan {
    double budget = 0.0;  // render.max_error
    std::vector<ObjectPlan> objects;  // one per scene object, in order
    std::vector<AreaLightPlan> areaLights;
    double predictedError = 0.0;  // the worst object's
    double predictedCostMs = 0.0;
    bool withinBudget = true;     // false: the limits allow no plan that meets max_error
    std::string overBudgetPointer;  // the first object over it, as a JSON Pointer
    int overBudgetObject = -1;      // its index
    // Risks in what the scene forced, one line each (Phongd-Warning): e.g. a
    // highlight narrower than a triangle under forced flat or Gouraud shading.
    std::vector<std::string> warnings;
    double planningMs = 0.0;
    // Set by the GL renderer, which knows its depth buffer (DepthRisk.h); empty: none.
    std::string depthWarning;

    // The plan in one line for an HTTP header: "max_error=…; predicted=…;
    // objects=phong/32,gouraud/64,…; area=128,…" (an object outside the view is "-").
    std::string header() const;
    // Samples for scene light i: the plan's for an area light, else 0.
    int areaSamples(std::size_t light) const;
};

struct FrameAnalysis;

// From the frame's analysis (FrameAnalysis.h), with its limits.
ScenePlan planScene(const Scene& scene, const FrameAnalysis& analysis);
// The scene analysed here with these limits first: for tools and tests.
ScenePlan planScene(const Scene& scene, const Limits& limits);

}  // namespace phongd
