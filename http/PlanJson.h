#pragma once
// The planner's choices as JSON: `phongd plan`, and the "plan" of
// /v1/compare and `phongd compare`.
#include "Planner.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace phongd {

// measured: per object, the interior max error a comparison found (-1: no
// interior pixel), or empty when nothing was measured.
nlohmann::json planJson(const ScenePlan& plan, const std::vector<double>& measured = {});

// The line of a Phongd-Warning header, or of a "warning" field: the plan
// cannot meet max_error within the limits, a forced method or level risks the
// scene (ScenePlan::warnings), or the depth buffer cannot hold it
// (ScenePlan::depthWarning); empty when none of these.
std::string planWarning(const ScenePlan& plan);
// planWarning's part about render.max_error alone.
std::string budgetWarning(const ScenePlan& plan);

}  // namespace phongd
