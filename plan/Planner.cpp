#include "Planner.h"

#include "CostEstimate.h"
#include "ErrorModel.h"
#include "FrameAnalysis.h"
#include "Milliseconds.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace phongd {

namespace {

// Levels tried from the coarsest that keeps the silhouette up to the limit:
// each about 19 % finer than the last (the error of a curved surface falls
// as 1/level², so by 1.4× a step).
std::vector<int> levelLadder(int coarsest, int finest) {
    std::vector<int> levels;
    for (double level = std::max(coarsest, 1); level <= finest; level *= 1.19) {
        const int l = static_cast<int>(std::ceil(level));
        if (levels.empty() || l > levels.back()) levels.push_back(l);
    }
    if (levels.empty() || levels.back() < finest) levels.push_back(std::max(finest, 1));
    return levels;
}

// Area lights get half the budget between them when any is "auto"; the
// objects what is left at each.
constexpr double kAreaShare = 0.5;
// The fewest points an auto area light gets: the model's M^-0.79 law was
// measured over 4 … 256 points, and below 4 the sampling error of a near or
// large light is far above it (one point is a point light at its centre).
constexpr int kFewestAutoSamples = 4;

const char* methodName(ShadingMethod method) {
    switch (method) {
    case ShadingMethod::Flat: return "flat";
    case ShadingMethod::Gouraud: return "gouraud";
    default: return "phong";
    }
}

// Where the scene forced flat or Gouraud shading, or the level they draw at,
// and a highlight is narrower than a triangle: it may fall between the
// vertices and be lost, which the error model's smooth terms do not foresee.
void warnAboutHighlight(ScenePlan& plan, const ObjectAtView& view, const Object& object, const ObjectPlan& entry,
                        std::size_t index) {
    const HighlightResolution resolution = highlightResolution(view, object, entry.level);
    if (!resolution.belowResolution()) return;
    const bool planar = view.form == ObjectAtView::Form::Planar;
    char text[300];
    std::snprintf(text, sizeof text,
                  "highlight narrower than a triangle at /objects/%zu: %s at level %d spans %.3g %s per triangle, "
                  "the highlight (shininess %.4g) %.3g; it may be lost between the vertices (phong shading or a "
                  "finer level keeps it)",
                  index, methodName(entry.method), entry.level, resolution.triangleSpan,
                  planar ? "world units" : "rad of normal", view.shininess, resolution.highlightWidth);
    plan.warnings.push_back(text);
}

// Every area light's predicted error at an object, each at the samples
// `planned` gives it.
double areaLightsErrorAt(const Scene& planned, const Object& object) {
    double error = 0.0;
    for (const Light& light : planned.lights) {
        if (auto area = std::get_if<AreaLight>(&light)) error += predictAreaLightError(planned, *area, *area->samples, object);
    }
    return error;
}

// One area light's largest predicted error over the visible objects.
double worstAreaLightError(const Scene& scene, const AreaLight& light, int samples, const FrameAnalysis& analysis) {
    double worst = 0.0;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        if (analysis.objects[o].visible) worst = std::max(worst, predictAreaLightError(scene, light, samples, scene.objects[o]));
    }
    return worst;
}

// Every light is evaluated once a lit point, an area light at each of its planned samples.
double lightEvaluationsOf(const Scene& scene, const ScenePlan& plan) {
    double evaluations = 0.0;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) evaluations += lightEvaluations(scene.lights[i], i, plan);
    return evaluations;
}

// The area lights were given half the budget before the objects were
// planned; where the objects took less than the other half, each auto area
// light is halved while every visible object, its own predicted error kept,
// stays within the budget with all the area lights' errors at it. Fewer
// points are cheaper for every method, and no object's choice changes.
void returnUnusedBudgetToAreaLights(const Scene& scene, const FrameAnalysis& analysis, ScenePlan& plan) {
    const bool anyChosen = std::any_of(plan.areaLights.begin(), plan.areaLights.end(),
                                       [](const AreaLightPlan& area) { return area.chosen; });
    if (!plan.withinBudget || !anyChosen) return;
    Scene planned = scene;
    for (const AreaLightPlan& area : plan.areaLights) std::get<AreaLight>(planned.lights[area.light]).samples = area.samples;
    auto withinBudget = [&] {
        for (std::size_t o = 0; o < scene.objects.size(); ++o) {
            if (!analysis.objects[o].visible) continue;
            const double error = plan.objects[o].predictedError - plan.objects[o].areaLightError +
                                 areaLightsErrorAt(planned, scene.objects[o]);
            if (error > plan.budget) return false;
        }
        return true;
    };
    for (bool halved = true; halved;) {
        halved = false;
        for (AreaLightPlan& area : plan.areaLights) {
            auto& light = std::get<AreaLight>(planned.lights[area.light]);
            if (!area.chosen || *light.samples / 2 < kFewestAutoSamples) continue;
            light.samples = *light.samples / 2;
            if (withinBudget()) {
                halved = true;
            } else {
                light.samples = *light.samples * 2;
            }
        }
    }
    // The plan's errors and costs at the samples kept.
    for (AreaLightPlan& area : plan.areaLights) {
        const AreaLight& light = std::get<AreaLight>(planned.lights[area.light]);
        area.samples = *light.samples;
        area.predictedError = worstAreaLightError(planned, light, area.samples, analysis);
    }
    const double evaluations = lightEvaluationsOf(scene, plan);
    plan.predictedError = 0.0;
    plan.predictedCostMs = 0.0;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        ObjectPlan& entry = plan.objects[o];
        if (!analysis.objects[o].visible) continue;
        const double areaError = areaLightsErrorAt(planned, scene.objects[o]);
        entry.predictedError += areaError - entry.areaLightError;
        entry.areaLightError = areaError;
        entry.predictedCostMs = objectGlCost(scene.objects[o], analysis.objects[o].pixels, entry.method,
                                             triangleCount(scene.objects[o].shape, entry.level), evaluations)
                                    .totalMs;
        plan.predictedCostMs += entry.predictedCostMs;
        plan.predictedError = std::max(plan.predictedError, entry.predictedError);
    }
}

}  // namespace

int ScenePlan::areaSamples(std::size_t light) const {
    for (const AreaLightPlan& area : areaLights) {
        if (static_cast<std::size_t>(area.light) == light) return area.samples;
    }
    return 0;
}

std::string ScenePlan::header() const {
    char number[64];
    std::string text;
    std::snprintf(number, sizeof number, "max_error=%.3g; predicted=%.3g; objects=", budget, predictedError);
    text += number;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (i > 0) text += ',';
        if (!objects[i].visible) {
            text += '-';
            continue;
        }
        std::snprintf(number, sizeof number, "%s/%d", methodName(objects[i].method), objects[i].level);
        text += number;
    }
    if (!areaLights.empty()) {
        text += "; area=";
        for (std::size_t i = 0; i < areaLights.size(); ++i) {
            if (i > 0) text += ',';
            text += std::to_string(areaLights[i].samples);
        }
    }
    return text;
}

ScenePlan planScene(const Scene& scene, const Limits& limits) {
    // The plan's time is the whole of it, the analysis included, as planFrame's.
    const auto start = std::chrono::steady_clock::now();
    ScenePlan plan = planScene(scene, analyseFrame(scene, limits));
    plan.planningMs = millisecondsBetween(start, std::chrono::steady_clock::now());
    return plan;
}

ScenePlan planScene(const Scene& scene, const FrameAnalysis& analysis) {
    const auto start = std::chrono::steady_clock::now();
    const Limits& limits = analysis.limits;
    ScenePlan plan;
    plan.budget = scene.render.maxError;

    int visibleObjects = 0;
    for (const ObjectAnalysis& object : analysis.objects) visibleObjects += object.visible ? 1 : 0;
    auto viewOf = [&](std::size_t o) -> const ObjectAtView& { return analysis.objects[o].view; };

    // Area lights first: each auto one takes the fewest points that keep it
    // within its share at every visible object, within the limits.
    std::vector<int> autoAreaLights;
    int fixedSamples = 0;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (auto area = std::get_if<AreaLight>(&scene.lights[i])) {
            if (area->samples) fixedSamples += *area->samples;
            else autoAreaLights.push_back(static_cast<int>(i));
        }
    }
    const int sampleLimit = autoAreaLights.empty()
                                ? 0
                                : std::min(limits.maxAreaLightSamples,
                                           (limits.maxAreaSamplesTotal - fixedSamples) / int(autoAreaLights.size()));
    const double areaShare = autoAreaLights.empty() ? 0.0 : plan.budget * kAreaShare / double(autoAreaLights.size());
    Scene planned = scene;  // lights only: the objects' descriptions see the planned samples
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        auto area = std::get_if<AreaLight>(&planned.lights[i]);
        if (!area) continue;
        AreaLightPlan entry;
        entry.light = static_cast<int>(i);
        entry.chosen = !area->samples;
        if (area->samples) {
            entry.samples = *area->samples;
        } else {
            entry.samples = std::max(sampleLimit, 1);
            for (int samples = std::min(kFewestAutoSamples, std::max(sampleLimit, 1)); samples <= sampleLimit; samples *= 2) {
                if (worstAreaLightError(scene, *area, samples, analysis) <= areaShare) {
                    entry.samples = samples;
                    break;
                }
            }
            area->samples = entry.samples;
        }
        entry.predictedError = worstAreaLightError(scene, *area, entry.samples, analysis);
        plan.areaLights.push_back(entry);
    }

    const double evaluations = lightEvaluationsOf(scene, plan);

    // Then each object: the cheapest method and level within what is left.
    const long long triangleShare = limits.maxTriangles / std::max(visibleObjects, 1);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const Object& object = scene.objects[o];
        const ObjectAtView& view = viewOf(o);
        const double pixels = analysis.objects[o].pixels;
        ObjectPlan entry;
        entry.visible = view.visible;
        const double areaError = view.visible ? areaLightsErrorAt(planned, object) : 0.0;

        // What is left after the area lights. Where they take more than
        // their share (their samples at the limit), the object is held to
        // what is left, so that the frame keeps its budget where any plan of
        // the object can; only where they take it all does the object keep
        // its own share, since no accuracy it buys could keep the promise.
        const double left = plan.budget - areaError;
        const double objectTarget = left > 0.0 ? left : plan.budget * (1.0 - kAreaShare);

        const ShadingMethod given = object.shading.value_or(scene.render.shading);
        entry.methodChosen = given == ShadingMethod::Auto;
        std::vector<ShadingMethod> methods;
        if (entry.methodChosen) methods = {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong};
        else methods = {given == ShadingMethod::Reference ? ShadingMethod::Phong : given};

        const TessellationLevel forced = object.tessellation.value_or(scene.render.tessellation);
        entry.levelChosen = !forced;
        std::vector<int> levels;
        if (forced) levels = {*forced};
        else if (view.form == ObjectAtView::Form::Mesh || !view.visible) levels = {1};
        else if (view.form == ObjectAtView::Form::Planar) levels = levelLadder(1, limits.maxTessellationLevel);
        else levels = levelLadder(view.silhouetteLevel, limits.maxTessellationLevel);

        bool found = false;
        double bestCost = 0.0, bestError = 0.0;
        for (ShadingMethod method : methods) {
            for (int level : levels) {
                if (!forced && level > 1 && triangleCount(object.shape, level) > triangleShare) break;
                const double error = predictObjectError(view, object, method, level);
                const double cost =
                    view.visible ? objectGlCost(object, pixels, method, triangleCount(object.shape, level), evaluations).totalMs
                                 : 0.0;
                const bool meets = error <= objectTarget;
                const bool bestMeets = found && bestError <= objectTarget;
                // Prefer meeting the budget; among those the cheapest; else the most accurate.
                const bool better = !found || (meets && (!bestMeets || cost < bestCost)) ||
                                    (!meets && !bestMeets && error < bestError);
                if (better) {
                    found = true;
                    entry.method = method;
                    entry.level = level;
                    bestCost = cost;
                    bestError = error;
                }
                if (meets) break;  // finer levels of this method only cost more
            }
        }
        if (entry.visible && entry.method != ShadingMethod::Phong && (!entry.methodChosen || !entry.levelChosen)) {
            warnAboutHighlight(plan, view, object, entry, o);
        }
        entry.predictedError = bestError + areaError;
        entry.areaLightError = areaError;
        if (entry.visible) entry.sizes = errorTerms(view, object, entry.method, entry.level, false);
        entry.predictedCostMs = bestCost;
        plan.predictedCostMs += bestCost;
        if (entry.visible && entry.predictedError > plan.predictedError) plan.predictedError = entry.predictedError;
        if (entry.visible && entry.predictedError > plan.budget && plan.withinBudget) {
            plan.withinBudget = false;
            plan.overBudgetPointer = "/objects/" + std::to_string(o);
            plan.overBudgetObject = static_cast<int>(o);
        }
        plan.objects.push_back(entry);
    }
    returnUnusedBudgetToAreaLights(scene, analysis, plan);
    plan.planningMs = millisecondsBetween(start, std::chrono::steady_clock::now());
    return plan;
}

}  // namespace phongd
