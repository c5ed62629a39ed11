// "auto keeps its promise" over many seeded random scenes (tests/RandomScenes.h),
// each measured as tests/AutoPromiseGLTest.cpp measures it, and what auto's
// frame costs against the cheapest fixed single setting that meets the same
// budget. Prints one JSON document.
//
//   build/bench/phongd_auto_promise_bench [--cases 3000] [--seed S] [--cost-scenes 50] [--repeats 5] [--dump DIR]
//
// --dump DIR writes each promised-and-over case's scene there as seed-<n>.json
// (`phongd compare DIR/seed-<n>.json` measures it alone, `phongd plan` shows its terms).
//
// Without --seed the first seed is drawn from the clock (and printed), so each
// run tries scenes no earlier run tuned anything to. PHONGD_BACKEND picks the backend.
//
// The cost ratio is over the scenes where auto measures within its budget and
// some fixed setting of {flat, gouraud, phong} × levels {8 … 128} (× area
// samples {16, 64, 256}) does too; each of its coarsest levels is timed, and
// the cheapest timed again beside auto, frame by frame in turn.
//
// Over-prediction is predicted ÷ measured interior max over the promised
// cases, the measured value taken as at least 0.01/255 (a frame that matches
// the reference to 1e-7 would otherwise make any prediction infinitely loose).
#include "AutoPromiseCase.h"
#include "FixedSetting.h"
#include "FrameAnalysis.h"
#include "FrameMemory.h"
#include "ImageCompare.h"
#include "RenderError.h"
#include "SceneParser.h"
#include "ReferenceRenderer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <vector>

namespace {

using namespace phongd;
using Json = nlohmann::ordered_json;

constexpr double kMeasuredFloor = 0.01 / 255.0;
const ShadingMethod kMethods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong};
const int kLevels[] = {8, 16, 32, 64, 128};
const int kAreaSamples[] = {16, 64, 256};

double quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, std::size_t(q * double(values.size() - 1) + 0.5))];
}

Json summary(const std::vector<double>& values) {
    return {{"median", quantile(values, 0.5)}, {"p90", quantile(values, 0.9)}, {"max", quantile(values, 1.0)},
            {"count", values.size()}};
}

// A frame's draw and readback: the GL work, the same for auto and a fixed
// setting that makes the same choices. The plan, made before the clock starts,
// is timed apart (planning_ms), since auto's search is dearer than a fixed one's.
double frameMs(GLRenderer& renderer, const Scene& scene) {
    FrameTimings timings;
    renderer.render(scene, Readback::ForOutput, &timings);
    return timings.drawMs + timings.readbackMs;
}

double medianFrameMs(GLRenderer& renderer, const Scene& scene, int repeats) {
    std::vector<double> times;
    for (int i = 0; i < repeats; ++i) times.push_back(frameMs(renderer, scene));
    return quantile(times, 0.5);
}

// How long each side of the final comparison draws, at the least: most random
// scenes draw in a tenth of a millisecond, where a handful of frames measures
// the machine's moment more than the frame.
constexpr double kComparedMs = 60.0;
constexpr int kMostComparedFrames = 400;

// Auto's frame and the fixed setting's, timed in turn, one frame each, until
// each side has drawn for kComparedMs and at least `repeats` frames: two
// medians of one alternated run, so that a load that comes and goes falls on
// both alike. The cheapest setting is picked on medians of its own, and the
// least of several noisy medians is biased low: timing the winner again,
// beside auto, keeps that bias out of the ratio.
std::pair<double, double> alternatedMedianMs(GLRenderer& renderer, const Scene& a, const Scene& b, int repeats) {
    frameMs(renderer, a);  // each program and mesh ready before the clock starts
    frameMs(renderer, b);
    std::vector<double> first, second;
    double firstTotal = 0.0, secondTotal = 0.0;
    while (int(first.size()) < kMostComparedFrames &&
           (int(first.size()) < repeats || firstTotal < kComparedMs || secondTotal < kComparedMs)) {
        first.push_back(frameMs(renderer, a));
        second.push_back(frameMs(renderer, b));
        firstTotal += first.back();
        secondTotal += second.back();
    }
    return {quantile(first, 0.5), quantile(second, 0.5)};
}

// The promise's counts over one class of cases: all of them, or the area-lit ones alone.
struct PromiseTally {
    long promised = 0, broken = 0, warned = 0, falseAlarms = 0;
    std::vector<double> overPrediction;
    void add(const test::PromiseCase& result) {
        if (result.promised) {
            ++promised;
            overPrediction.push_back(result.predicted / std::max(result.measured, kMeasuredFloor));
        } else {
            ++warned;
        }
        broken += result.brokenPromise();
        falseAlarms += result.falseAlarm();
    }
    Json json() const {
        return {{"promised", promised}, {"promised_and_over", broken}, {"warned_cannot_be_met", warned},
                {"false_cannot_be_met", falseAlarms}, {"over_prediction_promised", summary(overPrediction)}};
    }
};

bool areaLit(const test::RandomScene& scene) {
    return std::any_of(scene.lightKinds.begin(), scene.lightKinds.end(),
                       [](const std::string& kind) { return kind.rfind("area", 0) == 0; });
}

bool hasAreaLight(const Scene& scene) {
    return std::any_of(scene.lights.begin(), scene.lights.end(),
                       [](const Light& l) { return std::holds_alternative<AreaLight>(l); });
}

// The object a plan predicts worst, and the largest part of its predicted
// error (ErrorModel.h's ErrorTerms at the plan's method and level, or the area
// lights' at it).
struct LargestPart {
    std::size_t object = 0;
    const char* term = "";
    double value = 0.0;
};

LargestPart largestPart(const Scene& scene, const FrameAnalysis& analysis, const ScenePlan& plan) {
    std::size_t worst = 0;
    for (std::size_t o = 0; o < plan.objects.size(); ++o) {
        if (plan.objects[o].visible && plan.objects[o].predictedError > plan.objects[worst].predictedError) worst = o;
    }
    const ObjectPlan& entry = plan.objects[worst];
    const ErrorTerms terms = errorTerms(analysis.objects[worst].view, scene.objects[worst], entry.method, entry.level);
    const std::pair<const char*, double> parts[] = {
        {"chord_diffuse", terms.chordDiffuse},   {"chord_specular", terms.chordSpecular},
        {"method_diffuse", terms.methodDiffuse}, {"method_specular", terms.methodSpecular},
        {"fixed", terms.fixed},                  {"area", entry.areaLightError}};
    const auto* largest = &parts[0];
    for (const auto& part : parts) largest = part.second > largest->second ? &part : largest;
    return {worst, largest->first, largest->second};
}

// What dominates a promised case's prediction: its largest part, so that the
// loosest terms can be found by term and by object kind.
struct DominantTerm {
    std::string kind, term;
    std::uint64_t seed = 0;
    double overPrediction = 0.0;  // the case's predicted ÷ measured
    double termOverMeasured = 0.0;  // that part alone ÷ the object's own measured interior max
    bool areaLit = false;
};

DominantTerm dominantTerm(const test::PromiseCase& result) {
    const Scene scene = *parseScene(result.scene.json, Limits{}).scene;
    const FrameAnalysis analysis = analyseFrame(scene, Limits{});
    const ScenePlan plan = planScene(scene, analysis);
    const LargestPart largest = largestPart(scene, analysis, plan);
    DominantTerm dominant;
    dominant.kind = result.scene.objectKinds[largest.object] + "/" + std::string(toString(plan.objects[largest.object].method));
    dominant.term = largest.term;
    dominant.seed = result.scene.seed;
    dominant.overPrediction = result.predicted / std::max(result.measured, kMeasuredFloor);
    const double objectMeasured = largest.object < result.objectMeasured.size() ? result.objectMeasured[largest.object] : 0.0;
    dominant.termOverMeasured = largest.value / std::max(objectMeasured, kMeasuredFloor);
    dominant.areaLit = areaLit(result.scene);
    return dominant;
}

// The dominant terms of the cases at or above a quantile of over-prediction,
// counted by object kind and term, with the median of each group's ratios.
Json breakdown(const std::vector<DominantTerm>& all, double fromQuantile) {
    std::vector<double> ratios;
    for (const DominantTerm& d : all) ratios.push_back(d.overPrediction);
    const double from = quantile(ratios, fromQuantile);
    struct Group {
        std::vector<double> overPrediction, termOverMeasured;
        std::vector<std::uint64_t> seeds;  // the first few, to look at with `phongd plan` and `compare`
    };
    std::map<std::pair<std::string, std::string>, Group> groups;
    long cases = 0, areaLitCases = 0;
    for (const DominantTerm& d : all) {
        if (d.overPrediction < from) continue;
        ++cases;
        areaLitCases += d.areaLit;
        auto& group = groups[{d.kind, d.term}];
        group.overPrediction.push_back(d.overPrediction);
        group.termOverMeasured.push_back(d.termOverMeasured);
        if (group.seeds.size() < 3) group.seeds.push_back(d.seed);
    }
    std::vector<Json> rows;
    for (const auto& [key, group] : groups) {
        rows.push_back({{"object", key.first}, {"term", key.second}, {"cases", group.overPrediction.size()},
                        {"over_prediction_median", quantile(group.overPrediction, 0.5)},
                        {"term_over_measured_median", quantile(group.termOverMeasured, 0.5)},
                        {"seeds", group.seeds}});
    }
    std::sort(rows.begin(), rows.end(), [](const Json& a, const Json& b) { return a["cases"] > b["cases"]; });
    return {{"from_over_prediction", from}, {"cases", cases}, {"area_lit_cases", areaLitCases}, {"rows", rows}};
}

// Why auto costs more than the fixed setting, where it does by over 1.25×:
//  (d) "noise": timed again, in turn, the ratio is within 1.25×;
//  (a) "error_model": the fixed setting's own prediction is over the budget, so
//      auto could not choose it (the term named is the largest at the worst object);
//  (b) "cost_model": the estimate ranks auto's plan cheaper than the fixed one;
//  (c) "planner": the fixed setting is predicted within the budget and
//      estimated cheaper, and auto chose a dearer plan all the same.
// Predicted errors and estimates are the planner's own (planFrame).
void explainRatio(GLRenderer& renderer, const Scene& scene, const Scene& fixed, double budget, int repeats, Json& row) {
    const PlannedFrame autoFrame = planFrame(scene, Limits{});
    const PlannedFrame fixedFrame = planFrame(fixed, Limits{});
    row["auto_planning_ms"] = autoFrame.plan.planningMs;
    row["auto_estimate_ms"] = autoFrame.cost.glMs;
    row["fixed_estimate_ms"] = fixedFrame.cost.glMs;
    row["fixed_predicted_255"] = fixedFrame.plan.predictedError * 255.0;
    if (row["ratio"].get<double>() <= 1.25) return;
    const auto [autoMs, fixedMs] = alternatedMedianMs(renderer, scene, fixed, repeats);
    row["ratio_again"] = autoMs / fixedMs;
    if (autoMs / fixedMs <= 1.25) {
        row["why"] = "noise";
    } else if (fixedFrame.plan.predictedError > budget) {
        const LargestPart largest = largestPart(fixed, fixedFrame.analysis, fixedFrame.plan);
        row["why"] = "error_model /objects/" + std::to_string(largest.object) + " " + largest.term;
    } else if (autoFrame.cost.glMs < fixedFrame.cost.glMs) {
        row["why"] = "cost_model";
    } else {
        row["why"] = "planner";
    }
}

// Auto's frame against the cheapest fixed setting within the budget, both timed here.
Json costCase(GLRenderer& renderer, const test::RandomScene& random, int repeats) {
    const Scene scene = *parseScene(random.json, Limits{}).scene;
    const ReferenceFrame reference = renderReference(scene);
    const std::vector<bool> mask = reference.silhouetteMask();
    Json row = {{"seed", random.seed}, {"budget_255", random.budget * 255.0}};
    const double autoError = compareImages(renderer.render(scene, Readback::Float), reference.image, &mask).maxError;
    row["auto_plan"] = renderer.lastPlan().header();
    row["auto_promised"] = renderer.lastPlan().withinBudget;
    row["auto_error_255"] = autoError * 255.0;
    const std::vector<int> samples = hasAreaLight(scene) ? std::vector<int>(std::begin(kAreaSamples), std::end(kAreaSamples))
                                                         : std::vector<int>{0};
    std::optional<Scene> best;
    double bestMs = 0.0;
    std::string bestName;
    for (ShadingMethod method : kMethods) {
        for (int m : samples) {
            // The coarsest level that meets the budget: finer ones cost more.
            for (int level : kLevels) {
                Scene fixed = bench::withFixedSetting(scene, method, level, m);
                double error = 0.0;
                try {
                    error = compareImages(renderer.render(fixed, Readback::Float), reference.image, &mask).maxError;
                } catch (const RenderError&) {
                    continue;  // over a limit: not a setting
                }
                if (error > random.budget) continue;
                const double ms = medianFrameMs(renderer, fixed, repeats);
                if (!best || ms < bestMs) {
                    best = fixed;
                    bestMs = ms;
                    bestName = std::string(toString(method)) + "/" + std::to_string(level) + (m ? " x" + std::to_string(m) : "");
                }
                break;
            }
        }
    }
    if (!best) {
        row["auto_ms"] = medianFrameMs(renderer, scene, repeats);
        return row;
    }
    const auto [autoMs, fixedMs] = alternatedMedianMs(renderer, scene, *best, repeats);
    row["auto_ms"] = autoMs;
    row["fixed"] = bestName;
    row["fixed_ms"] = fixedMs;
    row["ratio"] = autoMs / fixedMs;
    explainRatio(renderer, scene, *best, random.budget, repeats, row);
    return row;
}

}  // namespace

int main(int argc, char** argv) {
    retainFreedFrameMemory();
    long cases = 3000, costScenes = 50;
    int repeats = 5;
    std::string dumpDirectory;
    std::uint64_t firstSeed = std::uint64_t(std::chrono::system_clock::now().time_since_epoch().count()) % 1000000000u;
    const auto usage = [&] {
        std::fprintf(stderr, "usage: %s [--cases N] [--seed S] [--cost-scenes N] [--repeats N] [--dump DIR]\n", argv[0]);
        return 2;
    };
    // Every flag takes a value: a flag without one (a lone --help) is a usage
    // error, not the whole default run.
    for (int i = 1; i < argc; i += 2) {
        if (i + 1 == argc) return usage();
        if (!std::strcmp(argv[i], "--cases")) cases = std::max(1L, std::atol(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--seed")) firstSeed = std::strtoull(argv[i + 1], nullptr, 10);
        else if (!std::strcmp(argv[i], "--cost-scenes")) costScenes = std::max(0L, std::atol(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--repeats")) repeats = std::max(1, std::atoi(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--dump")) dumpDirectory = argv[i + 1];
        else return usage();
    }
    ContextOptions options;
    if (const char* name = std::getenv("PHONGD_BACKEND")) options.backend = parseBackend(name).value_or(Backend::Auto);
    GLRenderer renderer(options, Limits{});

    long promised = 0, broken = 0, objectBroken = 0, warned = 0, falseAlarms = 0, invalid = 0;
    long underPredicted = 0;
    std::vector<double> overPrediction, planningMs, planningShare;
    PromiseTally areaLitTally;
    std::vector<DominantTerm> dominantTerms;
    Json brokenCases = Json::array(), falseAlarmCases = Json::array();
    const auto start = std::chrono::steady_clock::now();
    for (long i = 0; i < cases; ++i) {
        const test::PromiseCase result = test::runPromiseCase(renderer, test::randomScene(firstSeed + std::uint64_t(i)));
        if (!result.parsed) {
            ++invalid;
            continue;
        }
        if (areaLit(result.scene)) areaLitTally.add(result);
        planningMs.push_back(result.planningMs);
        if (result.frameMs > 0.0) planningShare.push_back(result.planningMs / result.frameMs);
        if (result.promised) {
            ++promised;
            overPrediction.push_back(result.predicted / std::max(result.measured, kMeasuredFloor));
            underPredicted += overPrediction.back() < 1.0;
            dominantTerms.push_back(dominantTerm(result));
        } else {
            ++warned;
        }
        if (result.brokenPromise()) {
            ++broken;
            if (brokenCases.size() < 20) brokenCases.push_back(result.line());
            if (!dumpDirectory.empty()) {
                std::ofstream(dumpDirectory + "/seed-" + std::to_string(result.scene.seed) + ".json") << result.scene.json;
            }
        } else if (result.objectOverPromise >= 0) {
            ++objectBroken;
        }
        if (result.falseAlarm()) {
            ++falseAlarms;
            if (falseAlarmCases.size() < 20) falseAlarmCases.push_back(result.line());
        }
        if ((i + 1) % 250 == 0) std::fprintf(stderr, "%ld/%ld cases\n", i + 1, cases);
    }
    const double promiseSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    Json cost = Json::array();
    std::vector<double> ratios;
    long over125 = 0, noFixed = 0, autoOver = 0;
    Json reasons = Json::object();  // the over-1.25× scenes by explainRatio's class
    for (long i = 0; i < costScenes; ++i) {
        Json row = costCase(renderer, test::randomScene(firstSeed + std::uint64_t(i)), repeats);
        // Only where auto meets its budget: a frame that breaks it is cheap for the wrong reason.
        const bool autoWithin = row["auto_error_255"].get<double>() <= row["budget_255"].get<double>();
        if (!autoWithin) {
            ++autoOver;
        } else if (row.contains("ratio")) {
            ratios.push_back(row["ratio"].get<double>());
            over125 += ratios.back() > 1.25;
            if (row.contains("why")) {
                const std::string why = row["why"].get<std::string>();
                reasons[why.substr(0, why.find(' '))] = reasons.value(why.substr(0, why.find(' ')), 0) + 1;
            }
        } else {
            ++noFixed;
        }
        cost.push_back(row);
    }

    Json out;
    out["command"] = "phongd_auto_promise_bench --cases " + std::to_string(cases) + " --seed " + std::to_string(firstSeed) +
                     " --cost-scenes " + std::to_string(costScenes) + " --repeats " + std::to_string(repeats);
    out["renderer"] = renderer.info().renderer;
    out["cases"] = cases;
    out["invalid_scenes"] = invalid;
    out["promised"] = promised;
    out["promised_and_over"] = broken;
    out["objects_over_a_promise_in_warned_scenes"] = objectBroken;
    out["warned_cannot_be_met"] = warned;
    out["false_cannot_be_met"] = falseAlarms;
    out["over_prediction_promised"] = summary(overPrediction);
    out["under_predicted_promised"] = underPredicted;  // predicted < measured
    out["area_lit"] = areaLitTally.json();
    out["over_prediction_by_term"] = {{"all", breakdown(dominantTerms, 0.0)}, {"median_and_above", breakdown(dominantTerms, 0.5)},
                                      {"p90_and_above", breakdown(dominantTerms, 0.9)}};
    out["planning_ms"] = summary(planningMs);
    out["planning_share_of_frame"] = summary(planningShare);
    out["promise_run_seconds"] = promiseSeconds;
    out["first_broken"] = brokenCases;
    out["first_false_alarms"] = falseAlarmCases;
    out["cost"] = {{"scenes", costScenes}, {"auto_over_its_budget", autoOver}, {"no_fixed_setting_meets", noFixed},
                   {"auto_over_cheapest_fixed", summary(ratios)}, {"over_1_25x", over125}, {"over_1_25x_why", reasons}, {"rows", cost}};
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
}
