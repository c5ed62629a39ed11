#pragma once
// `"render": {"verify": "full"}`: the closed loop of the error budget. The
// frame is drawn as planned, the reference renders the same scene once, and
// the interior max (as /v1/compare measures it) decides: over max_error, the
// objects that measure over it are escalated — Phong shading first, then
// twice the tessellation level — and every area light gets twice its samples,
// until the frame is within the budget or the limits allow no further step
// (at most 16 frames).
//
// Thread: the GL renderer's; the reference runs on `referenceThreads` threads
// (0: every core) meanwhile, blocking this one. The control's deadline covers
// the whole loop.
#include "GLRenderer.h"
#include "Limits.h"
#include "RenderControl.h"
#include "SceneComparison.h"
#include "Scene.h"

#include <string>

namespace phongd {

struct VerifiedFrame {
    Image image;              // float: the last frame drawn, the one within the budget when met
    ScenePlan plan;           // that frame's plan
    double measuredError = 0.0;  // its interior max against the reference
    bool met = false;         // measuredError ≤ max_error
    int frames = 0;           // GL frames drawn: 1 when the plan met the budget as it was
    double glMs = 0.0;        // over every frame: draw + readback
    double referenceMs = 0.0;
};

VerifiedFrame renderVerified(GLRenderer& renderer, const Scene& scene, const Limits& limits, int referenceThreads = 0,
                             const RenderControl& control = {});

// The same loop for `phongd compare`: the last frame's comparison besides
// (its metrics against the reference, both images, its plan with each
// object's measured error), which is what the verified answer would be.
struct VerifiedComparison {
    VerifiedFrame frame;  // frame.image empty: it is comparison.methodImage
    Comparison comparison;
};

// The Phongd-Verified-Error line: "measured=…; max_error=…; met=true|false;
// frames=N; reference_ms=…".
std::string verifiedHeader(const VerifiedFrame& frame, double maxError);

VerifiedComparison compareVerified(GLRenderer& renderer, const Scene& scene, const Limits& limits,
                                   int referenceThreads = 0, const RenderControl& control = {});

// The loop's two halves apart, for a service that casts the reference's rays
// on its own pool and draws the GL frames on a GL worker:
// the reference, on any thread, with `referenceThreads` threads (0: every
// core), refused up front (Admission.h) when the first frame and the
// reference together, priced with these limits, cannot meet the control's
// deadline;
ReferenceFrame renderVerifyingReference(const Scene& scene, const Limits& limits, int referenceThreads,
                                        const RenderControl& control = {});
// then the GL frames, on the renderer's thread, each measured against that
// reference (of this scene), until one meets the budget or the limits say no;
// the control is checked before each frame.
VerifiedComparison compareVerified(GLRenderer& renderer, const Scene& scene, const Limits& limits,
                                   const ReferenceFrame& reference, const RenderControl& control = {});

}  // namespace phongd
