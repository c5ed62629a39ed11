#include "GLFunctions.h"

#include "RenderError.h"
#include "context/GLContext.h"

#include <cstdio>

namespace phongd {

GLFunctions::GLFunctions(const GLContext& context) {
#define PHONGD_GL_LOAD(type, name)                                                     \
    name = reinterpret_cast<type>(context.procAddress("gl" #name));                    \
    if (!name) throw ContextError("GL entry point gl" #name " is missing");
    PHONGD_GL_FUNCTIONS(PHONGD_GL_LOAD)
#undef PHONGD_GL_LOAD
}

void checkGLError(const GLFunctions& gl, const char* where) {
    const GLenum error = gl.GetError();
    if (error == GL_NO_ERROR) return;
    char text[96];
    std::snprintf(text, sizeof text, "GL error 0x%04x in %s", error, where);
    if (error == GL_OUT_OF_MEMORY) throw RenderError(RenderError::Kind::OutOfMemory, text);
    throw RenderError(RenderError::Kind::Internal, text);
}

}  // namespace phongd
