#pragma once
// One case of the "auto keeps its promise" property (docs/error-budget.md):
// a random scene parsed, planned and drawn on GL, rendered by the reference,
// and measured with the interior max `phongd compare` reports
// (measureAgainstReference). Shared by tests/AutoPromiseGLTest.cpp and
// bench/AutoPromiseBench.cpp, so the bench counts what the test asserts.
//
// Thread: the GL renderer's.
#include "GLRenderer.h"
#include "RandomScenes.h"

#include <string>
#include <vector>

namespace phongd::test {

struct PromiseCase {
    RandomScene scene;
    bool parsed = false;
    std::string parseProblem;  // the first problem when the generator made an invalid scene
    bool promised = false;     // the plan raised no "cannot be met" (ScenePlan::withinBudget)
    double predicted = 0.0;    // the plan's predicted interior max
    double measured = 0.0;     // the interior max against the reference
    long long interiorPixels = 0;
    long long lightEdgePixels = 0;  // left out beside a light's own discontinuity: seen, lit, not measured
    double referencePeak = 0.0;  // the brightest interior channel of the reference: 0 is a black case
    // The object that measures worst, and what the plan predicted for it.
    int worstObject = -1;
    double worstObjectPredicted = 0.0;
    double worstObjectMeasured = 0.0;
    // An object the plan predicted within the budget that measures over it
    // (-1: none), even where another object's warning made the scene unpromised.
    int objectOverPromise = -1;
    std::vector<double> objectMeasured;  // per /objects/i, its interior max (< 0: none of its pixels measured)
    std::string planHeader;
    double planningMs = 0.0;
    double frameMs = 0.0;      // GL draw + readback
    double referenceMs = 0.0;

    bool brokenPromise() const { return promised && measured > scene.budget; }
    bool falseAlarm() const { return !promised && measured <= scene.budget; }
    // "seed 17: sphere,mesh-quad | spot | 2/255: promised, predicted 0.31/255, measured 4.2/255 at /objects/1 (…)".
    std::string line() const;
};

PromiseCase runPromiseCase(GLRenderer& renderer, const RandomScene& scene);

}  // namespace phongd::test
