#include "AutoPromiseCase.h"

#include "SceneComparison.h"
#include "SceneParser.h"

#include <algorithm>
#include <cstdio>

namespace phongd::test {

std::string PromiseCase::line() const {
    char text[256];
    if (!parsed) return scene.summary() + ": not a valid scene: " + parseProblem;
    std::snprintf(text, sizeof text, ": %s, predicted %.3g/255, measured %.3g/255", promised ? "promised" : "warned",
                  predicted * 255.0, measured * 255.0);
    std::string out = scene.summary() + text;
    if (worstObject >= 0) {
        std::snprintf(text, sizeof text, " at /objects/%d (%s: predicted %.3g/255, measured %.3g/255)", worstObject,
                      scene.objectKinds[std::size_t(worstObject)].c_str(), worstObjectPredicted * 255.0,
                      worstObjectMeasured * 255.0);
        out += text;
    }
    return out + "; plan " + planHeader;
}

PromiseCase runPromiseCase(GLRenderer& renderer, const RandomScene& scene) {
    PromiseCase result;
    result.scene = scene;
    ParseResult parsed = parseScene(scene.json, Limits{});
    if (!parsed.ok()) {
        result.parseProblem = parsed.syntax ? parsed.syntax->message
                                            : parsed.problems.empty() ? "?"
                                                                      : parsed.problems[0].pointer + ": " + parsed.problems[0].detail;
        return result;
    }
    result.parsed = true;
    const Scene& parsedScene = *parsed.scene;
    Comparison comparison = renderMethodForComparison(renderer, parsedScene);
    const ReferenceFrame reference = renderReference(parsedScene);
    measureAgainstReference(comparison, reference);

    const ScenePlan& plan = comparison.plan;
    result.promised = plan.withinBudget;
    result.predicted = plan.predictedError;
    result.measured = comparison.interior.maxError;
    result.interiorPixels = comparison.interior.pixels;
    result.lightEdgePixels = comparison.lightEdgePixels;
    result.planHeader = plan.header();
    result.planningMs = plan.planningMs;
    result.frameMs = comparison.methodMs;
    result.referenceMs = reference.renderMs;

    const std::vector<bool> silhouette = reference.silhouetteMask();
    const Image& image = reference.image;
    for (std::size_t pixel = 0; pixel < std::size_t(image.width) * image.height; ++pixel) {
        const std::size_t row = std::size_t(image.height - 1) - pixel / image.width;  // the mask's rows run top-down
        if (silhouette[row * image.width + pixel % image.width]) continue;
        for (int c = 0; c < 3; ++c) result.referencePeak = std::max(result.referencePeak, double(image.floats[pixel * 4 + c]));
    }
    result.objectMeasured.assign(comparison.objectInteriorMax.begin(), comparison.objectInteriorMax.end());
    for (std::size_t i = 0; i < comparison.objectInteriorMax.size(); ++i) {
        const double measured = comparison.objectInteriorMax[i];
        if (measured < 0.0 || !plan.objects[i].visible) continue;
        if (result.worstObject < 0 || measured > result.worstObjectMeasured) {
            result.worstObject = int(i);
            result.worstObjectMeasured = measured;
            result.worstObjectPredicted = plan.objects[i].predictedError;
        }
        if (result.objectOverPromise < 0 && plan.objects[i].predictedError <= scene.budget && measured > scene.budget) {
            result.objectOverPromise = int(i);
        }
    }
    return result;
}

}  // namespace phongd::test
