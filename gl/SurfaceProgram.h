#pragma once
// The surface shader program of one variant, built from shaders/*.glsl with
// the variant's #defines injected, and the locations of its uniforms, looked
// up once at link time.
#include "GLObjects.h"
#include "Scene.h"

#include <array>
#include <tuple>

namespace phongd {

// The light types in the order the light arrays hold them (lighting.glsl).
enum class ShaderLightType { Point, Directional, Spot, Area };
inline constexpr std::size_t kShaderLightTypes = 4;

ShaderLightType shaderLightType(const Light& light);

// False where f_rad(d) = min(1, 1 / (a0 + a1·d + a2·d²)) is 1 for every d ≥ 0:
// a1 = a2 = 0 and a0 ≤ 1. Directional lights are never attenuated.
bool isAttenuated(const Light& light);

// What a program is compiled for. A specialised variant knows the light counts
// by type, whether the object has a specular term, whether a back face can be
// seen, the projection and whether any light is attenuated; the general variant takes all of those as uniforms
// and draws any scene (it is what a specialised program is tested against).
struct ProgramVariant {
    ShadingMethod shading = ShadingMethod::Phong;
    SpecularModel specular = SpecularModel::Phong;
    bool general = false;
    bool colorTexture = false;  // Od = color × a texel (both kinds of program)
    // The rest is ignored (left at its default) when general.
    std::array<int, kShaderLightTypes> lightCounts{};  // by ShaderLightType
    bool specularTerm = true;
    bool twoSided = true;
    bool orthographic = false;
    bool attenuated = true;  // some point, spot or area light has f_rad ≠ 1 somewhere

    int lightCount() const { return lightCounts[0] + lightCounts[1] + lightCounts[2] + lightCounts[3]; }

    auto key() const {
        return std::tie(shading, specular, general, colorTexture, lightCounts, specularTerm, twoSided, orthographic, attenuated);
    }
    bool operator<(const ProgramVariant& other) const { return key() < other.key(); }
    bool operator==(const ProgramVariant& other) const { return key() == other.key(); }
};

struct SurfaceUniforms {
    GLint worldFromObject, worldNormalFromObject, clipFromWorld;
    GLint lightPosition, lightDirection, lightIntensity, lightAttenuation, lightParameters;
    GLint ambient, eyePosition, towardViewer;
    GLint color, specularColor, ka, kd, ks, shininess;
    // The general program's only; -1 in a specialised one.
    GLint lightEnd, orthographic, twoSided;
};

// The binding point of the AreaSamples uniform block in every program.
inline constexpr GLuint kAreaSamplesBinding = 0;

class SurfaceProgram {
public:
    // Compiles and links on the current context; throws RenderError with the
    // driver's log when either fails (a bug in phongd, never the client's).
    // maxLights sizes the general program's light arrays.
    SurfaceProgram(const GLFunctions& gl, const ProgramVariant& variant, int maxLights, int maxAreaSamples);

    GLuint id() const { return m_program.id(); }
    const SurfaceUniforms& uniforms() const { return m_uniforms; }
    const ProgramVariant& variant() const { return m_variant; }

private:
    ProgramVariant m_variant;
    GLProgramObject m_program;
    SurfaceUniforms m_uniforms{};
};

}  // namespace phongd
