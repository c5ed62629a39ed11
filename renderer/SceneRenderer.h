#pragma once
// "Render a Scene" with whichever method it names: the GL renderer for flat,
// Gouraud and Phong shading, the reference ray caster for "reference". The
// one entry point the CLI and the render workers call.
//
// Thread: as GLRenderer (the thread that constructs it owns its context).
#include "GLRenderer.h"
#include "reference/ReferenceRenderer.h"

namespace phongd {

class SceneRenderer {
public:
    SceneRenderer(const ContextOptions& options, const Limits& limits, const GLRendererOptions& rendererOptions = {})
        : m_gl(options, limits, rendererOptions) {}

    // A reference frame is float; timings->drawMs is then its ray-casting time.
    // The control stops a render at its deadline or when it is cancelled.
    Image render(const Scene& scene, Readback readback = Readback::ForOutput, FrameTimings* timings = nullptr,
                 const RenderControl& control = {}) {
        if (scene.render.shading != ShadingMethod::Reference) return m_gl.render(scene, readback, timings, control);
        ReferenceFrame frame = renderReference(scene, 0, 0, control);
        if (timings) *timings = FrameTimings{frame.renderMs, 0.0};
        return std::move(frame.image);
    }

    GLRenderer& gl() { return m_gl; }
    const GLInfo& info() const { return m_gl.info(); }

private:
    GLRenderer m_gl;
};

}  // namespace phongd
