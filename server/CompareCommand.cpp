#include "CompareCommand.h"

#include "CliSupport.h"
#include "ComparisonJson.h"
#include "RenderError.h"
#include "SceneComparison.h"

#include <iostream>

namespace phongd {

int runCompareCommand(const CompareCommandOptions& options) {
    const Limits limits;
    int exitCode = 0;
    const std::optional<Scene> scene = loadScene(options.scenePath, limits, exitCode);
    if (!scene) return exitCode;
    if (scene->render.shading == ShadingMethod::Reference) {
        std::cerr << "phongd: " << options.scenePath
                  << ": /render/shading: compare needs \"flat\", \"gouraud\" or \"phong\" to compare with the reference\n";
        return 2;
    }
    try {
        GLRenderer renderer(options.context, limits);
        const Comparison comparison = compareWithReference(renderer, *scene);
        std::cout << comparisonJson(comparison).dump(2) << "\n";
        if (!options.heatmapPath.empty() && !writeOutput(options.heatmapPath, heatmapPng(comparison))) {
            std::cerr << "phongd: cannot write " << options.heatmapPath << "\n";
            return 1;
        }
        return 0;
    } catch (const RenderError& error) {
        if (error.kind() == RenderError::Kind::Scene) {
            std::cerr << "phongd: " << options.scenePath << ": " << error.pointer() << ": " << error.what() << "\n";
            return 2;
        }
        std::cerr << "phongd: compare failed: " << error.what() << "\n";
    } catch (const std::exception& error) {
        std::cerr << "phongd: " << error.what() << "\n";
    }
    return 1;
}

}  // namespace phongd
