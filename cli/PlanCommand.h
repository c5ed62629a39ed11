#pragma once
// `phongd plan SCENE.json`: what the planner chooses for the scene's "auto"
// fields, with the predicted error and cost of every object, as JSON (or, with
// --text, as lines for people; PlanText.h). Makes no GL context and renders
// nothing.
#include "Limits.h"

#include <string>

namespace phongd {

struct PlanCommandOptions {
    std::string scenePath;  // "-" reads standard input
    bool text = false;      // lines for people instead of JSON
    Limits limits;  // the limit flags (LimitTable.h), as `phongd serve` takes them
};

// ExitCodes.h: 0 planned, 2 invalid scene, 66 unreadable.
int runPlanCommand(const PlanCommandOptions& options);

}  // namespace phongd
