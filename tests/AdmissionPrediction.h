#pragma once
// What the service predicts for a job before it admits it (frame/Admission.h),
// for the HTTP tests whose scene must be admitted and still overrun its
// deadline. Such a test asserts the prediction itself: a scene sized on how
// long it took on one machine passes its deadline there and not on a faster
// one (where the 504 becomes a 200), and a refit of the cost constants would
// move it silently across either bound.
#include "Admission.h"
#include "CostEstimate.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace phongd::test {

// The milliseconds the service predicts for the scene's job: the reference on
// the one thread it gives a job, with the first GL frame beside it where the
// job is verified (VerifiedRender.cpp and RenderQueue.cpp price them so).
inline double predictedJobMs(const std::string& sceneJson) {
    const Scene scene = sceneFrom(sceneJson);
    const CostEstimate cost = estimateCost(scene, Limits{}, 1);
    return scene.render.verify ? cost.glMs + cost.referenceMs : cost.referenceMs;
}

// Whether the scene's job is admitted under a deadline of deadlineMs, with a
// tenth of the deadline to spare for the parse and the queue before the check,
// and predicted at least `overrun` times the deadline, so that it passes the
// deadline on a machine that many times faster than the constants say.
inline ::testing::AssertionResult admittedAndOverrunning(const std::string& sceneJson, double deadlineMs,
                                                         double overrun) {
    const double predicted = predictedJobMs(sceneJson);
    const double admitted = 0.9 * std::max(kHopelessFloorMs, kHopelessFactor * deadlineMs);
    const std::string figures = "predicted " + std::to_string(predicted) + " ms against a deadline of " +
                                std::to_string(deadlineMs) + " ms";
    std::printf("[ admitted ] %s\n", figures.c_str());
    if (predicted > admitted) {
        return ::testing::AssertionFailure() << figures << ": refused as hopeless, or nearly (over "
                                             << admitted << " ms)";
    }
    if (predicted < overrun * deadlineMs) {
        return ::testing::AssertionFailure() << figures << ": under " << overrun
                                             << " times the deadline, it may finish in time";
    }
    return ::testing::AssertionSuccess() << figures;
}

}  // namespace phongd::test
