#pragma once
// EGL: EGL_EXT_platform_device when a device is there (a GPU, or Mesa's
// software device), else EGL_MESA_platform_surfaceless. No window system.
#include "GLContext.h"

#include <EGL/egl.h>

namespace phongd {

class EglContext final : public GLContext {
public:
    // Makes the context current on the calling thread. Throws ContextError.
    explicit EglContext(std::optional<int> deviceIndex);
    ~EglContext() override;

    void makeCurrent() override;
    GLProc procAddress(const char* name) const override;
    std::string description() const override { return m_description; }
    Backend backend() const override { return Backend::Egl; }

private:
    EGLDisplay m_display = EGL_NO_DISPLAY;
    EGLContext m_context = EGL_NO_CONTEXT;
    EGLSurface m_surface = EGL_NO_SURFACE;  // a 1×1 pbuffer, only without surfaceless support
    std::string m_description;
};

}  // namespace phongd
