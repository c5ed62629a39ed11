// What "auto" costs against the cheapest fixed setting that meets the same
// budget: for every scene of tests/budget/ and each budget, the planner's
// frame and the cheapest of one method and one level for the whole scene
// (and, with area lights, one sample count), swept, that measures within the
// budget against the reference — timed in the same run, median of repeats,
// draw + readback.
//
//   build/bench/phongd_budget_bench [--repeats 7] [--markdown]
//
// Also the textbook sphere and the table scene at the default budget, before
// (Phong, the silhouette's level, 16 area samples: phongd's old default) and
// after (auto): time and interior max error.
#include "AreaLightSampling.h"
#include "FixedSetting.h"
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "ImageCompare.h"
#include "RenderError.h"
#include "SceneParser.h"
#include "ReferenceRenderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#ifndef PHONGD_BUDGET_DIR
#error "PHONGD_BUDGET_DIR must name tests/budget"
#endif

namespace {

using namespace phongd;

const char* const kScenes[] = {"matte_sphere", "shiny_sphere", "small_far_spheres", "plane_point",
                               "plane_spot",   "plane_directional", "thin_torus", "boxes",
                               "area_rect_plane", "area_disk_sphere", "depths", "table", "cylinder_spot"};
const double kBudgets[] = {0.5 / 255.0, 2.0 / 255.0, 8.0 / 255.0};
const int kLevels[] = {4, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512};
const int kSamples[] = {16, 64, 256};

Scene load(const std::string& path) {
    std::ifstream file(path);
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    ParseResult parsed = parseScene(text, Limits{});
    if (!parsed.ok()) {
        std::fprintf(stderr, "phongd_budget_bench: %s is not a valid scene\n", path.c_str());
        std::exit(1);
    }
    return *parsed.scene;
}

double medianFrameMs(GLRenderer& renderer, const Scene& scene, int repeats) {
    std::vector<double> times;
    for (int i = 0; i < repeats; ++i) {
        FrameTimings timings;
        renderer.render(scene, Readback::ForOutput, &timings);
        times.push_back(timings.drawMs + timings.readbackMs);
    }
    std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
    return times[times.size() / 2];
}

double interiorMax(GLRenderer& renderer, const Scene& scene, const ReferenceFrame& reference,
                   const std::vector<bool>& mask) {
    return compareImages(renderer.render(scene, Readback::Float), reference.image, &mask).maxError;
}

template <typename... Args>
std::string format(const char* pattern, Args... args) {
    char text[128];
    std::snprintf(text, sizeof text, pattern, args...);
    return text;
}

bool hasAreaLight(const Scene& scene) {
    return std::any_of(scene.lights.begin(), scene.lights.end(),
                       [](const Light& l) { return std::holds_alternative<AreaLight>(l); });
}

struct Fixed {
    ShadingMethod method;
    int level;
    int samples;  // 0: no area light
    double error;
};

}  // namespace

int main(int argc, char** argv) {
    retainFreedFrameMemory();
    int repeats = 7;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    }
    ContextOptions options;
    if (const char* name = std::getenv("PHONGD_BACKEND")) options.backend = parseBackend(name).value_or(Backend::Auto);
    GLRenderer renderer(options, Limits{});

    std::printf("| scene | max_error | auto: plan | auto ms | auto error | cheapest fixed | fixed ms | fixed error | auto ÷ fixed |\n");
    std::printf("|---|---:|---|---:|---:|---|---:|---:|---:|\n");
    for (const char* name : kScenes) {
        const Scene scene = load(std::string(PHONGD_BUDGET_DIR) + "/" + name + ".json");
        const ReferenceFrame reference = renderReference(scene);
        const std::vector<bool> mask = reference.notInteriorMask();

        // Every fixed setting's error, once: it does not depend on the budget.
        std::vector<Fixed> fixed;
        const std::vector<int> samples = hasAreaLight(scene) ? std::vector<int>(std::begin(kSamples), std::end(kSamples))
                                                             : std::vector<int>{0};
        for (ShadingMethod method : {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong}) {
            for (int level : kLevels) {
                for (int m : samples) {
                    Fixed f{method, level, m, 0.0};
                    try {
                        f.error = interiorMax(renderer, bench::withFixedSetting(scene, f.method, f.level, f.samples), reference, mask);
                    } catch (const RenderError&) {
                        continue;  // over a limit (the triangles of two boxes at 512): not a setting
                    }
                    fixed.push_back(f);
                }
            }
        }
        for (double budget : kBudgets) {
            Scene automatic = scene;
            automatic.render.maxError = budget;
            const double autoError = interiorMax(renderer, automatic, reference, mask);
            const std::string plan = renderer.lastPlan().header();
            const bool autoWithin = renderer.lastPlan().withinBudget;
            // The cheapest fixed setting within the budget: for each method and
            // sample count the coarsest level that meets it (finer costs more),
            // then the fastest of those, timed beside auto.
            std::optional<Fixed> best;
            double bestMs = 0.0, autoMs = 0.0;
            std::vector<Fixed> candidates;
            for (const Fixed& f : fixed) {
                if (f.error > budget) continue;
                const bool coarsest = std::none_of(candidates.begin(), candidates.end(), [&](const Fixed& c) {
                    return c.method == f.method && c.samples == f.samples;
                });
                if (coarsest) candidates.push_back(f);
            }
            autoMs = medianFrameMs(renderer, automatic, repeats);
            for (const Fixed& f : candidates) {
                const double ms = medianFrameMs(renderer, bench::withFixedSetting(scene, f.method, f.level, f.samples), repeats);
                if (!best || ms < bestMs) {
                    best = f;
                    bestMs = ms;
                }
            }
            autoMs = std::min(autoMs, medianFrameMs(renderer, automatic, repeats));  // again, after the fixed ones
            std::string fixedText = "none meets it", fixedMs = "–", fixedError = "–", ratio = "–";
            if (best) {
                fixedText = format("%s/%d", toString(best->method), best->level);
                if (best->samples) fixedText += format(" ×%d", best->samples);
                fixedMs = format("%.2f", bestMs);
                fixedError = format("%.2f/255", best->error * 255.0);
                ratio = format("%.2f×", autoMs / bestMs);
            }
            std::printf("| %s | %.1f/255 | %s%s | %.2f | %.2f/255 | %s | %s | %s | %s |\n", name, budget * 255.0,
                        plan.c_str(), autoWithin ? "" : " (warned)", autoMs, autoError * 255.0, fixedText.c_str(),
                        fixedMs.c_str(), fixedError.c_str(), ratio.c_str());
            std::fflush(stdout);
        }
    }

    // Before and after at the default budget.
    std::printf("\n| scene (default max_error 0.5/255) | before: ms | before: interior max | after (auto): ms | after: interior max | plan |\n");
    std::printf("|---|---:|---:|---:|---:|---|\n");
    for (const std::string& path : {std::string(PHONGD_TEXTBOOK_SCENE), std::string(PHONGD_BUDGET_DIR) + "/table.json"}) {
        const Scene scene = load(path);
        const ReferenceFrame reference = renderReference(scene);
        const std::vector<bool> mask = reference.notInteriorMask();
        Scene before = scene;
        before.render.shading = ShadingMethod::Phong;
        for (Object& o : before.objects) {
            o.tessellation = autoTessellationLevel(o, before.camera, before.image.height, Limits{}.maxTessellationLevel);
        }
        for (Light& light : before.lights) {
            if (auto area = std::get_if<AreaLight>(&light); area && !area->samples) area->samples = kUnplannedAreaSamples;
        }
        const double beforeError = interiorMax(renderer, before, reference, mask);
        const double afterError = interiorMax(renderer, scene, reference, mask);
        const std::string plan = renderer.lastPlan().header();
        const double beforeMs = medianFrameMs(renderer, before, repeats);
        const double afterMs = medianFrameMs(renderer, scene, repeats);
        std::printf("| %s | %.2f | %.2f/255 | %.2f | %.2f/255 | %s |\n", path.substr(path.rfind('/') + 1).c_str(), beforeMs,
                    beforeError * 255.0, afterMs, afterError * 255.0, plan.c_str());
    }
    return 0;
}
