#include "BenchRows.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace phongd {

namespace {

std::string number(double value, const char* format = "%.6g") {
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (std::isnan(value)) return "nan";
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

std::string csvField(const std::string& field) {
    if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
    std::string quoted = "\"";
    for (char c : field) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

}  // namespace

const std::vector<std::string>& benchCsvColumns() {
    static const std::vector<std::string> columns{
        "scene",        "method",        "level",         "samples",       "budget",      "plan",
        "triangles",    "render_ms",     "frame_ms",      "repeats",       "interior_max", "interior_mean",
        "interior_rms", "interior_psnr", "all_max",       "predicted_max", "pareto",      "backend",
        "gl_renderer",  "commit"};
    return columns;
}

std::string benchCsv(const std::vector<BenchRow>& rows) {
    std::string text;
    const std::vector<std::string>& columns = benchCsvColumns();
    for (std::size_t i = 0; i < columns.size(); ++i) text += (i ? "," : "") + columns[i];
    text += "\n";
    for (const BenchRow& row : rows) {
        const std::vector<std::string> fields{row.scene,
                                              row.method,
                                              row.level,
                                              row.samples,
                                              row.budget,
                                              row.plan,
                                              std::to_string(row.triangles),
                                              number(row.renderMs, "%.4f"),
                                              number(row.frameMs, "%.4f"),
                                              std::to_string(row.repeats),
                                              number(row.interiorMax, "%.7f"),
                                              number(row.interiorMean, "%.7f"),
                                              number(row.interiorRms, "%.7f"),
                                              number(row.interiorPsnr, "%.3f"),
                                              number(row.allMax, "%.7f"),
                                              number(row.predictedMax, "%.7f"),
                                              row.pareto ? "1" : "0",
                                              row.backend,
                                              row.glRenderer,
                                              row.commit};
        for (std::size_t i = 0; i < fields.size(); ++i) text += (i ? "," : "") + csvField(fields[i]);
        text += "\n";
    }
    return text;
}

std::vector<bool> paretoFront(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<bool> front(x.size(), true);
    for (std::size_t i = 0; i < x.size(); ++i) {
        for (std::size_t j = 0; j < x.size() && front[i]; ++j) {
            const bool asGood = x[j] <= x[i] && y[j] <= y[i];
            const bool better = x[j] < x[i] || y[j] < y[i];
            if (asGood && better) front[i] = false;
        }
    }
    return front;
}

void markParetoFront(std::vector<BenchRow>& rows) {
    std::map<std::string, std::vector<std::size_t>> byScene;
    for (std::size_t i = 0; i < rows.size(); ++i) byScene[rows[i].scene].push_back(i);
    for (const auto& [scene, members] : byScene) {
        std::vector<double> x, y;
        for (std::size_t i : members) {
            x.push_back(rows[i].renderMs);
            // Errors closer than kErrorResolution are the GL path's float
            // rounding, not a method's: compared as equal, so that a finer
            // level does not join the front for a difference of 1e-7.
            y.push_back(std::round(rows[i].interiorMax / kErrorResolution) * kErrorResolution);
        }
        const std::vector<bool> front = paretoFront(x, y);
        for (std::size_t k = 0; k < members.size(); ++k) rows[members[k]].pareto = front[k];
    }
}

}  // namespace phongd
