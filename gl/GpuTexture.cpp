#include "GpuTexture.h"

namespace phongd {

namespace {

GLint glWrap(TextureWrap wrap) {
    switch (wrap) {
    case TextureWrap::Repeat: return GL_REPEAT;
    case TextureWrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    default: return GL_MIRRORED_REPEAT;
    }
}

}  // namespace

GpuTexture::GpuTexture(const GLFunctions& gl, const Texture& texture) : m_gl(gl), m_texture(gl) {
    gl.ActiveTexture(GL_TEXTURE0 + kColorTextureUnit);
    gl.BindTexture(GL_TEXTURE_2D, m_texture.id());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);  // rows of 3 floats are whole words
    // Row 0 of the data is t = 0: the first row of the image at v = 0, glTF's convention.
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, texture.width, texture.height, 0, GL_RGB, GL_FLOAT, texture.texels.data());
    // Base level only: minification filters like magnification (Texture.h).
    const GLint filter = texture.filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(texture.wrapU));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(texture.wrapV));
    checkGLError(gl, "uploading a texture");  // a large texture can exhaust memory
}

void GpuTexture::bind() const {
    m_gl.ActiveTexture(GL_TEXTURE0 + kColorTextureUnit);
    m_gl.BindTexture(GL_TEXTURE_2D, m_texture.id());
}

}  // namespace phongd
