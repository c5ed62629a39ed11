#include "SceneComparison.h"

#include "CostEstimate.h"

#include <algorithm>
#include <cmath>

namespace phongd {

Comparison renderMethodForComparison(GLRenderer& renderer, const Scene& scene, const RenderControl& control,
                                     std::shared_ptr<const PlannedFrame> frame) {
    control.throwIfStopped("the render");
    Comparison comparison;
    comparison.method = scene.render.shading;
    comparison.frame = frame ? std::move(frame) : std::make_shared<const PlannedFrame>(planFrame(scene, renderer.limits()));
    FrameTimings timings;
    comparison.methodImage = renderer.render(scene, *comparison.frame, Readback::Float, &timings, control);
    comparison.methodMs = timings.drawMs + timings.readbackMs;
    comparison.plan = renderer.lastPlan();
    return comparison;
}

void measureAgainstReference(Comparison& comparison, const ReferenceFrame& reference) {
    comparison.referenceMs = reference.renderMs;
    std::vector<bool> silhouette = reference.silhouetteMask();
    const std::vector<bool> lightEdges = reference.lightEdgeMask();
    comparison.lightEdgePixels = 0;
    for (std::size_t i = 0; i < silhouette.size(); ++i) {
        if (lightEdges[i] && !silhouette[i]) {
            silhouette[i] = true;
            ++comparison.lightEdgePixels;
        }
    }
    comparison.all = compareImages(comparison.methodImage, reference.image);
    comparison.interior = compareImages(comparison.methodImage, reference.image, &silhouette);

    // Each object's own interior max: over the pixels whose centre sees it.
    comparison.objectInteriorMax.assign(comparison.plan.objects.size(), -1.0);
    const int w = reference.image.width, h = reference.image.height;
    for (int row = 0; row < h; ++row) {  // objectAtCentre's row 0 is the top; the images' the bottom
        for (int x = 0; x < w; ++x) {
            const std::size_t at = std::size_t(row) * w + x;
            const int object = reference.objectAtCentre[at];
            if (object < 0 || silhouette[at] || std::size_t(object) >= comparison.objectInteriorMax.size()) continue;
            const std::size_t pixel = (std::size_t(h - 1 - row) * w + x) * 4;
            double error = 0.0;
            for (int c = 0; c < 3; ++c) {
                error = std::max(error, double(std::abs(comparison.methodImage.floats[pixel + c] -
                                                        reference.image.floats[pixel + c])));
            }
            double& worst = comparison.objectInteriorMax[std::size_t(object)];
            worst = std::max(worst, error);
        }
    }
    comparison.referenceImage = reference.image;
}

void completeComparison(Comparison& comparison, const Scene& scene, int referenceThreads,
                        const RenderControl& control) {
    if (!comparison.frame) {
        // Priced with the default limits, as the reference priced itself before.
        measureAgainstReference(comparison, renderReference(scene, 0, referenceThreads, control,
                                                            referenceWork(estimateCost(scene, Limits{}, referenceThreads))));
        return;
    }
    const CostEstimate cost = estimateCost(scene, comparison.frame->analysis, comparison.frame->plan, referenceThreads);
    measureAgainstReference(comparison, renderReference(scene, 0, referenceThreads, control, referenceWork(cost)));
}

Comparison compareWithReference(GLRenderer& renderer, const Scene& scene, const RenderControl& control) {
    // Both renders must fit the deadline: refuse before the first when they can't.
    // One frame for both, planned with the renderer's limits: what is admitted is what is drawn.
    auto frame = std::make_shared<const PlannedFrame>(planFrame(scene, renderer.limits()));
    const CostEstimate& cost = frame->cost;
    refuseIfHopeless(cost.glMs + cost.referenceMs, cost.referenceMs > cost.glMs ? cost.referencePointer : cost.glPointer,
                     control, "the comparison");
    Comparison comparison = renderMethodForComparison(renderer, scene, control, std::move(frame));
    completeComparison(comparison, scene, 0, control);
    return comparison;
}

}  // namespace phongd
