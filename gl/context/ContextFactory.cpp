// The one place that knows which backends exist.
#include "EglContext.h"
#include "GLContext.h"
#include "OsMesaContext.h"

namespace phongd {

const char* toString(Backend backend) {
    switch (backend) {
    case Backend::Auto: return "auto";
    case Backend::Egl: return "egl";
    case Backend::OsMesa: return "osmesa";
    }
    return "?";
}

std::optional<Backend> parseBackend(const std::string& name) {
    if (name == "auto") return Backend::Auto;
    if (name == "egl") return Backend::Egl;
    if (name == "osmesa") return Backend::OsMesa;
    return std::nullopt;
}

namespace {
thread_local Backend t_boundBackend = Backend::Auto;
}  // namespace

void switchThreadBackend(Backend next) {
    if (t_boundBackend == Backend::Egl && next != Backend::Egl) EglContext::releaseCurrent();
    if (t_boundBackend == Backend::OsMesa && next != Backend::OsMesa) OsMesaContext::releaseCurrent();
    t_boundBackend = next;
}

void releaseThreadBackend(Backend backend) {
    if (t_boundBackend == backend) switchThreadBackend(Backend::Auto);
}

std::unique_ptr<GLContext> createContext(const ContextOptions& options) {
    switch (options.backend) {
    case Backend::Egl: return std::make_unique<EglContext>(options.eglDevice);
    case Backend::OsMesa: return std::make_unique<OsMesaContext>();
    case Backend::Auto: break;
    }
    try {
        return std::make_unique<EglContext>(options.eglDevice);
    } catch (const ContextError& eglError) {
        try {
            return std::make_unique<OsMesaContext>();
        } catch (const ContextError& osmesaError) {
            throw ContextError(std::string("no OpenGL 3.3 context: ") + eglError.what() + "; " +
                               osmesaError.what());
        }
    }
}

}  // namespace phongd
