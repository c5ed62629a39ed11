#include "GLRenderer.h"

#include "AreaLightSampling.h"
#include "GLFunctions.h"
#include "GpuMesh.h"
#include "Milliseconds.h"
#include "RenderError.h"
#include "RenderTarget.h"
#include "SurfaceProgram.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <glm/gtc/type_ptr.hpp>

#include <chrono>
#include <cmath>
#include <vector>

namespace phongd {

namespace {

using Clock = std::chrono::steady_clock;

// Framebuffers up to this many bytes stay allocated between frames; a larger
// one is released after its frame, so one huge request does not pin memory.
constexpr std::size_t kKeptTargetBytes = std::size_t(2048) * 2048 * 4 * 8;

std::size_t targetBytes(const RenderTargetFormat& f) {
    const std::size_t colorBytes = f.floatColor ? 16 : 4;
    return std::size_t(f.width) * f.height * std::max(f.samples, 1) * (colorBytes + 4);
}

// The tessellated primitive meshes kept between frames. Keys include the torus
// ratio, so the set is unbounded in principle: past this size it starts afresh.
constexpr std::size_t kMaxCachedMeshes = 128;

std::string meshKey(const Shape& shape, int level, bool flat) {
    std::string key = std::to_string(shape.index()) + ":" + std::to_string(level) + (flat ? "f" : "s");
    if (auto torus = std::get_if<Torus>(&shape)) key += ":" + std::to_string(torus->minorRadius / torus->majorRadius);
    return key;
}

glm::vec3 toFloat(const glm::dvec3& v) { return glm::vec3(v); }

}  // namespace

// One object of the frame, resolved: its method, level and transforms.
struct GLRenderer::PreparedObject {
    const Object* object;
    ShadingMethod shading;
    int level;
    glm::mat4 worldFromUnit;
    glm::mat3 worldNormalFromUnit;
    bool mirrored;  // negative determinant: the winding, and so the front face, flips
};

GLRenderer::GLRenderer(const ContextOptions& options, const Limits& limits)
    : m_context(createContext(options)), m_gl(std::make_unique<GLFunctions>(*m_context)), m_limits(limits) {
    const GLFunctions& gl = *m_gl;
    auto text = [&](GLenum name) {
        const GLubyte* value = gl.GetString(name);
        return value ? std::string(reinterpret_cast<const char*>(value)) : std::string();
    };
    m_info.backend = m_context->description();
    m_info.vendor = text(GL_VENDOR);
    m_info.renderer = text(GL_RENDERER);
    m_info.version = text(GL_VERSION);
    GLint maxSamples = 1;
    gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    m_info.maxSamples = std::max(maxSamples, 1);
    // Allocated whole once: a uniform block reads its full size whatever the
    // scene uses, and 16 bytes a sample is std140's vec4.
    m_areaSamples = std::make_unique<GLBuffer>(gl);
    gl.BindBuffer(GL_UNIFORM_BUFFER, m_areaSamples->id());
    gl.BufferData(GL_UNIFORM_BUFFER, GLsizeiptr(m_limits.maxAreaSamplesTotal) * 16, nullptr, GL_DYNAMIC_DRAW);
    checkGLError(gl, "allocating the area light samples");
    warmUp();
}

GLRenderer::~GLRenderer() {
    // GL objects go before the context that owns them, deleted with it current.
    m_context->makeCurrent();
    m_target.reset();
    m_areaSamples.reset();
    m_primitiveMeshes.clear();
    m_programs.clear();
}

SurfaceProgram& GLRenderer::program(ProgramVariant variant) {
    auto& slot = m_programs[variant];
    if (!slot) slot = std::make_unique<SurfaceProgram>(*m_gl, variant, m_limits.maxLights, m_limits.maxAreaSamplesTotal);
    return *slot;
}

void GLRenderer::warmUp() {
    // One small frame per variant: compiling is not enough for llvmpipe, which
    // JIT-compiles the shaders at their first draw (about 100 ms each).
    Scene scene;
    scene.image.width = 16;
    scene.image.height = 16;
    scene.objects.push_back(Object{Sphere{}, glm::dmat4(1.0), Material{}, std::nullopt, 4});
    for (ShadingMethod shading : {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong}) {
        for (SpecularModel specular : {SpecularModel::Phong, SpecularModel::Blinn}) {
            scene.render.shading = shading;
            scene.render.specular = specular;
            render(scene);
        }
    }
}

const GpuMesh& GLRenderer::primitiveMesh(const Object& object, int level, bool flat) {
    const std::string key = meshKey(object.shape, level, flat);
    auto found = m_primitiveMeshes.find(key);
    if (found != m_primitiveMeshes.end()) return *found->second;
    if (m_primitiveMeshes.size() >= kMaxCachedMeshes) m_primitiveMeshes.clear();
    MeshData mesh = tessellate(object.shape, level);
    if (flat) mesh = flatten(mesh);
    auto& slot = m_primitiveMeshes[key];
    slot = std::make_unique<GpuMesh>(*m_gl, mesh);
    return *slot;
}

Image GLRenderer::render(const Scene& scene, Readback readback, FrameTimings* timings) {
    const GLFunctions& gl = *m_gl;
    const Clock::time_point drawStart = Clock::now();
    m_context->makeCurrent();  // cheap when it already is; another renderer may have been
    const ImageOptions& options = scene.image;
    if (scene.render.shading == ShadingMethod::Reference) {
        throw RenderError(RenderError::Kind::Internal, "GLRenderer asked for the reference method");
    }
    if (options.samples > m_info.maxSamples) {
        throw RenderError(RenderError::Kind::Scene, "too many samples", "/image/samples");
    }

    // Resolve every object first, so a scene over the triangle limit fails
    // before anything is drawn. Objects wholly outside the view are not drawn
    // and not tessellated, so they count toward no limit either.
    const ViewTransform view = makeViewTransform(scene.camera, options.width, options.height);
    std::vector<PreparedObject> prepared;
    prepared.reserve(scene.objects.size());
    long long triangles = 0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        const BoundingSphere bound = worldBoundingSphere(object);
        if (!view.mayBeVisible(bound.center, bound.radius)) continue;
        const TessellationLevel forced = object.tessellation.value_or(scene.render.tessellation);
        const int level = forced ? *forced
                                 : autoTessellationLevel(object, scene.camera, options.height,
                                                         m_limits.maxTessellationLevel);
        triangles += triangleCount(object.shape, level);
        if (triangles > m_limits.maxTriangles) {
            throw RenderError(RenderError::Kind::Scene,
                              "the scene tessellates to more than " + std::to_string(m_limits.maxTriangles) +
                                  " triangles",
                              "/objects/" + std::to_string(i));
        }
        const glm::dmat4 worldFromUnit = object.worldFromObject * shapeFromUnit(object.shape);
        const glm::dmat3 linear(worldFromUnit);
        prepared.push_back({&object, object.shading.value_or(scene.render.shading), level,
                            glm::mat4(worldFromUnit), glm::mat3(glm::transpose(glm::inverse(linear))),
                            glm::determinant(linear) < 0.0});
    }

    RenderTargetFormat format{options.width, options.height, options.samples,
                              readback == Readback::Float || options.format != ImageFormat::Png ||
                                  options.encoding != Encoding::Linear};
    if (!m_target || !(m_target->format() == format)) {
        m_target.reset();
        m_target = std::make_unique<RenderTarget>(gl, format);
    }
    m_target->bindForDrawing();
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_CULL_FACE);
    if (options.samples > 1) gl.Enable(GL_MULTISAMPLE);
    else gl.Disable(GL_MULTISAMPLE);
    gl.ClearColor(float(options.background.r), float(options.background.g), float(options.background.b), 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    // Per-frame uniforms, the same for every program.
    const glm::mat4 clipFromWorld(view.clipFromWorld());
    const int lightCount = static_cast<int>(scene.lights.size());
    std::vector<GLint> lightTypes;
    std::vector<glm::vec3> lightPositions, lightDirections, lightIntensities, lightAttenuations;
    std::vector<glm::vec4> lightParameters, areaSamples;
    auto attenuationOf = [](const Attenuation& a) {
        return glm::vec3(float(a.constant), float(a.linear), float(a.quadratic));
    };
    for (const Light& light : scene.lights) {
        glm::vec3 position(0.0f), direction(0.0f), intensity(0.0f), attenuation(1.0f, 0.0f, 0.0f);
        glm::vec4 parameters(0.0f);
        if (auto point = std::get_if<PointLight>(&light)) {
            lightTypes.push_back(kShaderPointLight);
            position = toFloat(point->position);
            intensity = toFloat(point->intensity);
            attenuation = attenuationOf(point->attenuation);
        } else if (auto directional = std::get_if<DirectionalLight>(&light)) {
            lightTypes.push_back(kShaderDirectionalLight);
            position = toFloat(-glm::normalize(directional->direction));  // L
            intensity = toFloat(directional->intensity);
        } else if (auto spot = std::get_if<SpotLight>(&light)) {
            lightTypes.push_back(kShaderSpotLight);
            position = toFloat(spot->position);
            direction = toFloat(glm::normalize(spot->direction));
            intensity = toFloat(spot->intensity);
            attenuation = attenuationOf(spot->attenuation);
            parameters = glm::vec4(float(std::cos(glm::radians(spot->cutoff))), float(spot->exponent), 0.0f, 0.0f);
        } else {
            const auto& area = std::get<AreaLight>(light);
            const std::vector<glm::dvec3> points = areaLightSamples(area);
            lightTypes.push_back(kShaderAreaLight);
            direction = toFloat(areaLightNormal(area));
            intensity = toFloat(area.intensity / double(points.size()));  // Il / M
            attenuation = attenuationOf(area.attenuation);
            parameters = glm::vec4(0.0f, 0.0f, float(areaSamples.size()), float(points.size()));
            for (const glm::dvec3& p : points) areaSamples.emplace_back(toFloat(p), 1.0f);
        }
        lightPositions.push_back(position);
        lightDirections.push_back(direction);
        lightIntensities.push_back(intensity);
        lightAttenuations.push_back(attenuation);
        lightParameters.push_back(parameters);
    }
    if (!areaSamples.empty()) {
        gl.BindBuffer(GL_UNIFORM_BUFFER, m_areaSamples->id());
        gl.BufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(areaSamples.size() * sizeof(glm::vec4)), areaSamples.data());
    }
    gl.BindBufferBase(GL_UNIFORM_BUFFER, kAreaSamplesBinding, m_areaSamples->id());
    auto setFrameUniforms = [&](const SurfaceUniforms& u) {
        gl.UniformMatrix4fv(u.clipFromWorld, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
        gl.Uniform1i(u.lightCount, lightCount);
        if (lightCount > 0) {
            gl.Uniform1iv(u.lightType, lightCount, lightTypes.data());
            gl.Uniform3fv(u.lightPosition, lightCount, glm::value_ptr(lightPositions[0]));
            gl.Uniform3fv(u.lightDirection, lightCount, glm::value_ptr(lightDirections[0]));
            gl.Uniform3fv(u.lightIntensity, lightCount, glm::value_ptr(lightIntensities[0]));
            gl.Uniform3fv(u.lightAttenuation, lightCount, glm::value_ptr(lightAttenuations[0]));
            gl.Uniform4fv(u.lightParameters, lightCount, glm::value_ptr(lightParameters[0]));
        }
        const glm::vec3 ambient = toFloat(scene.ambient);
        const glm::vec3 eye = toFloat(view.eye);
        const glm::vec3 towardViewer = toFloat(-view.viewDirection);
        gl.Uniform3fv(u.ambient, 1, glm::value_ptr(ambient));
        gl.Uniform3fv(u.eyePosition, 1, glm::value_ptr(eye));
        gl.Uniform3fv(u.towardViewer, 1, glm::value_ptr(towardViewer));
        gl.Uniform1i(u.orthographic, view.orthographic ? 1 : 0);
        gl.Uniform1i(u.twoSided, scene.render.twoSided ? 1 : 0);
    };

    std::map<ProgramVariant, bool> frameUniformsSet;
    for (const PreparedObject& item : prepared) {
        const ProgramVariant variant{item.shading, scene.render.specular};
        SurfaceProgram& surface = program(variant);
        const SurfaceUniforms& u = surface.uniforms();
        gl.UseProgram(surface.id());
        if (!frameUniformsSet[variant]) {
            setFrameUniforms(u);
            frameUniformsSet[variant] = true;
        }
        const Material& m = item.object->material;
        const glm::vec3 color = toFloat(m.color), specularColor = toFloat(m.specularColor);
        gl.UniformMatrix4fv(u.worldFromObject, 1, GL_FALSE, glm::value_ptr(item.worldFromUnit));
        gl.UniformMatrix3fv(u.worldNormalFromObject, 1, GL_FALSE, glm::value_ptr(item.worldNormalFromUnit));
        gl.Uniform3fv(u.color, 1, glm::value_ptr(color));
        gl.Uniform3fv(u.specularColor, 1, glm::value_ptr(specularColor));
        gl.Uniform1f(u.ka, float(m.ka));
        gl.Uniform1f(u.kd, float(m.kd));
        gl.Uniform1f(u.ks, float(m.ks));
        gl.Uniform1f(u.shininess, float(m.shininess));
        gl.FrontFace(item.mirrored ? GL_CW : GL_CCW);

        const bool flat = item.shading == ShadingMethod::Flat;
        if (std::holds_alternative<TriangleMesh>(item.object->shape)) {
            MeshData mesh = tessellate(item.object->shape, 1);
            if (flat) mesh = flatten(mesh);
            GpuMesh(gl, mesh).draw();
        } else {
            primitiveMesh(*item.object, item.level, flat).draw();
        }
        PHONGD_GL_CHECK(gl, "drawing an object");
    }
    gl.FrontFace(GL_CCW);
    gl.Finish();
    checkGLError(gl, "drawing the frame");
    if (timings) timings->drawMs = millisecondsSince(drawStart);

    const Clock::time_point readStart = Clock::now();
    Image image;
    image.width = options.width;
    image.height = options.height;
    m_target->bindForReading();
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    const std::size_t values = std::size_t(options.width) * options.height * 4;
    if (format.floatColor) {
        image.pixels = Image::Pixels::RgbaFloat;
        image.floats.resize(values);
        gl.ReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_FLOAT, image.floats.data());
    } else {
        image.pixels = Image::Pixels::Rgba8;
        image.bytes.resize(values);
        gl.ReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_UNSIGNED_BYTE, image.bytes.data());
    }
    checkGLError(gl, "reading the frame back");
    if (targetBytes(format) > kKeptTargetBytes) m_target.reset();
    if (timings) timings->readbackMs = millisecondsSince(readStart);
    return image;
}

}  // namespace phongd
