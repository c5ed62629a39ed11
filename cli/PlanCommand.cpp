#include "PlanCommand.h"

#include "CliSupport.h"
#include "PlanJson.h"
#include "PlanText.h"

#include <iostream>

namespace phongd {

int runPlanCommand(const PlanCommandOptions& options) {
    const Limits& limits = options.limits;
    int exitCode = 0;
    const std::optional<Scene> scene = loadScene(options.scenePath, limits, exitCode);
    if (!scene) return exitCode;
    const ScenePlan plan = planScene(*scene, limits);
    if (options.text) {
        std::cout << planText(*scene, plan);
        return 0;
    }
    std::cout << planJson(plan).dump(2) << "\n";
    // The JSON carries them too; a person reading the terminal sees them here.
    for (const std::string& line : planWarningLines(plan)) std::cerr << "phongd: warning: " << line << "\n";
    return 0;
}

}  // namespace phongd
