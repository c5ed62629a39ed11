#include "RenderTarget.h"

#include "RenderError.h"

namespace phongd {

namespace {

void checkComplete(const GLFunctions& gl, const char* which) {
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        checkGLError(gl, which);  // an allocation failure reports itself here
        throw RenderError(RenderError::Kind::Internal, std::string(which) + " framebuffer incomplete");
    }
}

}  // namespace

RenderTarget::RenderTarget(const GLFunctions& gl, RenderTargetFormat format)
    : m_gl(gl), m_format(format), m_color(gl), m_depth(gl), m_drawFramebuffer(gl) {
    const GLenum colorFormat = format.floatColor ? GL_RGBA32F : GL_RGBA8;
    // Samples 1 asks for a plain (non-multisample) buffer: storage with 0 samples.
    const GLsizei samples = format.samples > 1 ? format.samples : 0;
    gl.GetError();  // start from a clean error state: allocation errors are checked below

    gl.BindRenderbuffer(GL_RENDERBUFFER, m_color.id());
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, colorFormat, format.width, format.height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, m_depth.id());
    // Float depth: with reversed-Z its exponent keeps a relative step of 2⁻²³ at
    // every distance (DepthMapping.h); the same 4 bytes a sample as a 24-bit one.
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT32F, format.width, format.height);
    checkGLError(gl, "allocating the frame");
    gl.BindFramebuffer(GL_FRAMEBUFFER, m_drawFramebuffer.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_color.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth.id());
    checkComplete(gl, "draw");

    if (samples > 0) {
        m_resolvedColor = GLRenderbuffer(gl);
        m_resolvedFramebuffer = GLFramebuffer(gl);
        gl.BindRenderbuffer(GL_RENDERBUFFER, m_resolvedColor.id());
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, colorFormat, format.width, format.height);
        checkGLError(gl, "allocating the resolved frame");
        gl.BindFramebuffer(GL_FRAMEBUFFER, m_resolvedFramebuffer.id());
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_resolvedColor.id());
        checkComplete(gl, "resolve");
    }
}

void RenderTarget::bindForDrawing() const {
    m_gl.BindFramebuffer(GL_FRAMEBUFFER, m_drawFramebuffer.id());
    m_gl.Viewport(0, 0, m_format.width, m_format.height);
}

void RenderTarget::bindForReading() const {
    if (m_resolvedFramebuffer) {
        m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_drawFramebuffer.id());
        m_gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolvedFramebuffer.id());
        m_gl.BlitFramebuffer(0, 0, m_format.width, m_format.height, 0, 0, m_format.width, m_format.height,
                             GL_COLOR_BUFFER_BIT, GL_NEAREST);
        m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_resolvedFramebuffer.id());
    } else {
        m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_drawFramebuffer.id());
    }
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
}

}  // namespace phongd
