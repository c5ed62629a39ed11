#include "BenchCommand.h"

#include "BenchChart.h"
#include "BenchProgress.h"
#include "BenchRows.h"
#include "BuildInfo.h"
#include "CliSupport.h"
#include "ExitCodes.h"
#include "ImageEncoder.h"
#include "Milliseconds.h"
#include "SceneComparison.h"
#include "Tessellation.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>

namespace phongd {

namespace {

// Set by SIGINT: the sweep stops after the run in progress (or cancels it),
// keeps the rows done and charts them. A second SIGINT kills at once.
std::atomic<bool>* g_interrupted = nullptr;

extern "C" void onInterrupt(int) {
    if (g_interrupted) g_interrupted->store(true, std::memory_order_relaxed);
}

void installInterruptHandler(std::atomic<bool>* flag) {
    g_interrupted = flag;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    action.sa_flags = SA_RESETHAND;  // the second Ctrl-C is the default: terminate
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
}

// One run of the sweep: what to force on the scene.
struct RunSpec {
    ShadingMethod method = ShadingMethod::Auto;
    std::optional<int> level;    // nullopt: "auto"
    std::optional<int> samples;  // each area light's; nullopt: "auto"
    std::string budgetText;      // "auto" runs: as given, for the row and the chart
    double budget = 0.0;
};

struct BenchScene {
    std::string name;
    Scene scene;
    bool hasAreaLight = false;
    std::vector<std::string> budgetTexts;
    std::vector<RunSpec> runs;
};

ShadingMethod methodNamed(const std::string& name) {
    if (name == "flat") return ShadingMethod::Flat;
    if (name == "gouraud") return ShadingMethod::Gouraud;
    if (name == "phong") return ShadingMethod::Phong;
    return ShadingMethod::Auto;
}

std::string budgetText(double budget) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g/255", 255.0 * budget);
    return text;
}

// The scene as the run draws it: the sweep's choice for every object and
// area light, over what the scene says.
Scene sceneForRun(const Scene& base, const RunSpec& run) {
    Scene scene = base;
    scene.render.shading = run.method;
    scene.render.tessellation = run.level;
    if (run.method == ShadingMethod::Auto) scene.render.maxError = run.budget;
    for (Object& object : scene.objects) {
        object.shading.reset();
        object.tessellation.reset();
    }
    for (Light& light : scene.lights) {
        if (auto* area = std::get_if<AreaLight>(&light)) area->samples = run.samples;
    }
    return scene;
}

double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

std::string cpuDescription() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line, model;
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    }
    const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    return (model.empty() ? std::string("CPU") : model) + " × " + std::to_string(cpus);
}

std::string describeRun(const std::string& scene, const RunSpec& run) {
    std::string what = scene + " " + toString(run.method);
    if (run.method == ShadingMethod::Auto) return what + " budget " + run.budgetText;
    what += "/" + std::to_string(*run.level);
    if (run.samples) what += " samples " + std::to_string(*run.samples);
    return what;
}

// Unique names from the files' stems, in order.
std::vector<std::string> sceneNames(const std::vector<std::string>& paths) {
    std::vector<std::string> names;
    std::set<std::string> taken;
    for (const std::string& path : paths) {
        std::string name = path == "-" ? "stdin" : std::filesystem::path(path).stem().string();
        const std::string stem = name;
        for (int n = 2; taken.count(name); ++n) name = stem + "-" + std::to_string(n);
        taken.insert(name);
        names.push_back(name);
    }
    return names;
}

}  // namespace

std::string benchChartPathFor(const std::string& chartPath, const std::string& scene, bool severalScenes) {
    if (!severalScenes) return chartPath;
    const std::filesystem::path path(chartPath);
    return (path.parent_path() / (path.stem().string() + "-" + scene + path.extension().string())).string();
}

int runBenchCommand(const BenchCommandOptions& options) {
    const Limits& limits = options.limits;
    std::vector<BenchScene> scenes;
    const std::vector<std::string> names = sceneNames(options.scenePaths);
    int total = 0;
    for (std::size_t i = 0; i < options.scenePaths.size(); ++i) {
        int exitCode = 0;
        std::optional<Scene> scene = loadScene(options.scenePaths[i], limits, exitCode);
        if (!scene) return exitCode;
        BenchScene bench{names[i], std::move(*scene), false, {}, {}};
        for (const Light& light : bench.scene.lights) bench.hasAreaLight |= std::holds_alternative<AreaLight>(light);
        bench.budgetTexts = options.budgets;
        if (bench.budgetTexts.empty()) bench.budgetTexts.push_back(budgetText(bench.scene.render.maxError));

        for (const std::string& name : options.methods) {
            const ShadingMethod method = methodNamed(name);
            if (method == ShadingMethod::Auto) {
                for (const std::string& text : bench.budgetTexts) {
                    bench.runs.push_back({method, std::nullopt, std::nullopt, text, parseBudget(text)});
                }
                continue;
            }
            for (int level : options.levels) {
                if (!bench.hasAreaLight) {
                    bench.runs.push_back({method, level, std::nullopt, "", 0.0});
                    continue;
                }
                for (int samples : options.samples) bench.runs.push_back({method, level, samples, "", 0.0});
            }
        }
        total += int(bench.runs.size());
        scenes.push_back(std::move(bench));
    }

    std::vector<BenchRow> rows;
    auto writeCsv = [&] {
        const std::string text = benchCsv(rows);
        return writeOutput(options.csvPath, std::vector<std::uint8_t>(text.begin(), text.end()));
    };
    if (!writeCsv()) {
        std::cerr << "phongd: cannot write " << options.csvPath << "\n";
        return kExitCantCreate;
    }

    auto interrupted = std::make_shared<std::atomic<bool>>(false);
    installInterruptHandler(interrupted.get());
    RenderControl control;
    control.cancelled = interrupted;

    return runReportingFailures(options.scenePaths.front(), "bench", [&] {
        GLRenderer renderer(options.context, limits, GLRendererOptions::oneFrame());
        const GLInfo& info = renderer.info();
        const std::string machine = info.renderer + ", " + cpuDescription() + ", " + info.backend;
        BenchProgress progress(stderr, total, isatty(STDERR_FILENO) != 0);
        bool stopped = false;
        int skipped = 0;

        for (const BenchScene& bench : scenes) {
            if (stopped) break;
            try {
                // One reference per scene: no run changes what the reference draws.
                progress.starting(bench.name + " reference");
                const ReferenceFrame reference = renderReference(bench.scene, 0, 0, control,
                                                                   referenceWork(estimateCost(bench.scene, limits)));
                for (const RunSpec& run : bench.runs) {
                    if (interrupted->load()) break;
                    const std::string what = describeRun(bench.name, run);
                    progress.starting(what);
                    const Scene scene = sceneForRun(bench.scene, run);
                    Comparison comparison;
                    try {
                        // The first frame compiles and uploads: measured for its error, not timed.
                        comparison = renderMethodForComparison(renderer, scene, control);
                    } catch (const RenderError& error) {
                        if (error.kind() != RenderError::Kind::Scene) throw;
                        ++skipped;
                        progress.finished(what, "skipped: " + error.pointer() + ": " + error.what());
                        continue;
                    }
                    measureAgainstReference(comparison, reference);
                    std::vector<double> renderTimes, frameTimes;
                    for (int r = 0; r < options.repeat; ++r) {
                        const auto start = std::chrono::steady_clock::now();
                        FrameTimings timings;
                        const Image image = renderer.render(scene, Readback::ForOutput, &timings, control);
                        [[maybe_unused]] const EncodedImage encoded = encodeImage(image, scene.image);
                        frameTimes.push_back(millisecondsSince(start));
                        renderTimes.push_back(timings.drawMs + timings.readbackMs);
                    }

                    BenchRow row;
                    row.scene = bench.name;
                    row.method = toString(run.method);
                    row.level = run.level ? std::to_string(*run.level) : "auto";
                    row.samples = !bench.hasAreaLight ? "" : run.samples ? std::to_string(*run.samples) : "auto";
                    row.budget = run.method == ShadingMethod::Auto ? run.budgetText : "";
                    row.plan = comparison.plan.header();
                    for (std::size_t i = 0; i < scene.objects.size() && i < comparison.plan.objects.size(); ++i) {
                        const ObjectPlan& object = comparison.plan.objects[i];
                        if (object.visible) row.triangles += triangleCount(scene.objects[i].shape, object.level);
                    }
                    row.renderMs = median(renderTimes);
                    row.frameMs = median(frameTimes);
                    row.repeats = options.repeat;
                    row.interiorMax = comparison.interior.maxError;
                    row.interiorMean = comparison.interior.meanError;
                    row.interiorRms = comparison.interior.rmsError;
                    row.interiorPsnr = comparison.interior.psnr;
                    row.allMax = comparison.all.maxError;
                    row.predictedMax = comparison.plan.predictedError;
                    row.backend = info.backend;
                    row.glRenderer = info.renderer;
                    row.commit = buildCommit();
                    rows.push_back(row);
                    markParetoFront(rows);
                    if (!writeCsv()) {
                        std::cerr << "\nphongd: cannot write " << options.csvPath << "\n";
                        return kExitCantCreate;
                    }
                    char result[96];
                    std::snprintf(result, sizeof result, "%.2f ms, %.2f/255", row.renderMs, 255.0 * row.interiorMax);
                    progress.finished(what, result);
                }
            } catch (const RenderError& error) {
                if (error.kind() != RenderError::Kind::Cancelled) throw;
            }
            stopped = interrupted->load();
        }
        progress.close();

        int exitCode = 0;
        if (!options.chartPath.empty()) {
            for (const BenchScene& bench : scenes) {
                std::vector<BenchRow> sceneRows;
                for (const BenchRow& row : rows) {
                    if (row.scene == bench.name) sceneRows.push_back(row);
                }
                if (sceneRows.empty()) continue;
                const std::string path = benchChartPathFor(options.chartPath, bench.name, scenes.size() > 1);
                const std::string failure =
                    drawBenchChart(sceneRows, {bench.name + ": " + machine, options.repeat, bench.budgetTexts}, path);
                if (!failure.empty()) {
                    std::cerr << "phongd: chart " << path << ": " << failure << "\n";
                    exitCode = kExitFailure;
                }
            }
        }
        if (skipped > 0) std::cerr << "phongd: " << skipped << " runs skipped (over a limit)\n";
        if (stopped) {
            std::cerr << "phongd: stopped after " << progress.done() << " of " << total << " runs; "
                      << rows.size() << " rows kept in " << options.csvPath << "\n";
            return kExitInterrupted;
        }
        return exitCode;
    });
}

}  // namespace phongd
