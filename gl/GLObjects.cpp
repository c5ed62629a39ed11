#include "GLObjects.h"

#include "RenderError.h"

namespace phongd {

GLuint createGLObject(const GLFunctions& gl, GLObjectKind kind, GLenum shaderType) {
    GLuint id = 0;
    switch (kind) {
    case GLObjectKind::Buffer: gl.GenBuffers(1, &id); break;
    case GLObjectKind::VertexArray: gl.GenVertexArrays(1, &id); break;
    case GLObjectKind::Framebuffer: gl.GenFramebuffers(1, &id); break;
    case GLObjectKind::Renderbuffer: gl.GenRenderbuffers(1, &id); break;
    case GLObjectKind::Program: id = gl.CreateProgram(); break;
    case GLObjectKind::Shader: id = gl.CreateShader(shaderType); break;
    case GLObjectKind::Texture: gl.GenTextures(1, &id); break;
    }
    if (id == 0) throw RenderError(RenderError::Kind::Internal, "could not create a GL object");
    return id;
}

void destroyGLObject(const GLFunctions& gl, GLObjectKind kind, GLuint id) {
    switch (kind) {
    case GLObjectKind::Buffer: gl.DeleteBuffers(1, &id); break;
    case GLObjectKind::VertexArray: gl.DeleteVertexArrays(1, &id); break;
    case GLObjectKind::Framebuffer: gl.DeleteFramebuffers(1, &id); break;
    case GLObjectKind::Renderbuffer: gl.DeleteRenderbuffers(1, &id); break;
    case GLObjectKind::Program: gl.DeleteProgram(id); break;
    case GLObjectKind::Shader: gl.DeleteShader(id); break;
    case GLObjectKind::Texture: gl.DeleteTextures(1, &id); break;
    }
}

}  // namespace phongd
