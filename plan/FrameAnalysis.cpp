#include "FrameAnalysis.h"

#include "Milliseconds.h"

#include <chrono>

namespace phongd {

FrameAnalysis analyseFrame(const Scene& scene, const Limits& limits) {
    FrameAnalysis analysis;
    analysis.limits = limits;
    analysis.view = makeViewTransform(scene.camera, scene.image.width, scene.image.height);
    analysis.objects.reserve(scene.objects.size());
    for (const Object& object : scene.objects) {
        ObjectAnalysis entry;
        entry.bound = worldBoundingSphere(object);
        entry.visible = analysis.view.mayBeVisible(entry.bound.center, entry.bound.radius);
        if (entry.visible) {
            entry.pixels = projectedPixels(object, entry.bound, scene.camera, analysis.view, scene.image.width,
                                           scene.image.height);
        }
        entry.view = describeObject(scene, object, analysis.view, entry.bound, limits.maxTessellationLevel);
        analysis.objects.push_back(std::move(entry));
    }
    // Then the pairs of objects whose surfaces cross, which each object's
    // description alone cannot see.
    std::vector<CrossingObject> crossing;
    crossing.reserve(analysis.objects.size());
    for (const ObjectAnalysis& entry : analysis.objects) {
        crossing.push_back({entry.bound, entry.visible, brightestShading(entry.view)});
    }
    std::vector<std::vector<SurfaceCrossing>> found = surfaceCrossings(scene, analysis.view, crossing);
    for (std::size_t o = 0; o < found.size(); ++o) analysis.objects[o].view.crossings = std::move(found[o]);
    return analysis;
}

PlannedFrame planFrame(const Scene& scene, const Limits& limits) {
    const auto start = std::chrono::steady_clock::now();
    PlannedFrame frame;
    frame.analysis = analyseFrame(scene, limits);
    frame.plan = planScene(scene, frame.analysis);
    frame.cost = estimateCost(scene, frame.analysis, frame.plan);
    // The plan's time is the whole of it: the analysis, the choices, their cost.
    frame.plan.planningMs = millisecondsBetween(start, std::chrono::steady_clock::now());
    return frame;
}

}  // namespace phongd
