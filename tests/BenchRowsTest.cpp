// The rows of `phongd bench`: the Pareto front on synthetic points, the CSV's
// quoting, the budgets' two spellings.
#include "BenchChart.h"
#include "BenchRows.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace phongd {
namespace {

TEST(ParetoFrontTest, ASinglePointIsTheFront) {
    EXPECT_EQ(paretoFront({3.0}, {0.5}), std::vector<bool>{true});
}

TEST(ParetoFrontTest, NoPointsNoFront) { EXPECT_TRUE(paretoFront({}, {}).empty()); }

TEST(ParetoFrontTest, APointWorseInBothIsOff) {
    // (1, 4) (2, 2) (4, 1) trade time for error; (3, 3) is beaten by (2, 2).
    EXPECT_EQ(paretoFront({1, 2, 4, 3}, {4, 2, 1, 3}), (std::vector<bool>{true, true, true, false}));
}

TEST(ParetoFrontTest, ATieInOneCoordinateIsDecidedByTheOther) {
    // Same time, different error: the larger error is dominated; same error,
    // different time: the slower is.
    EXPECT_EQ(paretoFront({2, 2, 1, 5}, {1, 3, 6, 1}), (std::vector<bool>{true, false, true, false}));
}

TEST(ParetoFrontTest, DuplicatesDoNotDominateEachOther) {
    EXPECT_EQ(paretoFront({1, 1, 2}, {2, 2, 2}), (std::vector<bool>{true, true, false}));
    EXPECT_EQ(paretoFront({1, 1}, {1, 1}), (std::vector<bool>{true, true}));
}

BenchRow row(const std::string& scene, double ms, double error) {
    BenchRow r;
    r.scene = scene;
    r.renderMs = ms;
    r.interiorMax = error;
    return r;
}

TEST(ParetoFrontTest, EachSceneHasItsOwnFront) {
    // Scene b's fast, exact point must not push scene a's points off.
    std::vector<BenchRow> rows{row("a", 1, 0.5), row("a", 2, 0.1), row("b", 0.1, 0.0), row("b", 3, 0.2)};
    markParetoFront(rows);
    EXPECT_TRUE(rows[0].pareto);
    EXPECT_TRUE(rows[1].pareto);
    EXPECT_TRUE(rows[2].pareto);
    EXPECT_FALSE(rows[3].pareto);
}

TEST(ParetoFrontTest, ErrorsWithinTheResolutionAreEqual) {
    // 1e-7 apart: rounding, not accuracy; the slower one is off the front.
    std::vector<BenchRow> rows{row("a", 1, 1.4e-6), row("a", 9, 1.3e-6)};
    markParetoFront(rows);
    EXPECT_TRUE(rows[0].pareto);
    EXPECT_FALSE(rows[1].pareto);
    // A real difference (an 8-bit step) still counts.
    rows = {row("a", 1, 2.0 / 255), row("a", 9, 1.0 / 255)};
    markParetoFront(rows);
    EXPECT_TRUE(rows[0].pareto);
    EXPECT_TRUE(rows[1].pareto);
}

TEST(BenchCsvTest, HeaderAndOneLinePerRowQuotingCommas) {
    BenchRow r = row("textbook", 1.5, 0.25);
    r.method = "phong";
    r.glRenderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
    r.plan = "max_error=0.00196; objects=\"x\"";
    r.interiorPsnr = INFINITY;
    const std::string csv = benchCsv({r});
    const std::string header = csv.substr(0, csv.find('\n'));
    std::size_t commas = 0;
    for (char c : header) commas += c == ',';
    EXPECT_EQ(commas + 1, benchCsvColumns().size());
    EXPECT_NE(csv.find(",\"llvmpipe (LLVM 15.0.6, 256 bits)\","), std::string::npos) << csv;
    EXPECT_NE(csv.find("\"max_error=0.00196; objects=\"\"x\"\"\""), std::string::npos) << csv;
    EXPECT_NE(csv.find(",inf,"), std::string::npos) << csv;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
}

TEST(BenchBudgetTest, BothSpellings) {
    EXPECT_DOUBLE_EQ(parseBudget("0.01"), 0.01);
    EXPECT_DOUBLE_EQ(parseBudget("2/255"), 2.0 / 255.0);
    EXPECT_DOUBLE_EQ(parseBudget("0.5/255"), 0.5 / 255.0);
    EXPECT_LT(parseBudget("0"), 0.0);
    EXPECT_LT(parseBudget("-1/255"), 0.0);
    EXPECT_LT(parseBudget("2/256"), 0.0);
    EXPECT_LT(parseBudget("two"), 0.0);
    EXPECT_LT(parseBudget(""), 0.0);
    EXPECT_LT(parseBudget("inf"), 0.0);
}

TEST(BenchChartTest, ChartPathsAreSvgOrPng) {
    EXPECT_TRUE(isBenchChartPath("out.svg"));
    EXPECT_TRUE(isBenchChartPath("dir/out.png"));
    EXPECT_FALSE(isBenchChartPath("out.pdf"));
    EXPECT_FALSE(isBenchChartPath("svg"));
}

}  // namespace
}  // namespace phongd
