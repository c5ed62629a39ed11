#include "VerifiedRender.h"

#include "SceneComparison.h"
#include "ReferenceRenderer.h"

#include <algorithm>

namespace phongd {
namespace {

// Each step raises a method, doubles a level or doubles samples, all bounded
// by the limits, so the loop ends; this bound holds it even if a step were to
// raise nothing the next frame draws (a plan that overrode a forced choice).
constexpr int kMaxFrames = 16;

// One step up for each object measured over the budget (all of them when the
// error lies in no object's pixels) — Phong, else twice the level of a
// primitive — and twice the samples of every area light. False when
// nothing could be raised: the limits allow no better frame.
bool escalate(Scene& scene, const Comparison& measured, const Limits& limits) {
    const double budget = scene.render.maxError;
    const ScenePlan& plan = measured.plan;
    bool anyObjectOver = false;
    for (double error : measured.objectInteriorMax) anyObjectOver = anyObjectOver || error > budget;
    bool raised = false;
    for (std::size_t i = 0; i < scene.objects.size() && i < plan.objects.size(); ++i) {
        if (anyObjectOver && measured.objectInteriorMax[i] <= budget) continue;
        const ObjectPlan& drawn = plan.objects[i];
        if (!drawn.visible) continue;
        Object& object = scene.objects[i];
        if (drawn.method != ShadingMethod::Phong) {
            object.shading = ShadingMethod::Phong;  // at the level it had: per-fragment lighting first
            object.tessellation = TessellationLevel{drawn.level};
            raised = true;
        } else if (!std::holds_alternative<TriangleMesh>(object.shape) && drawn.level * 2 <= limits.maxTessellationLevel) {
            // (A mesh is its own surface: no level refines it.)
            object.shading = ShadingMethod::Phong;
            object.tessellation = TessellationLevel{drawn.level * 2};
            raised = true;
        }
    }
    // Twice each area light's samples, within the per-light and total limits.
    int total = 0;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) total += plan.areaSamples(i);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        auto* area = std::get_if<AreaLight>(&scene.lights[i]);
        if (!area) continue;
        const int now = plan.areaSamples(i);
        const int more = std::min({now * 2, limits.maxAreaLightSamples, now + limits.maxAreaSamplesTotal - total});
        if (more > now) {
            area->samples = more;
            total += more - now;
            raised = true;
        } else {
            area->samples = now;
        }
    }
    return raised;
}

}  // namespace

VerifiedFrame renderVerified(GLRenderer& renderer, const Scene& scene, const Limits& limits, int referenceThreads,
                             const RenderControl& control) {
    VerifiedFrame result;
    // The budget changes nothing the reference draws: one frame for every step.
    const ReferenceFrame reference = renderReference(scene, 0, referenceThreads, control,
                                                     referenceWork(estimateCost(scene, limits, referenceThreads)));
    result.referenceMs = reference.renderMs;
    Scene current = scene;
    for (;;) {
        Comparison comparison = renderMethodForComparison(renderer, current, control);
        measureAgainstReference(comparison, reference);
        ++result.frames;
        result.glMs += comparison.methodMs;
        result.measuredError = comparison.interior.maxError;
        result.met = result.measuredError <= scene.render.maxError;
        result.plan = std::move(comparison.plan);
        result.image = std::move(comparison.methodImage);
        if (result.met || result.frames >= kMaxFrames) break;
        comparison.plan = result.plan;  // escalate reads the frame's plan
        if (!escalate(current, comparison, limits)) break;
    }
    return result;
}

}  // namespace phongd
