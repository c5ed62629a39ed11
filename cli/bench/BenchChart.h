#pragma once
// The chart of `phongd bench`: frame time against interior error on log
// axes, one series per method, the Pareto front as a line, the planner's
// choice for each budget marked, the budgets as horizontal lines. Drawn by
// gnuplot (docs/accuracy.md says why), to SVG or PNG by the file's extension.
#include "BenchRows.h"

#include <string>
#include <vector>

namespace phongd {

struct BenchChartLabels {
    std::string title;      // the scene and the machine
    int repeats = 1;        // for the time axis's label
    std::vector<std::string> budgets;  // as given: "0.5/255", "0.01"; drawn as lines
};

// True for a path the chart can be written to: .svg or .png.
bool isBenchChartPath(const std::string& path);

// Writes the chart of rows (one scene's) to path, whole or not at all.
// Returns an empty string, or what went wrong (gnuplot missing or failing).
std::string drawBenchChart(const std::vector<BenchRow>& rows, const BenchChartLabels& labels,
                           const std::string& path);

// A budget as given on the command line, "0.002" or "0.5/255", in intensity
// units; -1 where it is not a positive number of either form.
double parseBudget(const std::string& text);

}  // namespace phongd
