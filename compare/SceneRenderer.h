#pragma once
// "Render a Scene" with whichever method it names: the GL renderer for flat,
// Gouraud and Phong shading, the reference ray caster for "reference". The
// one entry point the CLI and the render workers call.
//
// Thread: as GLRenderer (the thread that constructs it owns its context).
#include "GLRenderer.h"
#include "VerifiedRender.h"
#include "ReferenceRenderer.h"

#include <cstdio>
#include <optional>
#include <string>

namespace phongd {

class SceneRenderer {
public:
    SceneRenderer(const ContextOptions& options, const Limits& limits, const GLRendererOptions& rendererOptions = {})
        : m_gl(options, limits, rendererOptions), m_limits(limits) {}

    // A reference frame is float; timings->drawMs is then its ray-casting time.
    // The control stops a render at its deadline or when it is cancelled.
    // With render.verify the frame is checked against the reference and
    // escalated (VerifiedRender.h); the image is then float, and
    // lastVerifiedHeader() says what was measured.
    Image render(const Scene& scene, Readback readback = Readback::ForOutput, FrameTimings* timings = nullptr,
                 const RenderControl& control = {}) {
        m_lastVerifiedHeader.clear();
        if (scene.render.verify && scene.render.shading != ShadingMethod::Reference) {
            VerifiedFrame frame = renderVerified(m_gl, scene, m_limits, 0, control);
            if (timings) *timings = FrameTimings{frame.glMs + frame.referenceMs, 0.0};
            m_lastVerifiedHeader = verifiedHeader(frame, scene.render.maxError);
            return std::move(frame.image);
        }
        if (scene.render.shading != ShadingMethod::Reference) return m_gl.render(scene, readback, timings, control);
        ReferenceFrame frame = renderReference(scene, 0, 0, control, referenceWork(estimateCost(scene, m_limits)));
        if (timings) *timings = FrameTimings{frame.renderMs, 0.0};
        return std::move(frame.image);
    }

    GLRenderer& gl() { return m_gl; }
    // The Phongd-Verified-Error line of the last render with render.verify: "measured=…; max_error=…;
    // met=true|false; frames=N; reference_ms=…"; empty after any other render.
    const std::string& lastVerifiedHeader() const { return m_lastVerifiedHeader; }
    const GLInfo& info() const { return m_gl.info(); }

private:
    GLRenderer m_gl;
    Limits m_limits;
    std::string m_lastVerifiedHeader;
};

}  // namespace phongd
