#pragma once
// RAII owners of GL object names: move-only, deleted with the GL function
// table they were made with. They must be destroyed on the thread where their
// context is current (the render worker that owns it).
#include "GLFunctions.h"

#include <utility>

namespace phongd {

enum class GLObjectKind { Buffer, VertexArray, Framebuffer, Renderbuffer, Program, Shader, Texture };

GLuint createGLObject(const GLFunctions& gl, GLObjectKind kind, GLenum shaderType = 0);
void destroyGLObject(const GLFunctions& gl, GLObjectKind kind, GLuint id);

template <GLObjectKind Kind>
class GLObject {
public:
    GLObject() = default;
    explicit GLObject(const GLFunctions& gl, GLenum shaderType = 0)
        : m_gl(&gl), m_id(createGLObject(gl, Kind, shaderType)) {}
    ~GLObject() { reset(); }

    GLObject(const GLObject&) = delete;
    GLObject& operator=(const GLObject&) = delete;
    GLObject(GLObject&& other) noexcept
        : m_gl(other.m_gl), m_id(std::exchange(other.m_id, 0)) {}
    GLObject& operator=(GLObject&& other) noexcept {
        if (this != &other) {
            reset();
            m_gl = other.m_gl;
            m_id = std::exchange(other.m_id, 0);
        }
        return *this;
    }

    GLuint id() const { return m_id; }
    explicit operator bool() const { return m_id != 0; }

private:
    void reset() {
        if (m_id != 0) destroyGLObject(*m_gl, Kind, m_id);
        m_id = 0;
    }

    const GLFunctions* m_gl = nullptr;
    GLuint m_id = 0;
};

using GLBuffer = GLObject<GLObjectKind::Buffer>;
using GLVertexArray = GLObject<GLObjectKind::VertexArray>;
using GLFramebuffer = GLObject<GLObjectKind::Framebuffer>;
using GLRenderbuffer = GLObject<GLObjectKind::Renderbuffer>;
using GLProgramObject = GLObject<GLObjectKind::Program>;
using GLShaderObject = GLObject<GLObjectKind::Shader>;
using GLTextureObject = GLObject<GLObjectKind::Texture>;

}  // namespace phongd
