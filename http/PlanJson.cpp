#include "PlanJson.h"

#include "SceneParser.h"

#include <cstdio>

namespace phongd {

nlohmann::json planJson(const ScenePlan& plan, const std::vector<double>& measured) {
    nlohmann::json objects = nlohmann::json::array();
    for (std::size_t i = 0; i < plan.objects.size(); ++i) {
        const ObjectPlan& o = plan.objects[i];
        nlohmann::json entry = {{"object", i}, {"visible", o.visible}};
        if (o.visible) {
            entry["method"] = toString(o.method);
            entry["level"] = o.level;
            entry["chosen"] = {{"method", o.methodChosen}, {"level", o.levelChosen}};
            entry["predicted_error"] = o.predictedError;
            entry["predicted_area_light_error"] = o.areaLightError;
            entry["predicted_cost_ms"] = o.predictedCostMs;
            entry["model_sizes"] = {{"chord_diffuse", o.sizes.chordDiffuse}, {"chord_specular", o.sizes.chordSpecular},
                                    {"method_diffuse", o.sizes.methodDiffuse},
                                    {"method_specular", o.sizes.methodSpecular}, {"fixed", o.sizes.fixed}};
            if (i < measured.size()) {
                entry["measured_error"] = measured[i] >= 0.0 ? nlohmann::json(measured[i]) : nlohmann::json(nullptr);
            }
        }
        objects.push_back(std::move(entry));
    }
    nlohmann::json areaLights = nlohmann::json::array();
    for (const AreaLightPlan& a : plan.areaLights) {
        areaLights.push_back({{"light", a.light}, {"samples", a.samples}, {"chosen", a.chosen},
                              {"predicted_error", a.predictedError}});
    }
    nlohmann::json answer = {{"max_error", plan.budget},
                             {"predicted_error", plan.predictedError},
                             {"within_budget", plan.withinBudget},
                             {"predicted_cost_ms", plan.predictedCostMs},
                             {"planning_ms", plan.planningMs},
                             {"objects", std::move(objects)},
                             {"area_lights", std::move(areaLights)}};
    if (const std::string warning = planWarning(plan); !warning.empty()) answer["warning"] = warning;
    return answer;
}

std::string planWarning(const ScenePlan& plan) {
    // One header line: the budget's warning, the forced risks', the depth's, joined.
    std::string warning = budgetWarning(plan);
    const auto add = [&warning](const std::string& line) {
        if (!line.empty()) warning += (warning.empty() ? "" : "; ") + line;
    };
    for (const std::string& line : plan.warnings) add(line);
    add(plan.depthWarning);
    return warning;
}

std::string budgetWarning(const ScenePlan& plan) {
    if (plan.withinBudget) return "";
    char text[300];
    const ObjectPlan* over = plan.overBudgetObject >= 0 && std::size_t(plan.overBudgetObject) < plan.objects.size()
                                 ? &plan.objects[std::size_t(plan.overBudgetObject)]
                                 : nullptr;
    if (!over || (over->methodChosen && over->levelChosen)) {
        // Every choice at that object was the planner's: none within the limits does better.
        std::snprintf(text, sizeof text,
                      "max_error %.3g cannot be met within the limits: predicted %.3g at %s; rendered the best they allow",
                      plan.budget, plan.predictedError, plan.overBudgetPointer.c_str());
        return text;
    }
    // The scene forced the method, the level or both there: name what it forced.
    std::string forced;
    if (!over->methodChosen) forced = toString(over->method);
    if (!over->levelChosen) forced += (forced.empty() ? "level " : " at level ") + std::to_string(over->level);
    std::snprintf(text, sizeof text, "max_error %.3g cannot be met: %s forced at %s predicts %.3g > %.3g", plan.budget,
                  forced.c_str(), plan.overBudgetPointer.c_str(), over->predictedError, plan.budget);
    return text;
}

}  // namespace phongd
