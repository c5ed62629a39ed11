#pragma once
// What a kept promise is, asserted the same way by the planner terms' tests.
#include "SceneComparison.h"

#include <gtest/gtest.h>

namespace phongd::test {

// A frame promised within its budget and kept: the plan raised no warning,
// the frame measures within the budget, and the prediction is at least the
// measurement (a bound, not a guess that happened to fall under the budget).
inline void expectPromisedAndKept(const Comparison& comparison, double budget) {
    const ScenePlan& plan = comparison.plan;
    EXPECT_TRUE(plan.withinBudget) << "predicted " << plan.predictedError * 255.0 << "/255; plan " << plan.header();
    EXPECT_LE(comparison.interior.maxError, budget) << plan.header();
    EXPECT_GE(plan.predictedError, comparison.interior.maxError)
        << "predicted " << plan.predictedError * 255.0 << "/255, measured " << comparison.interior.maxError * 255.0
        << "/255; plan " << plan.header();
}

// Where the plan promised its budget, the frame keeps it: what auto owes a
// scene whether or not it warns (a warning is judged by its own test).
inline void expectKeptIfPromised(const Comparison& comparison, double budget) {
    const ScenePlan& plan = comparison.plan;
    if (!plan.withinBudget) return;
    EXPECT_LE(comparison.interior.maxError, budget)
        << "promised " << plan.predictedError * 255.0 << "/255, measured " << comparison.interior.maxError * 255.0
        << "/255; plan " << plan.header();
}

}  // namespace phongd::test
