#pragma once
// `phongd compare SCENE.json [--heatmap MAP.png]`: the scene's method against
// the reference renderer, as JSON on standard output.
#include "Limits.h"
#include "context/GLContext.h"

#include <string>

namespace phongd {

struct CompareCommandOptions {
    std::string scenePath;  // "-" reads standard input
    std::string heatmapPath;  // empty: none
    int repeat = 1;           // > 1: time_ms.method is the median of this many renders
    ContextOptions context;
    Limits limits;  // the limit flags (LimitTable.h), as `phongd serve` takes them
};

// ExitCodes.h: 0 compared, 2 invalid scene, 66 unreadable, 70 failed, 73 heat map not written.
int runCompareCommand(const CompareCommandOptions& options);

}  // namespace phongd
