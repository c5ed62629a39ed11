#include "OsMesaContext.h"

#include <GL/osmesa.h>

namespace phongd {

OsMesaContext::OsMesaContext() {
    const int attributes[] = {
        OSMESA_FORMAT, OSMESA_RGBA,
        OSMESA_DEPTH_BITS, 0,  // the FBOs carry their own depth buffers
        OSMESA_PROFILE, OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 3,
        OSMESA_CONTEXT_MINOR_VERSION, 3,
        0};
    m_context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!m_context) throw ContextError("OSMesa: OSMesaCreateContextAttribs (OpenGL 3.3 core) failed");
    makeCurrent();
}

OsMesaContext::~OsMesaContext() {
    releaseThreadBackend(Backend::OsMesa);
    OSMesaDestroyContext(m_context);
}

void OsMesaContext::makeCurrent() {
    switchThreadBackend(Backend::OsMesa);
    if (!OSMesaMakeCurrent(m_context, m_pixel.data(), GL_UNSIGNED_BYTE, 1, 1)) {
        throw ContextError("OSMesa: OSMesaMakeCurrent failed");
    }
}

void OsMesaContext::releaseCurrent() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

GLProc OsMesaContext::procAddress(const char* name) const {
    return reinterpret_cast<GLProc>(OSMesaGetProcAddress(name));
}

}  // namespace phongd
