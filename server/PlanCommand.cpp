#include "PlanCommand.h"

#include "CliSupport.h"
#include "PlanJson.h"

#include <iostream>

namespace phongd {

int runPlanCommand(const PlanCommandOptions& options) {
    const Limits limits;
    int exitCode = 0;
    const std::optional<Scene> scene = loadScene(options.scenePath, limits, exitCode);
    if (!scene) return exitCode;
    std::cout << planJson(planScene(*scene, limits)).dump(2) << "\n";
    return 0;
}

}  // namespace phongd
