#pragma once
// Renders a Scene with OpenGL: flat, Gouraud or Phong shading, with whatever
// method, level and area-light samples the planner (Planner.h) chooses for
// the scene's "auto" fields.
//
// Thread: a GLRenderer makes its context on the thread that constructs it and
// must be used and destroyed on that thread only (a render worker owns one).
// Several renderers may share a thread: each makes its context current first.
// It keeps, across frames: the context, a cache of programs specialised to
// the scenes drawn (compiled at first use; the commonest warmed at
// construction, since llvmpipe JIT-compiles a program at its first draw), the
// meshes of tessellated primitives and of inline meshes (by their content
// digest, so a mesh sent again is not uploaded again), and the framebuffers
// of the last size.
#include "FaceCulling.h"
#include "FrameAnalysis.h"
#include "Image.h"
#include "Limits.h"
#include "Planner.h"
#include "RenderControl.h"
#include "Scene.h"
#include "SurfaceProgram.h"
#include "context/GLContext.h"

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace phongd {

class GpuMesh;
enum class MeshForm;
struct MeshData;
class RenderTarget;

struct FrameTimings {
    double drawMs = 0.0;      // uniforms, draws, until GL has finished
    double readbackMs = 0.0;  // resolve and glReadPixels
    long long triangles = 0;  // tessellated triangles of the objects drawn (each once, however many bands)
};

struct GLInfo {
    std::string backend;  // GLContext::description()
    std::string vendor;
    std::string renderer;
    std::string version;
    int maxSamples = 1;
    // GL 4.5 or ARB_clip_control: the frame is drawn with reversed-Z (DepthMapping.h).
    bool clipControl = false;
};

struct GLRendererOptions {
    // Draw one small frame with each of the commonest program variants at
    // construction (a render worker); off for a one-frame process.
    bool warmUp = true;
    // Programs specialised to each scene, back faces of closed surfaces culled.
    // Off: one general program per method for every scene, nothing culled; the
    // baseline that specialisation is tested and measured against.
    bool specialise = true;
    // Reversed-Z into the float depth buffer where the driver has glClipControl.
    // Off, or without it: GL's own depth convention, near and far fitted to
    // the visible objects (the fallback, tested on every driver through this).
    bool reversedDepth = true;

    // A process that draws one frame: no warm-up.
    static GLRendererOptions oneFrame() {
        GLRendererOptions options;
        options.warmUp = false;
        return options;
    }
};

// What the caller needs back: 8-bit where the output is an 8-bit linear PNG
// (GL does the round(255·I)), float otherwise.
enum class Readback { ForOutput, Float };

class GLRenderer {
public:
    // Throws ContextError when no context can be made, RenderError when the
    // programs do not build.
    GLRenderer(const ContextOptions& options, const Limits& limits, const GLRendererOptions& rendererOptions = {});
    ~GLRenderer();
    GLRenderer(const GLRenderer&) = delete;
    GLRenderer& operator=(const GLRenderer&) = delete;

    // Throws RenderError: Scene (over a limit: pointer and detail), OutOfMemory,
    // Internal; Expired or Cancelled when the control says stop.
    // The first form plans the frame with this renderer's limits; the second
    // draws a frame already planned (planFrame, with the same limits), so a
    // caller that needs the plan or its cost first works it out only once.
    Image render(const Scene& scene, Readback readback = Readback::ForOutput, FrameTimings* timings = nullptr,
                 const RenderControl& control = {});
    Image render(const Scene& scene, const PlannedFrame& frame, Readback readback = Readback::ForOutput,
                 FrameTimings* timings = nullptr, const RenderControl& control = {});
    const Limits& limits() const { return m_limits; }

    const GLInfo& info() const { return m_info; }
    // What the last frame drew: the planner's choices for its "auto" fields
    // and the predicted error of every object.
    const ScenePlan& lastPlan() const { return m_lastPlan; }
    // Programs compiled so far and kept: for tests and benchmarks.
    std::size_t cachedProgramCount() const { return m_programs.size(); }
    // Bytes of the tessellated meshes kept between frames, and their cap.
    std::size_t cachedMeshBytes() const { return m_meshBytes; }
    static constexpr std::size_t kMeshCacheBytes = std::size_t(96) << 20;
    // Meshes prepared and uploaded so far (a cache miss each): for tests.
    std::size_t meshUploadCount() const { return m_meshUploads; }
    // The most mesh memory the last frame held at once, counted: the cached
    // meshes' GL bytes, and, while a mesh was made, its CPU-side form, its GL
    // copy and its upload's staging (GpuMesh::stagingBytes()).
    std::size_t lastFrameMeshPeakBytes() const { return m_frameMeshPeakBytes; }

private:
    struct PreparedObject;

    struct CachedProgram {
        std::unique_ptr<SurfaceProgram> program;
        unsigned long long lastFrame = 0;  // the frame that last drew with it
    };

    SurfaceProgram& program(const ProgramVariant& variant);
    struct CachedMesh {
        std::unique_ptr<GpuMesh> mesh;
        unsigned long long lastFrame = 0;
        // Inline meshes only: what preparing it found, so a cache hit skips that too.
        glm::dvec3 offset{0.0};  // recentre()'s: into the object's matrix
        MeshClosure closure = MeshClosure::Open;
    };

    const GpuMesh& primitiveMesh(const Object& object, int level, bool flat);
    // An inline mesh prepared (normals, recentred, flattened where flat) and
    // uploaded, by its content digest; valid for this frame.
    const CachedMesh& contentMesh(const TriangleMesh& mesh, bool flat);
    // Uploads a mesh for the cache, older meshes first making room for it
    // (trimMeshCache), its bytes counted.
    std::unique_ptr<GpuMesh> upload(const MeshData& mesh, MeshForm form);
    void noteMeshBytes(std::size_t bytes);
    // Drops the meshes drawn longest ago, none drawn in keepFrame or later,
    // until the cache, with reserveBytes more, is within its byte cap.
    void trimMeshCache(unsigned long long keepFrame, std::size_t reserveBytes = 0);
    // The end of every frame: the cache trimmed to its cap, and GL made to let
    // go of the meshes dropped from it.
    void finishFrame();
    void warmUp();

    std::unique_ptr<GLContext> m_context;
    std::unique_ptr<GLFunctions> m_gl;
    Limits m_limits;
    GLRendererOptions m_options;
    GLInfo m_info;
    std::map<ProgramVariant, CachedProgram> m_programs;
    unsigned long long m_frame = 0;
    ScenePlan m_lastPlan;
    std::map<std::string, CachedMesh> m_primitiveMeshes;
    std::size_t m_meshBytes = 0;
    std::size_t m_meshUploads = 0;
    std::size_t m_frameMeshPeakBytes = 0;
    bool m_droppedSinceDraw = false;      // a mesh dropped from the cache since GL last let go of buffers
    std::unique_ptr<GpuMesh> m_releaseMesh;  // drawn to make it let go (finishFrame)
    std::unique_ptr<RenderTarget> m_target;
    std::unique_ptr<GLBuffer> m_areaSamples;  // the AreaSamples uniform block, full size
    PFNGLCLIPCONTROLPROC m_clipControl = nullptr;  // set where GLInfo::clipControl
};

}  // namespace phongd
