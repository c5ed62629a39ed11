#pragma once
// A scene's Texture uploaded to GL, its sampler set to the rules of
// api/Texture.h: base level only, nearest or bilinear, each axis wrapped.
#include "GLObjects.h"
#include "Scene.h"

namespace phongd {

// The texture unit the surface program reads Od's texture from.
inline constexpr int kColorTextureUnit = 0;

class GpuTexture {
public:
    // Uploads on the current context: linear RGB as 32-bit floats, the very
    // values the reference samples, so the two differ only in the filter's arithmetic.
    GpuTexture(const GLFunctions& gl, const Texture& texture);

    // Binds it to kColorTextureUnit.
    void bind() const;

private:
    const GLFunctions& m_gl;
    GLTextureObject m_texture;
};

}  // namespace phongd
