// Seeded mutations of the golden scenes through the parser: whatever the
// bytes, it answers with a syntax error, problems, or a valid scene, never a
// crash (run under the sanitizers: cmake -DCMAKE_BUILD_TYPE=Debug -DPHONGD_SANITIZE=ON; the
// coverage-guided libFuzzer target is fuzz/SceneFuzzer.cpp).
#include "SceneParser.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#ifndef PHONGD_GOLDEN_DIR
#error "PHONGD_GOLDEN_DIR must name tests/golden"
#endif

namespace phongd {
namespace {

TEST(SceneParserFuzz, MutatedScenesNeverCrashTheParser) {
    std::mt19937 random(20261212);
    const char interesting[] = "{}[]\",:0123456789-+.eE\\ntrufalsn \x00\xff";
    int files = 0, valid = 0, syntax = 0, invalid = 0;
    for (const auto& entry : std::filesystem::directory_iterator(PHONGD_GOLDEN_DIR)) {
        if (entry.path().extension() != ".json") continue;  // a scene's bounds file is no scene
        std::ifstream file(entry.path());
        const std::string original((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        ++files;
        for (int round = 0; round < 400; ++round) {
            std::string text = original;
            const int edits = 1 + static_cast<int>(random() % 4);
            for (int e = 0; e < edits && !text.empty(); ++e) {
                const std::size_t at = random() % text.size();
                const char c = interesting[random() % (sizeof interesting - 1)];
                switch (random() % 3) {
                case 0: text[at] = c; break;
                case 1: text.insert(at, 1, c); break;
                default: text.erase(at, 1 + random() % 8); break;
                }
            }
            const ParseResult result = parseScene(text, Limits{});
            // Exactly one of the three outcomes, each with its evidence.
            if (result.ok()) {
                ++valid;
                EXPECT_TRUE(result.problems.empty());
                EXPECT_FALSE(result.syntax.has_value());
            } else if (result.syntax) {
                ++syntax;
                EXPECT_LE(result.syntax->byte, text.size());
                EXPECT_TRUE(result.problems.empty());
            } else {
                ++invalid;
                EXPECT_FALSE(result.problems.empty());
                for (const FieldProblem& p : result.problems) EXPECT_TRUE(p.pointer.empty() || p.pointer[0] == '/');
            }
        }
    }
    EXPECT_GE(files, 12);
    // The mutations reach every outcome, or the test would prove little.
    EXPECT_GT(valid, 0);
    EXPECT_GT(syntax, 0);
    EXPECT_GT(invalid, 0);
    RecordProperty("valid", valid);
    RecordProperty("syntax", syntax);
    RecordProperty("invalid", invalid);
}

}  // namespace
}  // namespace phongd
