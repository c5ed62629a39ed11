#pragma once
// The planner's choices for people: what `phongd render` and `phongd compare`
// print on stderr (the summary and every warning; with -v each object), and
// what `phongd plan --text` prints. `phongd plan` prints the same as JSON
// (PlanJson.h).
#include "Planner.h"
#include "Scene.h"

#include <string>
#include <vector>

namespace phongd {

// One line: "max_error 0.00196, predicted 0.00112, 1 object drawn, predicted cost 0.8 ms".
std::string planSummary(const ScenePlan& plan);

// Every warning of the plan, one line each: the budget that cannot be met,
// each risk in what the scene forced (a highlight lost between Gouraud's
// vertices, …), the depth buffer's. Empty: none.
std::vector<std::string> planWarningLines(const ScenePlan& plan);

// One line per object ("object 0 (sphere): phong, level 32 (chosen), predicted
// 0.00112") and per area light ("light 1 (area): 64 samples (chosen), …").
std::vector<std::string> planDetailLines(const Scene& scene, const ScenePlan& plan);

// The whole plan as text: the summary, the details, the warnings, each on a line.
std::string planText(const Scene& scene, const ScenePlan& plan);

}  // namespace phongd
