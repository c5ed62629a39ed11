#include "SurfaceProgram.h"

#include "GpuTexture.h"
#include "RenderError.h"
#include "ShaderSources.h"

#include <algorithm>
#include <string>
#include <variant>
#include <vector>

namespace phongd {

namespace {

std::string define(const char* name, int value) {
    return std::string("#define ") + name + " " + std::to_string(value) + "\n";
}

std::string preamble(const ProgramVariant& variant, int maxLights, int maxAreaSamples) {
    std::string text = "#version 330 core\n";
    switch (variant.shading) {
    case ShadingMethod::Flat: text += "#define SHADING_FLAT 1\n#define SHADED_QUALIFIER flat\n"; break;
    case ShadingMethod::Gouraud: text += "#define SHADING_GOURAUD 1\n#define SHADED_QUALIFIER smooth\n"; break;
    case ShadingMethod::Phong: text += "#define SHADING_PHONG 1\n"; break;
    case ShadingMethod::Reference:
    case ShadingMethod::Auto:  // the planner resolves it before any program is asked for
        throw RenderError(RenderError::Kind::Internal, "the reference and \"auto\" have no GL program");
    }
    if (variant.specular == SpecularModel::Blinn) text += "#define SPECULAR_BLINN 1\n";
    if (variant.colorTexture) text += "#define COLOR_TEXTURE 1\n";
    if (variant.general) {
        text += "#define GENERAL_PROGRAM 1\n";
        text += define("LIGHT_SLOTS", std::max(maxLights, 1));
    } else {
        text += define("POINT_LIGHTS", variant.lightCounts[std::size_t(ShaderLightType::Point)]);
        text += define("DIRECTIONAL_LIGHTS", variant.lightCounts[std::size_t(ShaderLightType::Directional)]);
        text += define("SPOT_LIGHTS", variant.lightCounts[std::size_t(ShaderLightType::Spot)]);
        text += define("AREA_LIGHTS", variant.lightCounts[std::size_t(ShaderLightType::Area)]);
        text += define("LIGHT_SLOTS", std::max(variant.lightCount(), 1));  // GLSL has no empty arrays
        text += define("SPECULAR_TERM", variant.specularTerm ? 1 : 0);
        text += define("TWO_SIDED", variant.twoSided ? 1 : 0);
        text += define("ORTHOGRAPHIC", variant.orthographic ? 1 : 0);
        text += define("ATTENUATED", variant.attenuated ? 1 : 0);
    }
    text += define("MAX_AREA_SAMPLES", maxAreaSamples);
    return text;
}

GLShaderObject compile(const GLFunctions& gl, GLenum stage, const std::string& preambleText,
                       std::string_view stageSource) {
    GLShaderObject shader(gl, stage);
    // "#line 0 n" restarts numbering per file, so driver logs point into the .glsl files.
    const std::string lighting = "#line 0 1\n" + std::string(shaders::lighting_glsl);
    const std::string body = "#line 0 2\n" + std::string(stageSource);
    const char* parts[] = {preambleText.c_str(), lighting.c_str(), body.c_str()};
    gl.ShaderSource(shader.id(), 3, parts, nullptr);
    gl.CompileShader(shader.id());
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        gl.GetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
        gl.GetShaderInfoLog(shader.id(), length, nullptr, log.data());
        throw RenderError(RenderError::Kind::Internal,
                          std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                              " shader does not compile: " + log.data());
    }
    return shader;
}

}  // namespace

ShaderLightType shaderLightType(const Light& light) {
    struct Visitor {
        ShaderLightType operator()(const PointLight&) const { return ShaderLightType::Point; }
        ShaderLightType operator()(const DirectionalLight&) const { return ShaderLightType::Directional; }
        ShaderLightType operator()(const SpotLight&) const { return ShaderLightType::Spot; }
        ShaderLightType operator()(const AreaLight&) const { return ShaderLightType::Area; }
    };
    return std::visit(Visitor{}, light);
}

bool isAttenuated(const Light& light) {
    auto attenuates = [](const Attenuation& a) { return a.linear != 0.0 || a.quadratic != 0.0 || a.constant > 1.0; };
    struct Visitor {
        decltype(attenuates) of;
        bool operator()(const PointLight& l) const { return of(l.attenuation); }
        bool operator()(const DirectionalLight&) const { return false; }
        bool operator()(const SpotLight& l) const { return of(l.attenuation); }
        bool operator()(const AreaLight& l) const { return of(l.attenuation); }
    };
    return std::visit(Visitor{attenuates}, light);
}

SurfaceProgram::SurfaceProgram(const GLFunctions& gl, const ProgramVariant& variant, int maxLights, int maxAreaSamples)
    : m_variant(variant), m_program(gl) {
    const std::string header = preamble(variant, maxLights, maxAreaSamples);
    GLShaderObject vertex = compile(gl, GL_VERTEX_SHADER, header, shaders::surface_vert);
    GLShaderObject fragment = compile(gl, GL_FRAGMENT_SHADER, header, shaders::surface_frag);
    gl.AttachShader(m_program.id(), vertex.id());
    gl.AttachShader(m_program.id(), fragment.id());
    gl.LinkProgram(m_program.id());
    GLint ok = GL_FALSE;
    gl.GetProgramiv(m_program.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        gl.GetProgramiv(m_program.id(), GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
        gl.GetProgramInfoLog(m_program.id(), length, nullptr, log.data());
        throw RenderError(RenderError::Kind::Internal, std::string("program does not link: ") + log.data());
    }

    auto at = [&](const char* name) { return gl.GetUniformLocation(m_program.id(), name); };
    m_uniforms = {
        at("u_worldFromObject"), at("u_worldNormalFromObject"), at("u_clipFromWorld"),
        at("u_lightPosition"), at("u_lightDirection"), at("u_lightIntensity"), at("u_lightAttenuation"),
        at("u_lightParameters"),
        at("u_ambient"), at("u_eyePosition"), at("u_towardViewer"),
        at("u_color"), at("u_specularColor"), at("u_ka"), at("u_kd"), at("u_ks"), at("u_shininess"),
        at("u_lightEnd"), at("u_orthographic"), at("u_twoSided"),
    };
    if (variant.colorTexture) {
        gl.UseProgram(m_program.id());
        gl.Uniform1i(at("u_colorTexture"), kColorTextureUnit);
        gl.UseProgram(0);
    }
    const GLuint block = gl.GetUniformBlockIndex(m_program.id(), "AreaSamples");
    if (block != GL_INVALID_INDEX) gl.UniformBlockBinding(m_program.id(), block, kAreaSamplesBinding);
    PHONGD_GL_CHECK(gl, "SurfaceProgram");
}

}  // namespace phongd
