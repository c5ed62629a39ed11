#include "VerifiedRender.h"

#include "SceneComparison.h"
#include "ReferenceRenderer.h"
#include "Admission.h"
#include "CostEstimate.h"

#include <algorithm>
#include <cstdio>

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

std::string verifiedHeader(const VerifiedFrame& frame, double maxError) {
    char header[160];
    std::snprintf(header, sizeof header, "measured=%.3g; max_error=%.3g; met=%s; frames=%d; reference_ms=%.1f",
                  frame.measuredError, maxError, frame.met ? "true" : "false", frame.frames, frame.referenceMs);
    return header;
}

ReferenceFrame renderVerifyingReference(const Scene& scene, const Limits& limits, int referenceThreads,
                                        const RenderControl& control) {
    // What is admitted is the whole first round: a frame and the reference
    // beside it (escalations are not predicted: the deadline stops them).
    const CostEstimate cost = estimateCost(scene, limits, referenceThreads);
    refuseIfHopeless(cost.glMs + cost.referenceMs, cost.referenceMs > cost.glMs ? cost.referencePointer : cost.glPointer,
                     control, "the verified render");
    // The budget changes nothing the reference draws: one frame for every step.
    return renderReference(scene, 0, referenceThreads, control, referenceWork(cost));
}

VerifiedComparison compareVerified(GLRenderer& renderer, const Scene& scene, const Limits& limits,
                                   const ReferenceFrame& reference, const RenderControl& control) {
    VerifiedComparison result;
    VerifiedFrame& frame = result.frame;
    frame.referenceMs = reference.renderMs;
    Scene current = scene;
    for (;;) {
        Comparison comparison = renderMethodForComparison(renderer, current, control);
        measureAgainstReference(comparison, reference);
        ++frame.frames;
        frame.glMs += comparison.methodMs;
        frame.measuredError = comparison.interior.maxError;
        frame.met = frame.measuredError <= scene.render.maxError;
        frame.plan = comparison.plan;
        result.comparison = std::move(comparison);
        if (frame.met || frame.frames >= kMaxFrames) break;
        if (!escalate(current, result.comparison, limits)) break;  // escalate reads the frame's plan
    }
    return result;
}

VerifiedComparison compareVerified(GLRenderer& renderer, const Scene& scene, const Limits& limits, int referenceThreads,
                                   const RenderControl& control) {
    return compareVerified(renderer, scene, limits, renderVerifyingReference(scene, limits, referenceThreads, control),
                           control);
}

VerifiedFrame renderVerified(GLRenderer& renderer, const Scene& scene, const Limits& limits, int referenceThreads,
                             const RenderControl& control) {
    VerifiedComparison verified = compareVerified(renderer, scene, limits, referenceThreads, control);
    verified.frame.image = std::move(verified.comparison.methodImage);
    return std::move(verified.frame);
}

}  // namespace phongd
