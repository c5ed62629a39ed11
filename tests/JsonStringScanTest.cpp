// The passes over a scene's text before its parse (its nesting depth, its
// long number arrays) find a string's end as the lexer does, and count every
// byte of the body they step over as work under the request's budget.
#include "JsonStringScan.h"
#include "SceneParser.h"
#include "WorkBudget.h"

#include <gtest/gtest.h>

#include <string>

namespace phongd {
namespace {

using Clock = WorkBudget::Clock;

// The index of the closing quote of the string that opens text.
std::size_t endOf(const std::string& text) {
    SteppedBytes stepped;
    return jsonStringEnd(text, 1, stepped);
}

TEST(JsonStringScan, AQuoteEndsAStringWhereTheBackslashesBeforeItAreEven) {
    EXPECT_EQ(endOf(R"("" tail)"), 1u);
    EXPECT_EQ(endOf(R"("abc" tail)"), 4u);
    EXPECT_EQ(endOf(R"("a\"b" tail)"), 5u);      // \" is a quote inside
    EXPECT_EQ(endOf(R"("a\\" tail)"), 4u);       // \\ is a backslash inside, then the end
    EXPECT_EQ(endOf(R"("a\\\"b" tail)"), 7u);    // \\ then \"
    EXPECT_EQ(endOf(R"("\\\\" tail)"), 5u);
    EXPECT_EQ(endOf(R"("no end \")"), 10u);       // the text's size: it does not end
    // Across the 64 KiB steps memchr takes: a quote escaped at a step's edge.
    std::string longer = "\"" + std::string(65535, 'a') + "\\\"" + std::string(70000, 'b') + "\" tail";
    EXPECT_EQ(endOf(longer), 1u + 65535u + 2u + 70000u);
}

// Before, the depth pass and the arrays pass stepped over a body's strings
// with no look at the budget: a 127 MB string took seconds before the lexer's
// first look at the clock. Each pass counts a unit per 256 bytes now.
TEST(JsonStringScan, ThePassesBeforeTheParseCountTheBodysBytes) {
    const std::size_t length = 4 << 20;
    const std::string text = R"({"objects": [{"type": "sphere"}], "note": ")" + std::string(length, 'a') + "\"}";
    WorkBudget budget(Clock::now() + std::chrono::hours(1), nullptr);
    WorkBudget::Scope scope(budget);
    parseScene(text, Limits{});
    // The depth pass, the arrays pass and the lexer: three reads of the string.
    EXPECT_GE(budget.checks(), 3 * length / BudgetedChars::kBytesPerUnit);
}

}  // namespace
}  // namespace phongd
