#pragma once
// The framebuffers one frame is drawn into: a (multisampled) colour and depth
// pair, and, when multisampled, a single-sample colour buffer it resolves to.
// Kept by the renderer and reused while size, samples and format stay the same.
#include "GLObjects.h"

namespace phongd {

struct RenderTargetFormat {
    int width = 0;
    int height = 0;
    int samples = 1;
    bool floatColor = false;  // RGBA32F instead of RGBA8

    bool operator==(const RenderTargetFormat& o) const {
        return width == o.width && height == o.height && samples == o.samples && floatColor == o.floatColor;
    }
};

class RenderTarget {
public:
    // Allocates on the current context; throws RenderError (OutOfMemory) when
    // the driver cannot.
    RenderTarget(const GLFunctions& gl, RenderTargetFormat format);

    const RenderTargetFormat& format() const { return m_format; }
    // Binds the framebuffer to draw into and sets the viewport.
    void bindForDrawing() const;
    // Resolves samples (if any) and binds the framebuffer to read pixels from.
    void bindForReading() const;

private:
    const GLFunctions& m_gl;
    RenderTargetFormat m_format;
    GLRenderbuffer m_color;
    GLRenderbuffer m_depth;
    GLFramebuffer m_drawFramebuffer;
    GLRenderbuffer m_resolvedColor;
    GLFramebuffer m_resolvedFramebuffer;
};

}  // namespace phongd
