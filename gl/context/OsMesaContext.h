#pragma once
// OSMesa: Mesa's off-screen interface, rendering on the CPU (llvmpipe).
#include "GLContext.h"

#include <array>

// From <GL/osmesa.h>, which is kept out of headers: it pulls in the legacy
// <GL/gl.h>, which clashes with the <GL/glcorearb.h> the renderer uses.
struct osmesa_context;

namespace phongd {

class OsMesaContext final : public GLContext {
public:
    // Makes the context current on the calling thread. Throws ContextError.
    OsMesaContext();
    ~OsMesaContext() override;

    void makeCurrent() override;
    // Unbinds the calling thread's current OSMesa context (switchThreadBackend).
    static void releaseCurrent();
    GLProc procAddress(const char* name) const override;
    std::string description() const override { return "osmesa"; }
    Backend backend() const override { return Backend::OsMesa; }

private:
    osmesa_context* m_context = nullptr;
    // OSMesa needs a colour buffer to be current; phongd draws into FBOs, so one
    // pixel is enough.
    std::array<unsigned char, 4> m_pixel{};
};

}  // namespace phongd
