#include "GLRenderer.h"

#include "AreaLightSampling.h"
#include "CostEstimate.h"
#include "DepthMapping.h"
#include "DepthRisk.h"
#include "FaceCulling.h"
#include "GLFunctions.h"
#include "GpuMesh.h"
#include "GpuTexture.h"
#include "LightUniforms.h"
#include "Overloaded.h"
#include "Milliseconds.h"
#include "OpenImageIOPlugin.h"
#include "ObjectMaterials.h"
#include "RenderError.h"
#include "RenderTarget.h"
#include "SceneDigest.h"
#include "SurfaceProgram.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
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

// The tessellated primitive meshes and the inline meshes (by content) kept
// between frames, by the bytes of their
// buffers: one box at level 512 is some 150 MB, so a cap by count let a worker
// hold gigabytes. The least recently drawn go first; a frame's own meshes stay
// until it is done, so one frame may pass the cap (up to the triangle limit).
constexpr std::size_t kMaxCachedMeshBytes = GLRenderer::kMeshCacheBytes;

// Programs kept per renderer. A scene's variants are few (its methods × the
// two culling states × specular on or off); past this many, the program drawn
// longest ago goes. llvmpipe's JIT code is some hundreds of kB a program.
constexpr std::size_t kMaxCachedPrograms = 64;

std::string meshKey(const Shape& shape, int level, bool flat) {
    std::string key = std::to_string(shape.index()) + ":" + std::to_string(level) + (flat ? "f" : "s");
    if (auto torus = std::get_if<Torus>(&shape)) key += ":" + std::to_string(torus->minorRadius / torus->majorRadius);
    return key;
}

glm::vec3 toFloat(const glm::dvec3& v) { return glm::vec3(v); }

// The inverse transpose that takes normals to world space, scaled so its
// largest entry is 1: the shaders normalise N, so only its direction counts,
// and a scale of 10⁻²⁰ or 10²⁰ would otherwise leave |N|² outside float's range.
glm::mat3 normalMatrix(const glm::dmat3& linear) {
    const glm::dmat3 inverseTranspose = glm::transpose(glm::inverse(linear));
    double largest = 0.0;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) largest = std::max(largest, std::fabs(inverseTranspose[c][r]));
    }
    return glm::mat3(largest > 0.0 ? inverseTranspose / largest : inverseTranspose);
}

// Moves an inline mesh's vertices so their bounding box is centred on the
// origin, in double, and answers the offset: a mesh placed 10⁵ from the
// origin by its own coordinates is then drawn from small floats, the offset
// going into its (double) matrix and so cancelling against the eye's.
glm::dvec3 recentre(MeshData& mesh) {
    if (mesh.positions.empty()) return glm::dvec3(0.0);
    glm::dvec3 low(mesh.positions[0], mesh.positions[1], mesh.positions[2]), high = low;
    for (std::size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
        const glm::dvec3 p(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    const glm::dvec3 centre = (low + high) / 2.0;
    for (std::size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
        for (int axis = 0; axis < 3; ++axis) {
            mesh.positions[i + axis] = float(double(mesh.positions[i + axis]) - centre[axis]);
        }
    }
    return centre;
}

// GL 4.5 has glClipControl; 3.3 to 4.4 may have it as ARB_clip_control.
bool hasClipControl(const GLFunctions& gl) {
    GLint major = 0, minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major > 4 || (major == 4 && minor >= 5)) return true;
    GLint extensions = 0;
    gl.GetIntegerv(GL_NUM_EXTENSIONS, &extensions);
    for (GLint i = 0; i < extensions; ++i) {
        const GLubyte* name = gl.GetStringi(GL_EXTENSIONS, GLuint(i));
        if (name && std::string(reinterpret_cast<const char*>(name)) == "GL_ARB_clip_control") return true;
    }
    return false;
}

}  // namespace

// One object of the frame, resolved: its method, level, transforms, which
// faces are hidden, and its inline mesh (tessellated once, here).
struct GLRenderer::PreparedObject {
    const Object* object;
    ShadingMethod shading;
    int level;
    glm::mat4 relativeFromUnit;  // into camera-relative world space: world − eye
    glm::mat3 worldNormalFromUnit;
    bool mirrored;  // negative determinant: the winding, and so the front face, flips
    HiddenFaces hidden;
    const GpuMesh* inlineMesh;  // an inline mesh's, from the cache; nullptr for a primitive
};

GLRenderer::GLRenderer(const ContextOptions& options, const Limits& limits, const GLRendererOptions& rendererOptions)
    : m_context(createContext(options)),
      m_gl(std::make_unique<GLFunctions>(*m_context)),
      m_limits(limits),
      m_options(rendererOptions) {
    installTextureDecoder();  // where scenes are drawn, their texture files decode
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
    checkLightUniforms(gl, m_limits.maxLights);  // the general program's arrays hold --max-lights
    m_info.clipControl = hasClipControl(gl);
    if (m_info.clipControl) {
        m_clipControl = reinterpret_cast<PFNGLCLIPCONTROLPROC>(m_context->procAddress("glClipControl"));
        m_info.clipControl = m_clipControl != nullptr;
    }
    // Allocated whole once: a uniform block reads its full size whatever the
    // scene uses, and 16 bytes a sample is std140's vec4.
    m_areaSamples = std::make_unique<GLBuffer>(gl);
    gl.BindBuffer(GL_UNIFORM_BUFFER, m_areaSamples->id());
    gl.BufferData(GL_UNIFORM_BUFFER, GLsizeiptr(m_limits.maxAreaSamplesTotal) * 16, nullptr, GL_DYNAMIC_DRAW);
    checkGLError(gl, "allocating the area light samples");
    MeshData empty;  // one triangle of zero area at the origin
    empty.positions.assign(9, 0.0f);
    empty.normals.assign(9, 0.0f);
    empty.indices = {0, 1, 2};
    m_releaseMesh = std::make_unique<GpuMesh>(gl, empty);
    if (m_options.warmUp) warmUp();
}

GLRenderer::~GLRenderer() {
    // GL objects go before the context that owns them, deleted with it current.
    m_context->makeCurrent();
    m_target.reset();
    m_areaSamples.reset();
    m_releaseMesh.reset();
    m_primitiveMeshes.clear();
    m_programs.clear();
}

SurfaceProgram& GLRenderer::program(const ProgramVariant& variant) {
    auto found = m_programs.find(variant);
    if (found == m_programs.end()) {
        if (m_programs.size() >= kMaxCachedPrograms) {
            // The least recently drawn goes; never one this frame has bound.
            auto oldest = std::min_element(m_programs.begin(), m_programs.end(), [](const auto& a, const auto& b) {
                return a.second.lastFrame < b.second.lastFrame;
            });
            if (oldest->second.lastFrame < m_frame) m_programs.erase(oldest);
        }
        CachedProgram entry{std::make_unique<SurfaceProgram>(*m_gl, variant, m_limits.maxLights,
                                                             m_limits.maxAreaSamplesTotal)};
        found = m_programs.emplace(variant, std::move(entry)).first;
    }
    found->second.lastFrame = m_frame;
    return *found->second.program;
}

void GLRenderer::warmUp() {
    // One small frame per variant the commonest scenes need: the default
    // light (one point light), a perspective camera, specular on, each method,
    // a closed object (culled, one-sided) and an open one (two-sided).
    // Compiling is not enough for llvmpipe, which JIT-compiles the shaders at
    // their first draw (about 100 ms each); other variants compile at first use.
    Scene scene;
    scene.image.width = 16;
    scene.image.height = 16;
    Plane facingCamera;
    facingCamera.normal = glm::dvec3(0.0, 0.0, 1.0);
    facingCamera.size = glm::dvec2(1.0);
    for (const Shape& shape : {Shape{Sphere{}}, Shape{facingCamera}}) {
        scene.objects = {Object{shape, glm::dmat4(1.0), Material{}, std::nullopt, 4}};
        for (ShadingMethod shading : {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong}) {
            scene.render.shading = shading;
            render(scene);
        }
    }
}

const GpuMesh& GLRenderer::primitiveMesh(const Object& object, int level, bool flat) {
    const std::string key = meshKey(object.shape, level, flat);
    auto found = m_primitiveMeshes.find(key);
    if (found == m_primitiveMeshes.end()) {
        const MeshData mesh = tessellate(object.shape, level);
        CachedMesh entry{upload(mesh, flat ? MeshForm::Flat : MeshForm::AsGiven), m_frame};
        found = m_primitiveMeshes.emplace(key, std::move(entry)).first;
        trimMeshCache(m_frame);
    }
    found->second.lastFrame = m_frame;
    return *found->second.mesh;
}

const GLRenderer::CachedMesh& GLRenderer::contentMesh(const TriangleMesh& source, bool flat) {
    // The same map as the primitives', so one byte cap bounds both; "mesh:"
    // keeps the keys apart (a primitive's starts with its shape's index).
    const std::string key =
        "mesh:" + (source.contentDigest.empty() ? meshDigest(source) : source.contentDigest) + (flat ? "f" : "s");
    auto found = m_primitiveMeshes.find(key);
    if (found == m_primitiveMeshes.end()) {
        MeshData mesh = tessellate(Shape(source), 1);
        CachedMesh entry;
        entry.offset = recentre(mesh);
        if (m_options.specialise) entry.closure = meshClosure(mesh);
        entry.mesh = upload(mesh, flat ? MeshForm::Flat : MeshForm::AsGiven);
        entry.lastFrame = m_frame;
        found = m_primitiveMeshes.emplace(key, std::move(entry)).first;
        trimMeshCache(m_frame);
    }
    found->second.lastFrame = m_frame;
    return found->second;
}

std::unique_ptr<GpuMesh> GLRenderer::upload(const MeshData& mesh, MeshForm form) {
    // What this costs while it is made: the CPU-side mesh, GL's copy and one
    // chunk of staging. Older meshes make room for all of it first, so the
    // cache and a mesh coming in stay within the cap together where the new
    // one fits; one that does not fit alone is still drawn (the triangle
    // limit bounds it), with nothing else kept beside it.
    const std::size_t cpuBytes = heapBytes(mesh);
    const std::size_t incoming = cpuBytes + GpuMesh::bytesFor(mesh, form);
    noteMeshBytes(m_meshBytes + cpuBytes);
    trimMeshCache(m_frame, incoming);
    auto uploaded = std::make_unique<GpuMesh>(*m_gl, mesh, form);
    noteMeshBytes(m_meshBytes + incoming + uploaded->stagingBytes());
    ++m_meshUploads;
    m_meshBytes += uploaded->bytes();
    return uploaded;
}

void GLRenderer::noteMeshBytes(std::size_t bytes) { m_frameMeshPeakBytes = std::max(m_frameMeshPeakBytes, bytes); }

void GLRenderer::finishFrame() {
    trimMeshCache(m_frame + 1);
    if (!m_droppedSinceDraw || !m_target) return;
    // The driver holds the buffers of the last draw (Mesa's llvmpipe: the
    // vertex buffers bound to its pipe context) until a later draw binds
    // others, so a dropped mesh would stay resident while the worker is idle:
    // a box at level 512, 377 MB. A draw of the empty mesh, rasterising
    // nothing, makes it let go of them now.
    GLint program = 0;
    m_gl->GetIntegerv(GL_CURRENT_PROGRAM, &program);
    if (program == 0) return;  // nothing was drawn with one either
    m_target->bindForDrawing();
    m_gl->Enable(GL_RASTERIZER_DISCARD);
    m_releaseMesh->draw();
    m_gl->Disable(GL_RASTERIZER_DISCARD);
    m_gl->BindVertexArray(0);
    m_gl->Finish();
    m_droppedSinceDraw = false;
}

void GLRenderer::trimMeshCache(unsigned long long keepFrame, std::size_t reserveBytes) {
    while (m_meshBytes + reserveBytes > kMaxCachedMeshBytes) {
        auto oldest = m_primitiveMeshes.end();
        for (auto it = m_primitiveMeshes.begin(); it != m_primitiveMeshes.end(); ++it) {
            if (it->second.lastFrame < keepFrame &&
                (oldest == m_primitiveMeshes.end() || it->second.lastFrame < oldest->second.lastFrame)) {
                oldest = it;
            }
        }
        if (oldest == m_primitiveMeshes.end()) return;
        m_meshBytes -= oldest->second.mesh->bytes();
        m_primitiveMeshes.erase(oldest);
        m_droppedSinceDraw = true;
    }
}

Image GLRenderer::render(const Scene& scene, Readback readback, FrameTimings* timings, const RenderControl& control) {
    control.throwIfStopped("the render");
    return render(scene, planFrame(scene, m_limits), readback, timings, control);
}

Image GLRenderer::render(const Scene& scene, const PlannedFrame& frame, Readback readback, FrameTimings* timings,
                         const RenderControl& control) {
    control.throwIfStopped("the render");
    const GLFunctions& gl = *m_gl;
    const Clock::time_point drawStart = Clock::now();
    m_context->makeCurrent();  // cheap when it already is; another renderer may have been
    trimMeshCache(m_frame + 1);  // a frame that stopped early may have left the cache over its cap
    ++m_frame;
    m_frameMeshPeakBytes = m_meshBytes;
    // However the frame ends (drawn, stopped at its deadline, refused), the
    // cache is back within its cap before the worker waits for the next one.
    struct FrameEnd {
        GLRenderer& renderer;
        ~FrameEnd() { renderer.finishFrame(); }
    } frameEnd{*this};
    const ImageOptions& options = scene.image;
    if (scene.render.shading == ShadingMethod::Reference) {
        throw RenderError(RenderError::Kind::Internal, "GLRenderer asked for the reference method");
    }
    if (options.samples > m_info.maxSamples) {
        throw RenderError(RenderError::Kind::Scene,
                          "must be at most " + std::to_string(m_info.maxSamples) + ": the GL driver (" + m_info.renderer +
                              ") draws no more samples per pixel (GL_MAX_SAMPLES)",
                          "/image/samples");
    }

    // Every "auto" is a method, a level, a number of samples in the frame's plan.
    m_lastPlan = frame.plan;
    // A scene that clearly cannot finish by its deadline is refused before any
    // work, preparing its meshes included (an inline mesh of millions of
    // triangles takes seconds to prepare and upload, with no look at the control).
    const CostEstimate& cost = frame.cost;
    refuseIfHopeless(cost.glMs, cost.glPointer, control, "the render");

    // Resolve every object first, so a scene over the triangle limit fails
    // before anything is drawn. Objects wholly outside the view are not drawn
    // and not tessellated, so they count toward no limit either.
    const ViewTransform& view = frame.analysis.view;
    // Camera-relative coordinates: every position the GPU sees is world − eye,
    // composed in double here, so a scene 10⁵ from the origin keeps the float
    // precision it has at the origin (float spacing at 10⁵ is 0.008).
    const glm::dmat4 relativeFromWorld = glm::translate(glm::dmat4(1.0), -view.eye);
    auto relative = [&](const glm::dvec3& p) { return toFloat(p - view.eye); };
    const DepthConvention depth =
        m_options.reversedDepth && m_info.clipControl ? DepthConvention::Reversed : DepthConvention::Standard;
    std::vector<BoundingSphere> visibleBounds;
    std::vector<PreparedObject> prepared;
    prepared.reserve(scene.objects.size());
    long long triangles = 0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        const BoundingSphere& bound = frame.analysis.objects[i].bound;
        if (!frame.analysis.objects[i].visible) continue;
        visibleBounds.push_back(bound);
        const int level = m_lastPlan.objects[i].level;
        triangles += triangleCount(object.shape, level);
        if (triangles > m_limits.maxTriangles) {
            throw RenderError(RenderError::Kind::Scene,
                              "the scene tessellates to more than " + std::to_string(m_limits.maxTriangles) +
                                  " triangles",
                              "/objects/" + std::to_string(i));
        }
        glm::dmat4 worldFromUnit = object.worldFromObject * shapeFromUnit(object.shape);
        const glm::dmat3 linear(worldFromUnit);
        const GpuMesh* inlineMesh = nullptr;
        MeshClosure closure = MeshClosure::Open;
        if (const auto* mesh = std::get_if<TriangleMesh>(&object.shape)) {
            const CachedMesh& cached = contentMesh(*mesh, m_lastPlan.objects[i].method == ShadingMethod::Flat);
            inlineMesh = cached.mesh.get();
            closure = cached.closure;
            worldFromUnit = worldFromUnit * glm::translate(glm::dmat4(1.0), cached.offset);
        }
        PreparedObject item{&object, m_lastPlan.objects[i].method, level,
                            glm::mat4(relativeFromWorld * worldFromUnit), normalMatrix(linear),
                            glm::determinant(linear) < 0.0, HiddenFaces::None, inlineMesh};
        if (m_options.specialise) item.hidden = hiddenFaces(object, closure, bound, view, scene.camera);
        prepared.push_back(std::move(item));
    }
    // The rest is drawn in chunks of about kChunkMs, the control checked
    // between them: scissored bands of the image, each drawn in batches of triangles.
    const int bands = std::clamp(int(std::ceil(cost.glFragmentMs / kChunkMs)), 1, std::max(options.height / 16, 1));
    double sinceCheckMs = 0.0;
    // Triangles [rangeFirst, rangeFirst + rangeCount) of the mesh: all of it, or one part.
    auto drawChunked = [&](const GpuMesh& mesh, std::size_t objectIndex, std::size_t rangeFirst, std::size_t rangeCount) {
        // Each band redoes the object's vertex work and a share of its fragments.
        const double vertexMs = cost.objectVertexMs[objectIndex];
        const double bandMs = vertexMs + (cost.objectGlMs[objectIndex] - vertexMs) / bands;
        const std::size_t total = mesh.triangleCount();
        // At least a few triangles a draw call, fewer where each one is costly
        // (a stack of full-image triangles): the chunk is what bounds a frame's overrun.
        const std::size_t batch = std::max<std::size_t>(
            bandMs > kChunkMs ? std::size_t(double(total) * kChunkMs / bandMs) : total, 16);
        for (int band = 0; band < bands; ++band) {
            if (bands > 1) {
                const int y0 = options.height * band / bands, y1 = options.height * (band + 1) / bands;
                gl.Enable(GL_SCISSOR_TEST);
                gl.Scissor(0, y0, options.width, y1 - y0);
            }
            for (std::size_t first = rangeFirst; first < rangeFirst + rangeCount; first += batch) {
                const std::size_t count = std::min(batch, rangeFirst + rangeCount - first);
                mesh.draw(first, count);
                sinceCheckMs += bandMs * double(count) / double(std::max<std::size_t>(total, 1));
                if (sinceCheckMs >= kChunkMs) {
                    gl.Finish();  // llvmpipe rasterises at a flush: only then has the chunk cost its time
                    control.chunkDone();
                    control.throwIfStopped("the render");
                    sinceCheckMs = 0.0;
                }
            }
        }
    };

    RenderTargetFormat format{options.width, options.height, options.samples,
                              readback == Readback::Float || options.format != ImageFormat::Png ||
                                  options.encoding != Encoding::Linear};
    if (!m_target || !(m_target->format() == format)) {
        m_target.reset();
        m_target = std::make_unique<RenderTarget>(gl, format);
    }
    m_target->bindForDrawing();
    gl.Enable(GL_DEPTH_TEST);
    if (m_clipControl) {
        m_clipControl(GL_LOWER_LEFT, depth == DepthConvention::Reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    }
    // Strict either way: of two fragments at the same depth, the first drawn stays.
    gl.DepthFunc(depth == DepthConvention::Reversed ? GL_GREATER : GL_LESS);
    gl.ClearDepth(depth == DepthConvention::Reversed ? 0.0 : 1.0);
    if (options.samples > 1) gl.Enable(GL_MULTISAMPLE);
    else gl.Disable(GL_MULTISAMPLE);
    gl.Disable(GL_SCISSOR_TEST);  // a frame stopped between bands left it on
    gl.ClearColor(float(options.background.r), float(options.background.g), float(options.background.b), 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    // Per-frame uniforms, the same for every program. The light arrays hold
    // the lights grouped by type in ShaderLightType's order (lighting.glsl).
    const DepthInterval depthRange = fittedDepthRange(scene.camera, view, visibleBounds);
    m_lastPlan.depthWarning = depthRiskWarning(depth, depthRange);
    // The view's rotation alone: the translation by −eye is in each object's matrix.
    const glm::dmat4 viewFromRelative(glm::dmat3(view.viewFromWorld));
    const glm::mat4 clipFromWorld(drawingClipFromView(scene.camera, double(options.width) / double(options.height),
                                                      depth, depthRange.nearPlane, depthRange.farPlane) *
                                  viewFromRelative);
    std::array<int, kShaderLightTypes> lightCounts{};
    bool attenuated = false;
    for (const Light& light : scene.lights) {
        ++lightCounts[std::size_t(shaderLightType(light))];
        attenuated = attenuated || isAttenuated(light);
    }
    std::vector<glm::vec3> lightPositions, lightDirections, lightIntensities, lightAttenuations;
    std::vector<glm::vec4> lightParameters, areaSamples;
    auto attenuationOf = [](const Attenuation& a) {
        return glm::vec3(float(a.constant), float(a.linear), float(a.quadratic));
    };
    for (std::size_t type = 0; type < kShaderLightTypes; ++type) {
        for (const Light& light : scene.lights) {
            if (std::size_t(shaderLightType(light)) != type) continue;
            glm::vec3 position(0.0f), direction(0.0f), intensity(0.0f), attenuation(1.0f, 0.0f, 0.0f);
            glm::vec4 parameters(0.0f);
            std::visit(
                Overloaded{
                    [&](const PointLight& point) {
                        position = relative(point.position);
                        intensity = toFloat(point.intensity);
                        attenuation = attenuationOf(point.attenuation);
                    },
                    [&](const DirectionalLight& directional) {
                        position = toFloat(-glm::normalize(directional.direction));  // L
                        intensity = toFloat(directional.intensity);
                    },
                    [&](const SpotLight& spot) {
                        position = relative(spot.position);
                        direction = toFloat(glm::normalize(spot.direction));
                        intensity = toFloat(spot.intensity);
                        attenuation = attenuationOf(spot.attenuation);
                        parameters = glm::vec4(float(std::cos(glm::radians(spot.cutoff))), float(spot.exponent), 0.0f, 0.0f);
                    },
                    [&](AreaLight area) {
                        area.samples = m_lastPlan.areaSamples(std::size_t(&light - scene.lights.data()));
                        const std::vector<glm::dvec3> points = areaLightSamples(area);
                        direction = toFloat(areaLightNormal(area));
                        intensity = toFloat(area.intensity / double(points.size()));  // Il / M
                        attenuation = attenuationOf(area.attenuation);
                        parameters = glm::vec4(0.0f, 0.0f, float(areaSamples.size()), float(points.size()));
                        for (const glm::dvec3& p : points) areaSamples.emplace_back(relative(p), 1.0f);
                    }},
                light);
            lightPositions.push_back(position);
            lightDirections.push_back(direction);
            lightIntensities.push_back(intensity);
            lightAttenuations.push_back(attenuation);
            lightParameters.push_back(parameters);
        }
    }
    const int lightCount = static_cast<int>(scene.lights.size());
    const glm::ivec4 lightEnd(lightCounts[0], lightCounts[0] + lightCounts[1],
                              lightCounts[0] + lightCounts[1] + lightCounts[2], lightCount);
    if (!areaSamples.empty()) {
        gl.BindBuffer(GL_UNIFORM_BUFFER, m_areaSamples->id());
        gl.BufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(areaSamples.size() * sizeof(glm::vec4)), areaSamples.data());
        gl.BindBufferBase(GL_UNIFORM_BUFFER, kAreaSamplesBinding, m_areaSamples->id());
    }
    auto setFrameUniforms = [&](const SurfaceUniforms& u) {
        gl.UniformMatrix4fv(u.clipFromWorld, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
        if (lightCount > 0) {
            gl.Uniform3fv(u.lightPosition, lightCount, glm::value_ptr(lightPositions[0]));
            gl.Uniform3fv(u.lightDirection, lightCount, glm::value_ptr(lightDirections[0]));
            gl.Uniform3fv(u.lightIntensity, lightCount, glm::value_ptr(lightIntensities[0]));
            gl.Uniform3fv(u.lightAttenuation, lightCount, glm::value_ptr(lightAttenuations[0]));
            gl.Uniform4fv(u.lightParameters, lightCount, glm::value_ptr(lightParameters[0]));
        }
        const glm::vec3 ambient = toFloat(scene.ambient);
        const glm::vec3 eye(0.0f);  // camera-relative: the eye is the origin
        const glm::vec3 towardViewer = toFloat(-view.viewDirection);
        gl.Uniform3fv(u.ambient, 1, glm::value_ptr(ambient));
        gl.Uniform3fv(u.eyePosition, 1, glm::value_ptr(eye));
        gl.Uniform3fv(u.towardViewer, 1, glm::value_ptr(towardViewer));
        // The general program's; a specialised one has them as constants (location -1).
        gl.Uniform4iv(u.lightEnd, 1, glm::value_ptr(lightEnd));
        gl.Uniform1i(u.orthographic, view.orthographic ? 1 : 0);
        gl.Uniform1i(u.twoSided, scene.render.twoSided ? 1 : 0);
    };

    std::map<GLuint, bool> frameUniformsSet;
    for (const PreparedObject& item : prepared) {
        ProgramVariant variant{item.shading, scene.render.specular, !m_options.specialise};
        if (m_options.specialise) {
            variant.lightCounts = lightCounts;
            variant.specularTerm = false;  // where no part has one, ks·Os·S = 0 for any S
            for (const Material* part : surfaceMaterials(*item.object)) {
                variant.specularTerm = variant.specularTerm || (part->ks > 0.0 && part->specularColor != Color(0.0));
            }
            // With back faces culled, only front faces show, and two-sided lighting
            // never flips their N; a mesh wound inward shows its back faces, which it does.
            variant.twoSided = scene.render.twoSided && item.hidden != HiddenFaces::Back;
            variant.orthographic = view.orthographic;
            variant.attenuated = attenuated;
        }
        // The program of a part: the object's variant, with or without Od's texture.
        const SurfaceUniforms* bound = nullptr;
        GLuint boundProgram = 0;
        auto useProgram = [&](bool textured) {
            ProgramVariant partVariant = variant;
            partVariant.colorTexture = textured;
            SurfaceProgram& surface = program(partVariant);
            if (surface.id() == boundProgram) return;
            boundProgram = surface.id();
            bound = &surface.uniforms();
            gl.UseProgram(surface.id());
            if (!frameUniformsSet[surface.id()]) {
                setFrameUniforms(*bound);
                frameUniformsSet[surface.id()] = true;
            }
            gl.UniformMatrix4fv(bound->worldFromObject, 1, GL_FALSE, glm::value_ptr(item.relativeFromUnit));
            gl.UniformMatrix3fv(bound->worldNormalFromObject, 1, GL_FALSE, glm::value_ptr(item.worldNormalFromUnit));
        };
        const auto* sourceMesh = std::get_if<TriangleMesh>(&item.object->shape);
        const bool hasTexcoords = sourceMesh && !sourceMesh->texcoords.empty();
        std::optional<GpuTexture> texture;  // the part's, uploaded for this frame
        auto setMaterial = [&](const Material& material) {
            const bool textured = material.colorTexture && hasTexcoords;
            useProgram(textured);
            if (textured) {
                texture.reset();
                texture.emplace(gl, *material.colorTexture);
                texture->bind();
            }
            const SurfaceUniforms& u = *bound;
            const glm::vec3 color = toFloat(material.color), specularColor = toFloat(material.specularColor);
            gl.Uniform3fv(u.color, 1, glm::value_ptr(color));
            gl.Uniform3fv(u.specularColor, 1, glm::value_ptr(specularColor));
            gl.Uniform1f(u.ka, float(material.ka));
            gl.Uniform1f(u.kd, float(material.kd));
            gl.Uniform1f(u.ks, float(material.ks));
            gl.Uniform1f(u.shininess, float(material.shininess));
        };
        gl.FrontFace(item.mirrored ? GL_CW : GL_CCW);
        if (item.hidden == HiddenFaces::None) {
            gl.Disable(GL_CULL_FACE);
        } else {
            gl.Enable(GL_CULL_FACE);
            gl.CullFace(item.hidden == HiddenFaces::Back ? GL_BACK : GL_FRONT);
        }

        const bool flat = item.shading == ShadingMethod::Flat;
        const std::size_t objectIndex = std::size_t(item.object - scene.objects.data());
        if (item.inlineMesh) {
            const GpuMesh& mesh = *item.inlineMesh;
            const std::vector<MeshPart>& parts = std::get<TriangleMesh>(item.object->shape).parts;
            if (parts.empty()) {
                setMaterial(item.object->material);
                drawChunked(mesh, objectIndex, 0, mesh.triangleCount());
            }
            for (const MeshPart& part : parts) {  // each in its own material
                setMaterial(part.material);
                drawChunked(mesh, objectIndex, part.firstTriangle, part.triangleCount);
            }
        } else {
            setMaterial(item.object->material);
            const GpuMesh& mesh = primitiveMesh(*item.object, item.level, flat);
            drawChunked(mesh, objectIndex, 0, mesh.triangleCount());
        }
        PHONGD_GL_CHECK(gl, "drawing an object");
    }
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.FrontFace(GL_CCW);
    gl.Finish();
    checkGLError(gl, "drawing the frame");
    if (timings) {
        timings->drawMs = millisecondsSince(drawStart);
        timings->triangles = triangles;
    }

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
    finishFrame();  // while the target is there to draw the release into
    if (targetBytes(format) > kKeptTargetBytes) m_target.reset();
    if (timings) timings->readbackMs = millisecondsSince(readStart);
    return image;
}

}  // namespace phongd
