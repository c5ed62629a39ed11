// When the depth buffer cannot hold a scene (plan/DepthRisk.h): the
// thresholds, from the depth step's formulas.
#include "DepthRisk.h"

#include <gtest/gtest.h>

namespace phongd {
namespace {

TEST(DepthRiskTest, StandardConventionWarnsPastFarOverNear16777) {
    // far/near · 2⁻²⁴ is the relative step at far: 10⁻³ at a ratio of 16,777.
    EXPECT_EQ(depthRiskWarning(DepthConvention::Standard, {1.0, 16000.0}), "");
    EXPECT_NE(depthRiskWarning(DepthConvention::Standard, {1.0, 17000.0}), "");
    EXPECT_NE(depthRiskWarning(DepthConvention::Standard, {1e-4, 11.0}).find("standard (no glClipControl)"),
              std::string::npos);
}

TEST(DepthRiskTest, ReversedZWarnsOnlyWhereNearOverFarLeavesFloatsNormalRange) {
    EXPECT_EQ(depthRiskWarning(DepthConvention::Reversed, {1e-5, 1e5}), "");
    EXPECT_EQ(depthRiskWarning(DepthConvention::Reversed, {1e-30, 1e6}), "");  // 10⁻³⁶: still normal
    const std::string warning = depthRiskWarning(DepthConvention::Reversed, {1e-37, 1e3});  // 10⁻⁴⁰
    EXPECT_NE(warning.find("reversed-Z float"), std::string::npos) << warning;
    EXPECT_NE(warning.find("raise camera.near"), std::string::npos) << warning;
}

}  // namespace
}  // namespace phongd
