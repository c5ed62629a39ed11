#pragma once
// EGL: EGL_EXT_platform_device when a device is there (a GPU, or Mesa's
// software device), else EGL_MESA_platform_surfaceless. No window system.
#include "GLContext.h"

#include <EGL/egl.h>

#include <memory>

namespace phongd {

class EglContext final : public GLContext {
public:
    // Makes the context current on the calling thread. Throws ContextError.
    explicit EglContext(std::optional<int> deviceIndex);
    ~EglContext() override;

    void makeCurrent() override;
    // Unbinds the calling thread's current EGL context (switchThreadBackend).
    static void releaseCurrent();
    GLProc procAddress(const char* name) const override;
    std::string description() const override { return m_description; }
    Backend backend() const override { return Backend::Egl; }

private:
    // Each destroyed with its display, also when the constructor throws after
    // making it (the surface before the context: members go in reverse order).
    struct DestroyContext {
        EGLDisplay display;
        void operator()(void* context) const { eglDestroyContext(display, context); }
    };
    struct DestroySurface {
        EGLDisplay display;
        void operator()(void* surface) const { eglDestroySurface(display, surface); }
    };

    EGLDisplay m_display = EGL_NO_DISPLAY;
    std::unique_ptr<void, DestroyContext> m_context{nullptr, DestroyContext{EGL_NO_DISPLAY}};
    // A 1×1 pbuffer, only without surfaceless support.
    std::unique_ptr<void, DestroySurface> m_surface{nullptr, DestroySurface{EGL_NO_DISPLAY}};
    std::string m_description;
};

}  // namespace phongd
