#include "SceneComparison.h"

namespace phongd {

Comparison compareWithReference(GLRenderer& renderer, const Scene& scene,
                                const RenderControl& control) {
    Comparison comparison;
    comparison.method = scene.render.shading;
    FrameTimings timings;
    comparison.methodImage = renderer.render(scene, Readback::Float, &timings, control);
    comparison.methodMs = timings.drawMs + timings.readbackMs;
    ReferenceFrame reference = renderReference(scene, 0, 0, control);
    comparison.referenceMs = reference.renderMs;
    const std::vector<bool> silhouette = reference.silhouetteMask();
    comparison.all = compareImages(comparison.methodImage, reference.image);
    comparison.interior = compareImages(comparison.methodImage, reference.image, &silhouette);
    comparison.referenceImage = std::move(reference.image);
    return comparison;
}

}  // namespace phongd
