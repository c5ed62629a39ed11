#include "RenderCommand.h"

#include "CliSupport.h"
#include "ImageEncoder.h"
#include "Milliseconds.h"
#include "SceneRenderer.h"

#include <chrono>
#include <iostream>

namespace phongd {

int runRenderCommand(const RenderCommandOptions& options) {
    const Limits limits;
    int exitCode = 0;
    const std::optional<Scene> scene = loadScene(options.scenePath, limits, exitCode);
    if (!scene) return exitCode;
    return runReportingFailures(options.scenePath, "render", [&] {
        // One frame: compile only the programs this scene needs, no warm-up.
        SceneRenderer renderer(options.context, limits, GLRendererOptions::oneFrame());
        FrameTimings timings;
        const Image image = renderer.render(*scene, Readback::ForOutput, &timings);
        const auto encodeStart = std::chrono::steady_clock::now();
        const EncodedImage encoded = encodeImage(image, scene->image);
        const auto encodeEnd = std::chrono::steady_clock::now();
        if (!writeOutput(options.outputPath, encoded.bytes)) {
            std::cerr << "phongd: cannot write " << options.outputPath << "\n";
            return 1;
        }
        if (options.verbose) {
            const GLInfo& info = renderer.info();
            std::cerr << "phongd: " << info.backend << ", " << info.renderer << " (" << info.version << ")\n"
                      << "phongd: draw " << timings.drawMs << " ms, readback " << timings.readbackMs << " ms, encode "
                      << millisecondsBetween(encodeStart, encodeEnd) << " ms, " << encoded.bytes.size() << " bytes\n";
        }
        return 0;
    });
}

}  // namespace phongd
