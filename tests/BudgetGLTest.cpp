// The error budget (plan/Planner.h) on the catalogue of tests/budget/:
// each scene, with every method, level and area-light sample count left to
// "auto", at three budgets, on both backends. The measured interior max error
// against the reference must stay within max_error wherever the plan says it
// can, and the model must be conservative object by object: no object
// predicted within the budget may measure over it.
#include "GLTestSupport.h"
#include "SceneCatalogue.h"
#include "SceneComparison.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

#ifndef PHONGD_BUDGET_DIR
#error "PHONGD_BUDGET_DIR must name tests/budget"
#endif

namespace phongd {
namespace {

using test::rendererFor;
using test::sceneFrom;

// The scenes are the folder's *.json (SceneCatalogue.h); each one's budgets,
// in 8-bit steps (1/255 of intensity), are in NAME.bounds beside it:
// {"budgets": [0.5, 2, 8]} (0.5/255 is the default, 8/255 a draft).
std::vector<double> budgetsOf(const std::string& name, const nlohmann::json& bounds) {
    const std::string file = std::string(PHONGD_BUDGET_DIR) + "/" + name + ".bounds";
    std::vector<double> budgets;
    const auto found = bounds.find("budgets");
    if (found == bounds.end() || !found->is_array() || found->empty()) {
        ADD_FAILURE() << file << " has no list of budgets at /budgets";
        return budgets;
    }
    for (std::size_t i = 0; i < found->size(); ++i) {
        const double steps = test::boundAt(bounds, "/budgets/" + std::to_string(i), file);
        if (steps <= 0.0) ADD_FAILURE() << file << ": budget " << i << " is not positive";
        budgets.push_back(steps / 255.0);
    }
    return budgets;
}

using BudgetParam = std::tuple<std::string, Backend>;

class BudgetGLTest : public testing::TestWithParam<BudgetParam> {};

TEST_P(BudgetGLTest, AutoMeetsEveryBudgetItPromises) {
    const auto& [name, backend] = GetParam();
    const test::CatalogueEntry entry = test::readCatalogueEntry(PHONGD_BUDGET_DIR, name);
    if (!entry.ok) return;  // failed, naming the file
    const std::vector<double> budgets = budgetsOf(name, entry.bounds);
    Scene scene = sceneFrom(entry.scene);
    ASSERT_EQ(scene.render.shading, ShadingMethod::Auto) << "the catalogue leaves the method to the planner";
    // The budget changes nothing the reference draws: one frame for all three
    // budgets and both backends (an area light's costs the reference seconds).
    static std::map<std::string, ReferenceFrame> references;
    if (!references.count(name)) references.emplace(name, renderReference(scene));
    const ReferenceFrame& reference = references.at(name);
    for (double budget : budgets) {
        SCOPED_TRACE("max_error " + std::to_string(budget * 255.0) + "/255");
        scene.render.maxError = budget;
        Comparison comparison = renderMethodForComparison(rendererFor(backend), scene);
        measureAgainstReference(comparison, reference);
        const ScenePlan& plan = comparison.plan;
        // small_far_spheres has about 400 interior pixels in all: enough to
        // hold each of its three spheres to the budget.
        ASSERT_GT(comparison.interior.pixels, 300) << "almost no interior to measure";
        // A black or empty image would meet any budget trivially.
        ASSERT_GT(comparison.interior.meanError + comparison.all.maxError, 0.0);
        if (plan.withinBudget) {
            EXPECT_LE(comparison.interior.maxError, budget)
                << "worst at (" << comparison.interior.worstX << ", " << comparison.interior.worstRow << "); plan "
                << plan.header();
        } else {
            // Over the limits: rendered the best they allow, and said so.
            EXPECT_GT(plan.predictedError, budget);
            EXPECT_FALSE(plan.overBudgetPointer.empty());
        }
        for (std::size_t i = 0; i < plan.objects.size(); ++i) {
            const double measured = comparison.objectInteriorMax[i];
            if (!plan.objects[i].visible || measured < 0.0) continue;
            if (plan.objects[i].predictedError <= budget) {
                EXPECT_LE(measured, budget) << "object " << i << " predicted " << plan.objects[i].predictedError * 255.0
                                            << "/255, measured " << measured * 255.0 << "/255";
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BudgetGLTest,
                         testing::Combine(testing::ValuesIn(test::catalogueNames(PHONGD_BUDGET_DIR)),
                                          testing::Values(Backend::Egl, Backend::OsMesa)),
                         [](const testing::TestParamInfo<BudgetParam>& p) {
                             return test::testNameFor(std::get<0>(p.param)) + "_" + toString(std::get<1>(p.param));
                         });

}  // namespace
}  // namespace phongd
