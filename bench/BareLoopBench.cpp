// The bare loop that phongd's speed figures are judged against: the textbook
// frame of docs/textbook-sphere.json drawn by a hand-written GL 3.3 loop, with
// nothing of phongd's renderer in it but the context, the GL entry points and
// the sphere's triangles (so that both draw the very same mesh):
//
//   one program of its own (per-fragment Phong, one point light), one RGBA8 +
//   depth framebuffer of its own, back faces culled, glFinish, glReadPixels
//   RGBA8, then plain libpng (RGB rows, bottom-up flip, zlib level 1, Sub).
//
// Before any benchmark runs, the bare frame is checked against GLRenderer's
// frame of the same scene: a bare loop that draws something else would make
// every ratio meaningless, so a difference over 1/255 stops the run.
//
//   BM_BareFrame         draw + readback + PNG, 1 and 2 threads, each thread
//                        with its own context (as a render worker has one);
//                        items_per_second is frames per second over all threads
//   BM_BareDrawReadback  draw + readback only, 1 thread
//
// Wall-clock time decides the iterations and is the Time column; the CPU
// column is the whole process's CPU time (llvmpipe's threads included).
//
// PHONGD_BACKEND (auto, egl, osmesa) is read as phongd serve reads it.
//   build/bench/phongd_bare_loop_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include "FrameMemory.h"
#include "GLFunctions.h"
#include "GLRenderer.h"
#include "Milliseconds.h"
#include "Planner.h"
#include "Tessellation.h"
#include "TextbookScene.h"
#include "context/GLContext.h"

#include <benchmark/benchmark.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <png.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace phongd;

// The textbook frame, written out by hand as a bare loop would have it. The
// check at start compares the result with phongd's rendering of the JSON file,
// so these cannot drift from docs/textbook-sphere.json unnoticed.
constexpr int kWidth = 512;
constexpr int kHeight = 512;
const glm::dvec3 kEye(0.0, 0.0, 3.0);
const glm::dvec3 kTarget(0.0, 0.0, 0.0);
const glm::dvec3 kUp(0.0, 1.0, 0.0);
constexpr double kFovYDegrees = 45.0;
constexpr double kNear = 0.1;  // phongd's default planes: the same depth values, the same rasterization
constexpr double kFar = 100.0;
const glm::vec3 kLightPosition(2.0f, 2.0f, 2.0f);
const glm::vec3 kLightIntensity(1.0f);  // Il; attenuation none: f_rad = 1
const glm::vec3 kAmbient(1.0f);         // Ia
const glm::vec3 kColor(1.0f);           // Od
const glm::vec3 kSpecularColor(1.0f);   // Os
constexpr float kKa = 0.1f, kKd = 0.7f, kKs = 0.5f, kShininess = 32.0f;

const char* const kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;  // the unit sphere is the world sphere: r = 1 at the origin
layout(location = 1) in vec3 a_normal;
uniform mat4 u_clipFromWorld;
out vec3 v_position;
out vec3 v_normal;
void main() {
    v_position = a_position;
    v_normal = a_normal;
    gl_Position = u_clipFromWorld * vec4(a_position, 1.0);
}
)";

// I = ka·Ia·Od + Σ Il·(kd·Od·max(N·L, 0) + ks·Os·max(R·V, 0)^n), S = 0 where N·L ≤ 0,
// clamped. LIGHT_COUNT is put in front of it: the count a hand-written loop
// would write as a constant.
const char* const kFragmentShader = R"(
in vec3 v_position;
in vec3 v_normal;
uniform vec3 u_eye;
uniform vec3 u_lightPosition[LIGHT_COUNT];
uniform vec3 u_lightIntensity[LIGHT_COUNT];
uniform vec3 u_ambient;
uniform vec3 u_color;
uniform vec3 u_specularColor;
uniform float u_ka;
uniform float u_kd;
uniform float u_ks;
uniform float u_shininess;
out vec4 o_color;
void main() {
    vec3 N = normalize(v_normal);
    vec3 V = normalize(u_eye - v_position);
    vec3 I = u_ka * u_ambient * u_color;
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 L = normalize(u_lightPosition[i] - v_position);
        float NdotL = dot(N, L);
        if (NdotL > 0.0) {
            vec3 R = 2.0 * NdotL * N - L;
            float S = pow(max(dot(R, V), 0.0), u_shininess);
            I += u_lightIntensity[i] * (u_kd * u_color * NdotL + u_ks * u_specularColor * S);
        }
    }
    o_color = vec4(clamp(I, 0.0, 1.0), 1.0);
}
)";

std::unique_ptr<GLContext> makeContext() {
    ContextOptions options;
    if (const char* name = std::getenv("PHONGD_BACKEND")) {
        const std::optional<Backend> backend = parseBackend(name);
        if (!backend) throw std::runtime_error(std::string("PHONGD_BACKEND: not a backend: ") + name);
        options.backend = *backend;
    }
    return createContext(options);
}

// The mesh phongd draws for the textbook sphere: its tessellation at the level
// the planner chooses for this view and the default budget, so both loops
// rasterize the same triangles. The bare loop shades per fragment only: the
// plan must be Phong shading, or there is no like-for-like baseline.
MeshData textbookSphereMesh(int& level) {
    const Scene scene = bench::loadTextbookScene();
    const Object& sphere = scene.objects.at(0);
    const ScenePlan plan = planScene(scene, Limits{});
    if (plan.objects.at(0).method != ShadingMethod::Phong) {
        throw std::runtime_error("the textbook sphere is no longer planned as Phong shading: the bare loop draws Phong");
    }
    level = plan.objects.at(0).level;
    return tessellate(sphere.shape, level);
}

void appendToVector(png_structp png, png_bytep data, png_size_t length) {
    auto* sink = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    sink->insert(sink->end(), data, data + length);
}

// One context, one program, one framebuffer and one mesh, on the thread that
// made it; never destroyed, since Mesa's exit handlers run before thread_local
// and static destructors (as in WorkerLoopBench).
struct BareLight {
    glm::vec3 position;
    glm::vec3 intensity;
};

class BareLoop {
public:
    // The textbook's one light, or others (bench::ringOfPointLights) for the per-light cost.
    explicit BareLoop(std::vector<BareLight> lights = {{kLightPosition, kLightIntensity}})
        : m_context(makeContext()), m_gl(*m_context), m_lights(std::move(lights)) {
        m_context->makeCurrent();
        const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
        m_program = buildProgram();
        uploadMesh();
        makeFramebuffer();
        const glm::dmat4 clipFromWorld = glm::perspective(glm::radians(kFovYDegrees), double(kWidth) / kHeight, kNear,
                                                          kFar) *
                                         glm::lookAt(kEye, kTarget, kUp);
        m_clipFromWorld = glm::mat4(clipFromWorld);  // composed in double, as phongd does, then sent as float
        m_pixels.resize(std::size_t(kWidth) * kHeight * 4);
        m_rgbRow.resize(std::size_t(kWidth) * 3);
        // llvmpipe compiles the shaders at the first draw, not at link: time it
        // apart, so that the benchmarks see only the steady state.
        drawAndRead();
        m_firstFrameMs = millisecondsSince(start);
        const GLubyte* name = m_gl.GetString(GL_RENDERER);
        m_rendererName = name ? reinterpret_cast<const char*>(name) : "?";
    }

    // Draws the frame and reads it back into pixels(): rows bottom-up, RGBA8.
    void drawAndRead() {
        const GLFunctions& gl = m_gl;
        m_context->makeCurrent();  // cheap when it already is
        gl.BindFramebuffer(GL_FRAMEBUFFER, m_framebuffer);
        gl.Viewport(0, 0, kWidth, kHeight);
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        // glCullFace(GL_BACK) and glFrontFace(GL_CCW) are GL's initial state,
        // and tessellate() winds every triangle counter-clockwise from outside.
        gl.Enable(GL_CULL_FACE);
        gl.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.UseProgram(m_program);
        // Uniforms each frame, as a service whose every request is a new scene must.
        const glm::vec3 eye(kEye);
        gl.UniformMatrix4fv(m_uniform.clipFromWorld, 1, GL_FALSE, glm::value_ptr(m_clipFromWorld));
        gl.Uniform3fv(m_uniform.eye, 1, glm::value_ptr(eye));
        const GLsizei lightCount = GLsizei(m_lights.size());
        for (GLsizei i = 0; i < lightCount; ++i) {
            gl.Uniform3fv(m_uniform.lightPosition[std::size_t(i)], 1, glm::value_ptr(m_lights[std::size_t(i)].position));
            gl.Uniform3fv(m_uniform.lightIntensity[std::size_t(i)], 1, glm::value_ptr(m_lights[std::size_t(i)].intensity));
        }
        gl.Uniform3fv(m_uniform.ambient, 1, glm::value_ptr(kAmbient));
        gl.Uniform3fv(m_uniform.color, 1, glm::value_ptr(kColor));
        gl.Uniform3fv(m_uniform.specularColor, 1, glm::value_ptr(kSpecularColor));
        gl.Uniform1f(m_uniform.ka, kKa);
        gl.Uniform1f(m_uniform.kd, kKd);
        gl.Uniform1f(m_uniform.ks, kKs);
        gl.Uniform1f(m_uniform.shininess, kShininess);
        gl.BindVertexArray(m_vertexArray);
        gl.DrawElements(GL_TRIANGLES, m_indexCount, GL_UNSIGNED_INT, nullptr);
        gl.Finish();
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_framebuffer);
        gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
        gl.ReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, m_pixels.data());
    }

    // The last frame as PNG into out (cleared first, its capacity kept).
    void encodePng(std::vector<std::uint8_t>& out) {
        out.clear();
        png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
        png_infop info = png_create_info_struct(png);
        if (!png || !info || setjmp(png_jmpbuf(png))) {
            png_destroy_write_struct(&png, &info);
            throw std::runtime_error("libpng failed to encode the frame");
        }
        png_set_write_fn(png, &out, appendToVector, nullptr);
        png_set_compression_level(png, 1);
        png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
        png_set_IHDR(png, info, kWidth, kHeight, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                     PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        for (int row = 0; row < kHeight; ++row) {
            // GL's rows are bottom-up and PNG's top-down; alpha (always 1) is dropped.
            const std::uint8_t* source = m_pixels.data() + std::size_t(kHeight - 1 - row) * kWidth * 4;
            for (int x = 0; x < kWidth; ++x) {
                m_rgbRow[3 * x] = source[4 * x];
                m_rgbRow[3 * x + 1] = source[4 * x + 1];
                m_rgbRow[3 * x + 2] = source[4 * x + 2];
            }
            png_write_row(png, m_rgbRow.data());
        }
        png_write_end(png, nullptr);
        png_destroy_write_struct(&png, &info);
    }

    const std::vector<std::uint8_t>& pixels() const { return m_pixels; }
    double firstFrameMs() const { return m_firstFrameMs; }
    long long triangleCount() const { return m_indexCount / 3; }
    int tessellationLevel() const { return m_level; }
    const std::string& rendererName() const { return m_rendererName; }

private:
    GLuint compileShader(GLenum type, const std::string& source) {
        const GLFunctions& gl = m_gl;
        const GLuint shader = gl.CreateShader(type);
        const char* text = source.c_str();
        gl.ShaderSource(shader, 1, &text, nullptr);
        gl.CompileShader(shader);
        GLint ok = GL_FALSE;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[2048] = {};
            gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
            throw std::runtime_error(std::string("bare loop shader: ") + log);
        }
        return shader;
    }

    GLuint buildProgram() {
        const GLFunctions& gl = m_gl;
        const GLuint program = gl.CreateProgram();
        const GLuint vertex = compileShader(GL_VERTEX_SHADER, kVertexShader);
        const GLuint fragment = compileShader(
            GL_FRAGMENT_SHADER,
            "#version 330 core\n#define LIGHT_COUNT " + std::to_string(m_lights.size()) + "\n" + kFragmentShader);
        gl.AttachShader(program, vertex);
        gl.AttachShader(program, fragment);
        gl.LinkProgram(program);
        GLint ok = GL_FALSE;
        gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
        if (!ok) {
            char log[2048] = {};
            gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
            throw std::runtime_error(std::string("bare loop program: ") + log);
        }
        gl.DeleteShader(vertex);  // the program keeps what it needs
        gl.DeleteShader(fragment);
        m_uniform.clipFromWorld = gl.GetUniformLocation(program, "u_clipFromWorld");
        m_uniform.eye = gl.GetUniformLocation(program, "u_eye");
        for (std::size_t i = 0; i < m_lights.size(); ++i) {
            const std::string index = "[" + std::to_string(i) + "]";
            m_uniform.lightPosition.push_back(gl.GetUniformLocation(program, ("u_lightPosition" + index).c_str()));
            m_uniform.lightIntensity.push_back(gl.GetUniformLocation(program, ("u_lightIntensity" + index).c_str()));
        }
        m_uniform.ambient = gl.GetUniformLocation(program, "u_ambient");
        m_uniform.color = gl.GetUniformLocation(program, "u_color");
        m_uniform.specularColor = gl.GetUniformLocation(program, "u_specularColor");
        m_uniform.ka = gl.GetUniformLocation(program, "u_ka");
        m_uniform.kd = gl.GetUniformLocation(program, "u_kd");
        m_uniform.ks = gl.GetUniformLocation(program, "u_ks");
        m_uniform.shininess = gl.GetUniformLocation(program, "u_shininess");
        return program;
    }

    void uploadMesh() {
        const GLFunctions& gl = m_gl;
        int level = 0;
        const MeshData mesh = textbookSphereMesh(level);
        GLuint buffers[3] = {};
        gl.GenVertexArrays(1, &m_vertexArray);
        gl.GenBuffers(3, buffers);
        gl.BindVertexArray(m_vertexArray);
        gl.BindBuffer(GL_ARRAY_BUFFER, buffers[0]);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.positions.size() * sizeof(float)), mesh.positions.data(),
                      GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        gl.BindBuffer(GL_ARRAY_BUFFER, buffers[1]);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.normals.size() * sizeof(float)), mesh.normals.data(),
                      GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(1);
        gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                      mesh.indices.data(), GL_STATIC_DRAW);
        gl.BindVertexArray(0);
        m_indexCount = GLsizei(mesh.indices.size());
        m_level = level;
        if (gl.GetError() != GL_NO_ERROR) throw std::runtime_error("bare loop: uploading the sphere failed");
    }

    void makeFramebuffer() {
        const GLFunctions& gl = m_gl;
        GLuint renderbuffers[2] = {};
        gl.GenRenderbuffers(2, renderbuffers);
        // 0 samples: a plain, single-sample buffer (the table has only the multisample entry point).
        gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, kWidth, kHeight);
        gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_DEPTH_COMPONENT24, kWidth, kHeight);
        gl.GenFramebuffers(1, &m_framebuffer);
        gl.BindFramebuffer(GL_FRAMEBUFFER, m_framebuffer);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers[0]);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers[1]);
        if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            throw std::runtime_error("bare loop: the framebuffer is incomplete");
        }
    }

    std::unique_ptr<GLContext> m_context;
    GLFunctions m_gl;
    std::vector<BareLight> m_lights;
    GLuint m_program = 0;
    struct {
        GLint clipFromWorld, eye, ambient, color, specularColor, ka, kd, ks, shininess;
        std::vector<GLint> lightPosition, lightIntensity;
    } m_uniform{};
    GLuint m_vertexArray = 0;
    GLsizei m_indexCount = 0;
    int m_level = 0;
    GLuint m_framebuffer = 0;
    glm::mat4 m_clipFromWorld{1.0f};
    std::vector<std::uint8_t> m_pixels;
    std::vector<std::uint8_t> m_rgbRow;
    double m_firstFrameMs = 0.0;
    std::string m_rendererName;
};

// This thread's bare loop, made at its first use.
BareLoop& threadBareLoop() {
    thread_local BareLoop* loop = nullptr;
    if (!loop) loop = new BareLoop();
    return *loop;
}

// How far the bare frame is from phongd's, found once in main().
struct ImageCheck {
    int maxChannelDifference = -1;  // in 8-bit steps, over R, G, B and A
    long long pixelsDiffering = 0;
};
ImageCheck g_check;

ImageCheck compareWithPhongd() {
    ContextOptions options;
    if (const char* name = std::getenv("PHONGD_BACKEND")) options.backend = parseBackend(name).value_or(Backend::Auto);
    // Never destroyed, like every context here.
    auto* phongdRenderer = new GLRenderer(options, Limits{});
    const Image reference = phongdRenderer->render(bench::loadTextbookScene());
    BareLoop& bare = threadBareLoop();
    bare.drawAndRead();
    const std::vector<std::uint8_t>& pixels = bare.pixels();
    if (reference.pixels != Image::Pixels::Rgba8 || reference.bytes.size() != pixels.size()) {
        throw std::runtime_error("phongd's textbook frame is not a 512x512 RGBA8 frame");
    }
    ImageCheck check;
    check.maxChannelDifference = 0;
    for (std::size_t pixel = 0; pixel < pixels.size(); pixel += 4) {
        int worst = 0;
        for (std::size_t c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(pixels[pixel + c]) - int(reference.bytes[pixel + c])));
        check.maxChannelDifference = std::max(check.maxChannelDifference, worst);
        if (worst > 0) ++check.pixelsDiffering;
    }
    return check;
}

void addCommonCounters(benchmark::State& state) {
    state.counters["max_diff_vs_phongd"] = g_check.maxChannelDifference;  // in 1/255 steps
    state.counters["pixels_differing"] = double(g_check.pixelsDiffering);
}

void BM_BareFrame(benchmark::State& state) {
    BareLoop& loop = threadBareLoop();
    std::vector<std::uint8_t> png;
    for (auto _ : state) {
        loop.drawAndRead();
        loop.encodePng(png);
        benchmark::DoNotOptimize(png.data());
    }
    state.SetItemsProcessed(state.iterations());
    if (state.thread_index() == 0) {
        state.counters["png_bytes"] = double(png.size());
        addCommonCounters(state);
    }
}

void BM_BareDrawReadback(benchmark::State& state) {
    BareLoop& loop = threadBareLoop();
    for (auto _ : state) {
        loop.drawAndRead();
        benchmark::DoNotOptimize(loop.pixels().data());
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["triangles"] = double(loop.triangleCount());
    state.counters["tessellation_level"] = loop.tessellationLevel();
    state.counters["first_frame_ms"] = loop.firstFrameMs();  // this context's compile + JIT + first draw
    addCommonCounters(state);
    state.SetLabel(loop.rendererName());
}

// Draw + readback with range(0) point lights on the ring of
// bench::ringOfPointLights, the same lights phongd_specialisation_bench's
// point_lights_N scenes hold: the difference between counts is the cost of a light.
void BM_BareDrawReadbackLights(benchmark::State& state) {
    static std::map<int, BareLoop*> loops;  // never destroyed, like every context here
    const int count = int(state.range(0));
    BareLoop*& loop = loops[count];
    if (!loop) {
        std::vector<BareLight> lights;
        for (const PointLight& light : bench::ringOfPointLights(count)) {
            lights.push_back({glm::vec3(light.position), glm::vec3(light.intensity)});
        }
        loop = new BareLoop(lights);
    }
    for (auto _ : state) {
        loop->drawAndRead();
        benchmark::DoNotOptimize(loop->pixels().data());
    }
}

}  // namespace

// Process CPU time (every thread, llvmpipe's rasterizer threads included) as
// the CPU column: what a frame costs the machine, which a loaded machine
// stretches less than it stretches the wall clock.
BENCHMARK(BM_BareFrame)
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(2.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareDrawReadback)->UseRealTime()->MeasureProcessCPUTime()->MinTime(1.0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareDrawReadbackLights)
    ->Arg(1)
    ->Arg(4)
    ->Arg(16)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(0.5)
    ->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    phongd::retainFreedFrameMemory();  // the allocator policy phongd runs with: compare code, not malloc settings
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    try {
        g_check = compareWithPhongd();
    } catch (const std::exception& error) {
        std::fprintf(stderr, "phongd_bare_loop_bench: %s\n", error.what());
        return 1;
    }
    BareLoop& loop = threadBareLoop();
    std::fprintf(stderr,
                 "bare loop vs GLRenderer, textbook frame on %s: max channel difference %d/255, %lld pixels differ; "
                 "%lld triangles (level %d); first frame %.1f ms\n",
                 loop.rendererName().c_str(), g_check.maxChannelDifference, g_check.pixelsDiffering,
                 loop.triangleCount(), loop.tessellationLevel(), loop.firstFrameMs());
    if (g_check.maxChannelDifference > 1) {
        std::fprintf(stderr, "phongd_bare_loop_bench: the bare loop does not draw phongd's frame; no figures\n");
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
