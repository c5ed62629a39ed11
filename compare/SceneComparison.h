#pragma once
// A scene rendered with its GL method and with the reference, and how far
// apart the two are: over every pixel, and over interior pixels only (not
// within one pixel of a silhouette in the reference, where coverage decides).
#include "GLRenderer.h"
#include "FrameAnalysis.h"
#include "ImageCompare.h"
#include "ReferenceRenderer.h"

#include <memory>

namespace phongd {

struct Comparison {
    ShadingMethod method = ShadingMethod::Phong;
    CompareMetrics all;
    CompareMetrics interior;   // silhouettes and spot cones' edges left out
    // Left out of the interior for a light's own discontinuity alone: a
    // cone's edge, the terminator where a highlight steps.
    long long lightEdgePixels = 0;
    double methodMs = 0.0;     // draw + readback
    double referenceMs = 0.0;
    Image methodImage;         // float
    Image referenceImage;      // float
    ScenePlan plan;            // what the GL frame drew, with its predicted errors
    // The frame both halves use: the GL half draws its plan, the reference
    // is chunked and admitted on its cost. Shared: the halves may run on two threads.
    std::shared_ptr<const PlannedFrame> frame;
    // Per scene object: the interior max error over the pixels whose centre
    // sees it in the reference; -1 where it shows in no interior pixel.
    std::vector<double> objectInteriorMax;
};

// scene.render.shading must be a GL method or "auto" (not Reference). Thread:
// the GL renderer's; the reference runs on every core meanwhile blocking this thread.
Comparison compareWithReference(GLRenderer& renderer, const Scene& scene,
                                const RenderControl& control = {});

// The same in two halves, so that a service can keep its GL thread for the
// short GL frame and cast the reference's rays elsewhere:
// the GL half (methodImage, methodMs, plan, frame), on the renderer's thread,
// of the frame given or else planned with the renderer's limits;
Comparison renderMethodForComparison(GLRenderer& renderer, const Scene& scene, const RenderControl& control = {},
                                     std::shared_ptr<const PlannedFrame> frame = nullptr);
// the reference and the metrics, on any thread, with referenceThreads threads (0: every core).
void completeComparison(Comparison& comparison, const Scene& scene, int referenceThreads,
                        const RenderControl& control = {});
// The metrics against a reference frame already rendered (of the same scene
// and size): for a caller that measures several GL frames against one.
void measureAgainstReference(Comparison& comparison, const ReferenceFrame& reference);

}  // namespace phongd
