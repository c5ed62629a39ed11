#pragma once
// The surface shader program of one variant (method × specular model), built
// from shaders/*.glsl with the variant's #defines injected, and the locations
// of its uniforms, looked up once at link time.
#include "GLObjects.h"
#include "Scene.h"

namespace phongd {

struct ProgramVariant {
    ShadingMethod shading = ShadingMethod::Phong;
    SpecularModel specular = SpecularModel::Phong;

    bool operator<(const ProgramVariant& other) const {
        return shading != other.shading ? shading < other.shading : specular < other.specular;
    }
};

struct SurfaceUniforms {
    GLint worldFromObject, worldNormalFromObject, clipFromWorld;
    GLint lightCount, lightType, lightPosition, lightDirection, lightIntensity, lightAttenuation, lightParameters;
    GLint ambient, eyePosition, towardViewer, orthographic, twoSided;
    GLint color, specularColor, ka, kd, ks, shininess;
};

// u_lightType's values: LIGHT_POINT … LIGHT_AREA of shaders/lighting.glsl.
enum ShaderLightType : GLint { kShaderPointLight = 0, kShaderDirectionalLight = 1, kShaderSpotLight = 2, kShaderAreaLight = 3 };

// The binding point of the AreaSamples uniform block in every program.
inline constexpr GLuint kAreaSamplesBinding = 0;

class SurfaceProgram {
public:
    // Compiles and links on the current context; throws RenderError with the
    // driver's log when either fails (a bug in phongd, never the client's).
    SurfaceProgram(const GLFunctions& gl, ProgramVariant variant, int maxLights, int maxAreaSamples);

    GLuint id() const { return m_program.id(); }
    const SurfaceUniforms& uniforms() const { return m_uniforms; }
    ProgramVariant variant() const { return m_variant; }

private:
    ProgramVariant m_variant;
    GLProgramObject m_program;
    SurfaceUniforms m_uniforms{};
};

}  // namespace phongd
