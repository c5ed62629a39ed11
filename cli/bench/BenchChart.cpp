#include "BenchChart.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

extern char** environ;

namespace phongd {

namespace {

bool endsWith(const std::string& text, const std::string& tail) {
    return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// A gnuplot string literal: single quotes, a quote doubled.
std::string quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        if (c == '\'') out += '\'';
        if (c != '\n' && c != '\r') out += c;
    }
    return out + "'";
}

// Errors in 1/255 on the log axis: an exact 0 can't be drawn, so it is drawn
// at the axis' floor (the label says so).
constexpr double kErrorFloor = 0.01;

double errorAxisValue(double intensity) { return std::max(255.0 * intensity, kErrorFloor); }

struct Series {
    const char* method;
    const char* colour;
    int pointType;
};

constexpr Series kSeries[] = {{"flat", "#d62728", 9}, {"gouraud", "#1f77b4", 7}, {"phong", "#2ca02c", 5}};

std::string datablock(const std::string& name, const std::vector<const BenchRow*>& rows, bool budgetLabels) {
    std::string text = "$" + name + " << EOD\n";
    for (const BenchRow* row : rows) {
        std::string label = budgetLabels ? row->budget : row->level;
        if (!budgetLabels && !row->samples.empty()) label += " s" + row->samples;
        char line[256];
        std::snprintf(line, sizeof line, "%.6g %.6g \"%s\"\n", row->renderMs, errorAxisValue(row->interiorMax),
                      label.c_str());
        text += line;
    }
    return text + "EOD\n";
}

// Runs gnuplot on the script; returns its exit status, or -1 with errno set
// where it could not be started.
int runGnuplot(const std::string& scriptPath) {
    const char* gnuplot = std::getenv("PHONGD_GNUPLOT");
    std::string program = gnuplot && *gnuplot ? gnuplot : "gnuplot";
    std::vector<char*> argv{program.data(), const_cast<char*>(scriptPath.c_str()), nullptr};
    pid_t child = 0;
    const int spawned = posix_spawnp(&child, program.c_str(), nullptr, nullptr, argv.data(), environ);
    if (spawned != 0) {
        errno = spawned;
        return -1;
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

bool isBenchChartPath(const std::string& path) { return endsWith(path, ".svg") || endsWith(path, ".png"); }

double parseBudget(const std::string& text) {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str()) return -1.0;
    double budget = value;
    if (std::strcmp(end, "/255") == 0) {
        budget = value / 255.0;
    } else if (*end != '\0') {
        return -1.0;
    }
    return std::isfinite(budget) && budget > 0.0 ? budget : -1.0;
}

std::string drawBenchChart(const std::vector<BenchRow>& rows, const BenchChartLabels& labels,
                           const std::string& path) {
    if (rows.empty()) return "no rows to chart";
    const bool svg = endsWith(path, ".svg");
    const std::filesystem::path target(path);
    const std::string partial = path + ".partial" + (svg ? ".svg" : ".png");
    const std::string scriptPath = path + ".partial.gp";

    std::string script;
    script += svg ? "set terminal svg size 1000,660 dynamic noenhanced font 'sans,12' background rgb 'white'\n"
                  : "set terminal pngcairo size 1300,860 noenhanced font 'sans,12' background rgb 'white'\n";
    script += "set output " + quoted(partial) + "\n";
    script += "set title " + quoted(labels.title) + "\n";
    // Tics at 1, 2 and 5 of every decade: a sweep often spans less than two
    // decades, where gnuplot's log tics would label one or two values.
    std::string tics;
    for (double decade = 1e-3; decade < 1e6; decade *= 10.0) {
        for (double step : {1.0, 2.0, 5.0}) {
            char tic[32];
            std::snprintf(tic, sizeof tic, "%s%g", tics.empty() ? "" : ", ", step * decade);
            tics += tic;
        }
    }
    script += "set logscale xy\nset format x '%g'\nset format y '%g'\n";
    script += "set xtics (" + tics + ")\nset ytics (" + tics + ")\nset mxtics 10\nset mytics 10\n";
    script += "set xlabel " + quoted("render time per frame, ms (draw + readback, median of " +
                                     std::to_string(labels.repeats) + ")") + "\n";
    char ylabel[160];
    std::snprintf(ylabel, sizeof ylabel, "interior max error against the reference, /255 (below %g drawn at it)", kErrorFloor);
    script += "set ylabel " + quoted(ylabel) + "\n";
    script += "set label 'point labels: the level;' at graph 1.03, graph 0.62 left font ',10'\n";
    script += "set label 'sN: N area-light samples' at graph 1.03, graph 0.58 left font ',10'\n";
    script += "set key outside right top box opaque\nset grid xtics ytics mxtics mytics lc rgb '#e4e4e4'\n";
    // The ranges from the points and budgets, with a margin: gnuplot's own
    // autoscale on log axes widens to whole decades, wasting most of the plot.
    double xMin = rows.front().renderMs, xMax = xMin;
    double yMin = errorAxisValue(rows.front().interiorMax), yMax = yMin;
    for (const BenchRow& row : rows) {
        xMin = std::min(xMin, row.renderMs);
        xMax = std::max(xMax, row.renderMs);
        yMin = std::min(yMin, errorAxisValue(row.interiorMax));
        yMax = std::max(yMax, errorAxisValue(row.interiorMax));
    }
    for (const std::string& budget : labels.budgets) {
        const double value = parseBudget(budget);
        if (value <= 0.0) continue;
        yMin = std::min(yMin, errorAxisValue(value));
        yMax = std::max(yMax, errorAxisValue(value));
    }
    char ranges[160];
    std::snprintf(ranges, sizeof ranges, "set xrange [%.6g:%.6g]\nset yrange [%.6g:%.6g]\n", xMin / 1.3,
                  xMax * 1.3, yMin / 1.8, yMax * 1.8);
    script += ranges;

    std::vector<std::string> plots;
    for (const Series& series : kSeries) {
        std::vector<const BenchRow*> members;
        for (const BenchRow& row : rows) {
            if (row.method == series.method) members.push_back(&row);
        }
        if (members.empty()) continue;
        script += datablock(series.method, members, false);
        const std::string colour = quoted(series.colour);
        plots.push_back("$" + std::string(series.method) + " using 1:2 with points pt " +
                        std::to_string(series.pointType) + " ps 1.0 lc rgb " + colour + " title " +
                        quoted(series.method));
        plots.push_back("$" + std::string(series.method) + " using 1:2:3 with labels offset char 0.9,0.5 font ',8' tc rgb " +
                        colour + " notitle");
    }

    std::vector<const BenchRow*> front;
    for (const BenchRow& row : rows) {
        if (row.pareto) front.push_back(&row);
    }
    std::sort(front.begin(), front.end(), [](const BenchRow* a, const BenchRow* b) {
        return a->renderMs < b->renderMs || (a->renderMs == b->renderMs && a->interiorMax > b->interiorMax);
    });
    if (!front.empty()) {
        script += datablock("front", front, false);
        plots.push_back("$front using 1:2 with lines lw 2 lc rgb '#555555' title 'Pareto front'");
    }

    std::vector<const BenchRow*> planned;
    for (const BenchRow& row : rows) {
        if (row.method == "auto") planned.push_back(&row);
    }
    if (!planned.empty()) {
        script += datablock("auto", planned, true);
        plots.push_back("$auto using 1:2 with points pt 4 ps 2.2 lw 2 lc rgb 'black' title 'auto: the planner, per budget'");
        plots.push_back("$auto using 1:2:3 with labels offset char -1.5,-1.1 font ',9' tc rgb 'black' notitle");
    }

    for (const std::string& budget : labels.budgets) {
        const double value = parseBudget(budget);
        if (value <= 0.0) continue;
        char line[160];
        std::snprintf(line, sizeof line, "%.6g with lines dt 2 lw 1.5 lc rgb '#9467bd' title %s", 255.0 * value,
                      quoted("budget " + budget).c_str());
        plots.push_back(line);
    }

    script += "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) script += (i ? ", \\\n     " : "") + plots[i];
    script += "\nunset output\n";

    {
        std::ofstream file(scriptPath, std::ios::binary | std::ios::trunc);
        file << script;
        if (!file.flush()) return "cannot write " + scriptPath;
    }
    const int status = runGnuplot(scriptPath);
    std::error_code ignored;
    if (status == -1) {
        const std::string why = std::strerror(errno);
        std::filesystem::remove(scriptPath, ignored);
        return "cannot run gnuplot (" + why + "): install it (apt-get install gnuplot-nox), or leave out --chart";
    }
    std::filesystem::remove(scriptPath, ignored);
    if (status != 0 || !std::filesystem::exists(partial)) {
        std::filesystem::remove(partial, ignored);
        return "gnuplot failed (exit status " + std::to_string(status) + ")";
    }
    std::error_code renamed;
    std::filesystem::rename(partial, target, renamed);
    if (renamed) {
        std::filesystem::remove(partial, ignored);
        return "cannot write " + path + ": " + renamed.message();
    }
    return {};
}

}  // namespace phongd
