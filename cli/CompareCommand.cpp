#include "CompareCommand.h"

#include "CliSupport.h"
#include "ExitCodes.h"
#include "ComparisonJson.h"
#include "PlanText.h"
#include "SceneComparison.h"

#include <algorithm>
#include <iostream>
#include <optional>
#include <vector>

namespace phongd {

int runCompareCommand(const CompareCommandOptions& options) {
    const Limits& limits = options.limits;
    int exitCode = 0;
    const std::optional<Scene> scene = loadScene(options.scenePath, limits, exitCode);
    if (!scene) return exitCode;
    if (scene->render.shading == ShadingMethod::Reference) {
        std::cerr << sceneName(options.scenePath)
                  << ": /render/shading: compare needs \"auto\", \"flat\", \"gouraud\" or \"phong\" to compare with the reference\n";
        return kExitInvalidScene;
    }
    return runReportingFailures(options.scenePath, "compare", [&] {
        GLRenderer renderer(options.context, limits, GLRendererOptions::oneFrame());
        // With render.verify, the frame the loop ends on (VerifiedRender.h), as a render would answer it.
        std::optional<VerifiedFrame> verified;
        Comparison comparison;
        if (scene->render.verify) {
            VerifiedComparison loop = compareVerified(renderer, *scene, limits);
            comparison = std::move(loop.comparison);
            verified = std::move(loop.frame);
        } else {
            comparison = compareWithReference(renderer, *scene);
        }
        // In the JSON too (plan.warning); on stderr for the person at the terminal.
        for (const std::string& line : planWarningLines(comparison.plan)) std::cerr << "phongd: warning: " << line << "\n";
        // Repeats time the scene as given; a verified frame's scene is the loop's own.
        if (options.repeat > 1 && !verified) {
            std::vector<double> times;
            for (int i = 0; i < options.repeat; ++i) {
                FrameTimings timings;
                renderer.render(*scene, Readback::Float, &timings);
                times.push_back(timings.drawMs + timings.readbackMs);
            }
            std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
            comparison.methodMs = times[times.size() / 2];
        }
        nlohmann::json answer = comparisonJson(comparison);
        answer["time_ms"]["method_runs"] = verified ? 1 : std::max(options.repeat, 1);
        if (verified) answer["verify"] = verificationJson(*verified, scene->render.maxError);
        std::cout << answer.dump(2) << "\n";
        std::string why;
        if (!options.heatmapPath.empty() && !writeOutput(options.heatmapPath, heatmapPng(comparison), &why)) {
            std::cerr << "phongd: cannot write " << options.heatmapPath << ": " << why << "\n";
            return kExitCantCreate;
        }
        return 0;
    });
}

}  // namespace phongd
