#include "PlanText.h"

#include "PlanJson.h"
#include "SceneParser.h"

#include <cstdarg>
#include <cstdio>
#include <iterator>
#include <variant>

namespace phongd {

namespace {

// The scene's "type" for each alternative of Shape, in its order (Scene.h).
const char* const kShapeNames[] = {"sphere", "plane", "box", "cylinder", "torus", "mesh"};
static_assert(std::size(kShapeNames) == std::variant_size_v<Shape>, "one name per shape");

__attribute__((format(printf, 1, 2))) std::string format(const char* pattern, ...) {
    char text[256];
    va_list values;
    va_start(values, pattern);
    std::vsnprintf(text, sizeof text, pattern, values);
    va_end(values);
    return text;
}

}  // namespace

std::string planSummary(const ScenePlan& plan) {
    int drawn = 0;
    for (const ObjectPlan& object : plan.objects) drawn += object.visible ? 1 : 0;
    const int hidden = int(plan.objects.size()) - drawn;
    std::string line = format("max_error %.3g, predicted %.3g%s, %d object%s drawn", plan.budget, plan.predictedError,
                              plan.withinBudget ? "" : " (over budget)", drawn, drawn == 1 ? "" : "s");
    if (hidden > 0) line += format(" (%d outside the view)", hidden);
    if (!plan.areaLights.empty()) line += format(", %d area light%s", int(plan.areaLights.size()),
                                                 plan.areaLights.size() == 1 ? "" : "s");
    return line + format(", predicted cost %.3g ms", plan.predictedCostMs);
}

std::vector<std::string> planWarningLines(const ScenePlan& plan) {
    std::vector<std::string> lines;
    if (const std::string budget = budgetWarning(plan); !budget.empty()) lines.push_back(budget);
    lines.insert(lines.end(), plan.warnings.begin(), plan.warnings.end());
    if (!plan.depthWarning.empty()) lines.push_back(plan.depthWarning);
    return lines;
}

std::vector<std::string> planDetailLines(const Scene& scene, const ScenePlan& plan) {
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < plan.objects.size(); ++i) {
        const ObjectPlan& o = plan.objects[i];
        const char* type = i < scene.objects.size() ? kShapeNames[scene.objects[i].shape.index()] : "object";
        if (!o.visible) {
            lines.push_back(format("object %zu (%s): outside the view, not drawn", i, type));
            continue;
        }
        lines.push_back(format("object %zu (%s): %s%s, level %d%s, predicted %.3g (area lights %.3g), cost %.3g ms", i,
                               type, toString(o.method), o.methodChosen ? " (chosen)" : "", o.level,
                               o.levelChosen ? " (chosen)" : "", o.predictedError, o.areaLightError,
                               o.predictedCostMs));
    }
    for (const AreaLightPlan& a : plan.areaLights) {
        lines.push_back(format("light %d (area): %d samples%s, predicted %.3g", a.light, a.samples,
                               a.chosen ? " (chosen)" : "", a.predictedError));
    }
    return lines;
}

std::string planText(const Scene& scene, const ScenePlan& plan) {
    std::string text = "plan: " + planSummary(plan) + "\n";
    for (const std::string& line : planDetailLines(scene, plan)) text += "  " + line + "\n";
    for (const std::string& line : planWarningLines(plan)) text += "warning: " + line + "\n";
    return text;
}

}  // namespace phongd
