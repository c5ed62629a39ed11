#pragma once
// An offscreen OpenGL 3.3 core context, behind one small interface so that the
// renderer runs unchanged on EGL (a GPU, or Mesa's llvmpipe) and on OSMesa.
//
// Contract, for every implementation:
// - Thread: a context is current on at most one thread. makeCurrent() binds it
//   to the calling thread; all GL work through procAddress() pointers happens
//   on that thread until another thread calls makeCurrent().
// - GL state: the context has no default framebuffer worth drawing into; the
//   renderer draws into framebuffer objects it owns.
// - Ownership: the context owns its display/device handles and releases them
//   in its destructor, which must run on a thread where nothing else uses it.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace phongd {

enum class Backend { Auto, Egl, OsMesa };

using GLProc = void (*)();

class GLContext {
public:
    virtual ~GLContext() = default;
    GLContext(const GLContext&) = delete;
    GLContext& operator=(const GLContext&) = delete;

    virtual void makeCurrent() = 0;
    // The backend's GetProcAddress: every GL entry point phongd calls comes from here.
    virtual GLProc procAddress(const char* name) const = 0;
    // "egl (device 0: EGL_MESA_device_software)", "osmesa", …
    virtual std::string description() const = 0;
    virtual Backend backend() const = 0;

protected:
    GLContext() = default;
};

struct ContextOptions {
    Backend backend = Backend::Auto;
    std::optional<int> eglDevice;  // index into eglQueryDevicesEXT; default: the first that works
};

class ContextError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Records which backend's context the calling thread binds next (Auto: none),
// first unbinding the other backend's where the thread last bound one: each
// makeCurrent() calls it before it binds.
// EGL and OSMesa keep their own records of a thread's current context, but
// both bind theirs in the one GL dispatch of Mesa's libglapi, and neither sees
// the other's. Without the unbind, an OSMesa context bound over an EGL one
// leaves EGL's record pointing at the EGL context, and eglMakeCurrent of that
// context, taken as already current, leaves the dispatch as it is: the EGL
// renderer's calls then land in the OSMesa context (GL error 0x0502,
// GL_INVALID_OPERATION, on names it never made; BackendSwitchGLTest). Nor can a backend ask
// its own library what is current: OSMesaGetCurrentContext reads the shared
// dispatch, and answers for an EGL context too.
void switchThreadBackend(Backend next);
// Unbinds `backend`'s context where it is what the calling thread bound last
// (each destructor calls it); a context of the other backend bound since is
// left bound.
void releaseThreadBackend(Backend backend);

// Auto tries EGL, then OSMesa. Throws ContextError when no backend can make a
// GL 3.3 core context; the message says what each one answered.
std::unique_ptr<GLContext> createContext(const ContextOptions& options);

const char* toString(Backend backend);
std::optional<Backend> parseBackend(const std::string& name);

}  // namespace phongd
