#pragma once
// The oracle (docs/design.md §2): a CPU ray caster in double precision. The same
// camera and pixel centres as the GL path, exact geometry for the analytic
// primitives, exact lighting (§1), N×N supersampling, spread over the cores.
// Needs no GL context; safe to call from any thread.
#include "Admission.h"
#include "Image.h"
#include "Scene.h"

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace phongd {

struct ReferenceFrame {
    Image image;                   // RgbaFloat, rows bottom-up like a GL readback, clamped to [0, 1]
    std::vector<int> objectAtCentre;  // per pixel, rows top-down: the object hit at the centre, −1 for none
    std::vector<glm::vec3> normalAtCentre;  // per pixel, rows top-down: the surface's normal there (zero: none)
    std::vector<int> partAtCentre;  // per pixel, rows top-down: the mesh part hit at the centre (0: one part)
    // The same three for the ring of pixel centres just outside the frame
    // (a row above and below, a column left and right), in ringIndex's order:
    // a silhouette just off the frame is within one pixel of the pixels on
    // its border as much as one inside it.
    std::vector<int> objectBeyondFrame, partBeyondFrame;
    std::vector<glm::vec3> normalBeyondFrame;
    // Where pixel (x, row), one step outside the frame (x = −1 or width, or
    // row = −1 or height), is in the ring; −1 for any other pixel.
    long ringIndex(int x, int row) const;
    // Per pixel, rows top-down: the spot lights whose cone holds the centre's
    // surface point, a bit each (empty: the scene has no spot light).
    std::vector<std::uint64_t> conesAtCentre;
    // Per pixel, rows top-down: the point, directional and spot lights (the
    // first 64 of scene.lights, a bit each) above the surface's horizon at
    // the centre (N·L > 0), and those whose highlight steps from its height
    // to 0 as N·L crosses 0 there (Illumination.h's horizonHighlight).
    // Empty: the scene has no such light.
    std::vector<std::uint64_t> litAtCentre, horizonStepAtCentre;
    double renderMs = 0.0;

    // True where the pixel sees no object at its centre, or one of its 8
    // neighbours (those just outside the frame too) sees another object (or
    // the background), or a surface turned
    // more than 25° from this one (a crease: a box's edge, a cylinder's rim),
    // or another part of the same mesh (a material's edge):
    // coverage, not shading, decides there. The rest is the surfaces' interior.
    std::vector<bool> silhouetteMask() const;
    // True where one of the 8 neighbours is lit by another set of spot cones,
    // or lies across the horizon of a light whose highlight steps there: on
    // a light's own discontinuity, the cone's edge or the terminator under a
    // highlight, where a pixel's centre falls on one side on one path and on
    // the other side on the other (by a float rounding, or by the chord's
    // normal), a whole step apart. Left out of the interior like
    // silhouettes, and counted (docs/error-budget.md).
    std::vector<bool> lightEdgeMask() const;
    // Both: what `phongd compare`'s interior leaves out.
    std::vector<bool> notInteriorMask() const;
};

// samplesPerAxis N gives N×N stratified rays per pixel (scene.render.referenceSamples
// when 0); threads 0 uses every core. Past the control's deadline, or once it
// is cancelled, the render stops between tiles and throws RenderError: a large reference frame can take
// far longer than any GL frame, and must not hold a render worker past it.
//
// The predicted work, where given, is the caller's estimate for these samples
// and threads (referenceWork(estimateCost(...)) on the request's frame,
// plan/CostEstimate.h): it admits the render against the control's deadline
// and sizes its tiles. The reference prices nothing itself, so that it links
// no planner (cmake/LinkRules.cmake). Without one nothing is refused and the
// tiles are the largest: for tools and tests that set no deadline.
ReferenceFrame renderReference(const Scene& scene, int samplesPerAxis = 0, int threads = 0,
                               const RenderControl& control = {}, std::optional<PredictedWork> predicted = {});

}  // namespace phongd
