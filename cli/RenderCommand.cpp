#include "RenderCommand.h"

#include "CliSupport.h"
#include "ExitCodes.h"
#include "ImageEncoder.h"
#include "Milliseconds.h"
#include "PlanText.h"
#include "SceneRenderer.h"

#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace phongd {

namespace {

// The output's name decides the format where the scene names none; where
// both say, they must agree. Returns an empty string, or why not.
std::string fitFormatToOutput(Scene& scene, const std::string& outputPath) {
    if (outputPath == "-") return {};
    std::string extension = std::filesystem::path(outputPath).extension().string();
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (extension.empty()) return {};
    const char* named[] = {"png", "png16", "exr"};
    const std::string given = named[int(scene.image.format)];
    if (extension == ".exr") {
        if (scene.image.formatGiven && scene.image.format != ImageFormat::Exr) {
            return outputPath + " is an EXR file, but the scene's /image/format is \"" + given + "\"";
        }
        if (scene.image.encoding != Encoding::Linear) {
            return outputPath + " is an EXR file, which stores linear intensity, but the scene's /image/encoding is \"srgb\"";
        }
        scene.image.format = ImageFormat::Exr;
        return {};
    }
    if (extension == ".png") {
        if (scene.image.format == ImageFormat::Exr) {
            return outputPath + " is a PNG file, but the scene's /image/format is \"exr\"";
        }
        return {};
    }
    return outputPath + ": phongd writes PNG (.png) or OpenEXR (.exr) images, or - for standard output";
}

}  // namespace

int runRenderCommand(const RenderCommandOptions& options) {
    const Limits& limits = options.limits;
    int exitCode = 0;
    std::optional<Scene> scene = loadScene(options.scenePath, limits, exitCode);
    if (!scene) return exitCode;
    if (const std::string mismatch = fitFormatToOutput(*scene, options.outputPath); !mismatch.empty()) {
        std::cerr << "phongd: -o " << mismatch << "\n";
        return kExitUsage;
    }
    return runReportingFailures(options.scenePath, "render", [&] {
        // One frame: compile only the programs this scene needs, no warm-up.
        SceneRenderer renderer(options.context, limits, GLRendererOptions::oneFrame());
        FrameTimings timings;
        const Image image = renderer.render(*scene, Readback::ForOutput, &timings);
        // What "auto" chose and what it warns of: the same as the service's
        // Phongd-Plan and Phongd-Warning headers. The reference has no plan.
        if (scene->render.shading != ShadingMethod::Reference) {
            const ScenePlan& plan = renderer.gl().lastPlan();
            std::cerr << "phongd: plan: " << planSummary(plan) << "\n";
            if (options.verbose) {
                for (const std::string& line : planDetailLines(*scene, plan)) std::cerr << "phongd:   " << line << "\n";
            }
            for (const std::string& line : planWarningLines(plan)) std::cerr << "phongd: warning: " << line << "\n";
        }
        const auto encodeStart = std::chrono::steady_clock::now();
        const EncodedImage encoded = encodeImage(image, scene->image);
        const auto encodeEnd = std::chrono::steady_clock::now();
        if (std::string why; !writeOutput(options.outputPath, encoded.bytes, &why)) {
            std::cerr << "phongd: cannot write " << options.outputPath << ": " << why << "\n";
            return kExitCantCreate;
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
