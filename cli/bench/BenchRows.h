#pragma once
// The rows of `phongd bench`: one per run (a scene drawn with one method,
// level, area-light sample count or budget), the CSV they are written as, and
// which of them lie on the speed-versus-accuracy Pareto front.
#include <string>
#include <vector>

namespace phongd {

struct BenchRow {
    std::string scene;      // the scene file's name without folder or .json
    std::string method;     // "flat", "gouraud", "phong" or "auto"
    std::string level;      // the tessellation level, or "auto"
    std::string samples;    // each area light's samples, "auto", or empty: no area light
    std::string budget;     // render.max_error of an "auto" row, as given; empty otherwise
    std::string plan;       // ScenePlan::header(): what was drawn
    long long triangles = 0;  // drawn, over the visible objects
    double renderMs = 0.0;  // median of the repeats: draw + readback
    double frameMs = 0.0;   // median of the repeats: plan, upload, draw, readback and PNG encoding
    int repeats = 0;
    double interiorMax = 0.0;  // against the reference, intensity units (1 = white)
    double interiorMean = 0.0;
    double interiorRms = 0.0;
    double interiorPsnr = 0.0;  // dB; infinite where the images agree exactly
    double allMax = 0.0;        // over every pixel, silhouettes included
    double predictedMax = 0.0;  // the planner's prediction of interiorMax
    bool pareto = false;        // on the scene's front: markParetoFront
    std::string backend;
    std::string glRenderer;
    std::string commit;
};

// The CSV's columns, in order (docs/accuracy.md lists them).
const std::vector<std::string>& benchCsvColumns();

// The CSV text: a header line and one line per row; fields with a comma,
// quote or line break are quoted.
std::string benchCsv(const std::vector<BenchRow>& rows);

// For points (x, y), both to be minimised: true where no other point is at
// least as good in both and better in one. Equal points do not dominate each
// other, so duplicates on the front are all on it.
std::vector<bool> paretoFront(const std::vector<double>& x, const std::vector<double>& y);

// Sets BenchRow::pareto per scene, by render time and interior max error,
// the errors rounded to kErrorResolution first.
void markParetoFront(std::vector<BenchRow>& rows);
// 1e-5 intensity (1/400 of an 8-bit step): ten times the float rounding the
// GL path's exact pixels show against the reference (about 1e-6).
constexpr double kErrorResolution = 1e-5;

}  // namespace phongd
