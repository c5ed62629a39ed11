#pragma once
// A scene rendered with its GL method and with the reference, and how far
// apart the two are: over every pixel, and over interior pixels only (not
// within one pixel of a silhouette in the reference, where coverage decides).
#include "GLRenderer.h"
#include "ImageCompare.h"
#include "reference/ReferenceRenderer.h"

namespace phongd {

struct Comparison {
    ShadingMethod method = ShadingMethod::Phong;
    CompareMetrics all;
    CompareMetrics interior;
    double methodMs = 0.0;     // draw + readback
    double referenceMs = 0.0;
    Image methodImage;         // float
    Image referenceImage;      // float
};

// scene.render.shading must be a GL method (not Reference). Thread: the GL
// renderer's; the reference runs on every core meanwhile blocking this thread.
Comparison compareWithReference(GLRenderer& renderer, const Scene& scene,
                                const RenderControl& control = {});

}  // namespace phongd
