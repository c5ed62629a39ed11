#pragma once
// `phongd bench SCENE... --csv OUT.csv [--chart OUT.svg|OUT.png]`: every
// combination of method, tessellation level and area-light samples (and, for
// "auto", each budget) drawn, timed and measured against the reference; one
// CSV row per run, and the speed-versus-accuracy chart (docs/accuracy.md).
#include "Limits.h"
#include "context/GLContext.h"

#include <string>
#include <vector>

namespace phongd {

struct BenchCommandOptions {
    std::vector<std::string> scenePaths;
    std::vector<std::string> methods{"flat", "gouraud", "phong", "auto"};
    std::vector<int> levels{4, 8, 16, 32, 64, 128};
    std::vector<int> samples{1, 4, 16, 64};  // swept only in scenes with area lights
    std::vector<std::string> budgets;       // for "auto"; empty: each scene's own max_error
    int repeat = 5;                         // timed frames per run, after one untimed
    std::string csvPath;
    std::string chartPath;  // empty: no chart; with several scenes, one per scene (OUT-scene.svg)
    ContextOptions context;
    Limits limits;  // the limit flags (LimitTable.h), as `phongd serve` takes them
};

// ExitCodes.h: kExitOk, kExitInvalidScene, kExitNoInput, kExitCantCreate (the
// CSV), kExitFailure (no context, the chart), kExitInterrupted by SIGINT (the
// rows done so far are kept in the CSV and charted).
int runBenchCommand(const BenchCommandOptions& options);

// The chart's path for one scene of several: OUT.svg -> OUT-scene.svg.
std::string benchChartPathFor(const std::string& chartPath, const std::string& scene, bool severalScenes);

}  // namespace phongd
