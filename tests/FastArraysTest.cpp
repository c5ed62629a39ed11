// The long number arrays read ahead of nlohmann (FastArrays.h) give the
// document, the problems and the errors that nlohmann's reading gives alone.
#include "CellDigest.h"
#include "CompactJson.h"
#include "FastArrays.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace phongd {
namespace {

// The elements as a writer spells them: with a space after each comma, or
// compact (the way most writers send a mesh, and the only way the reader's
// shortest path takes: a number that fills its element).
const char* const kSeparators[] = {", ", ","};

std::string elements(const std::vector<std::string>& values, const char* separator = ", ") {
    std::string text;
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? separator : "") + values[i];
    return text;
}

// What may follow an array: the document's end at once, or more of it (the
// reader's shortest path wants a few bytes past each number to look at).
const char* const kAfterArray[] = {"}", R"(, "after": "more than the bytes a short number's read looks at"})"};

// 20 elements: `special` at index 17, the rest small integers.
std::string arrayWith(const std::string& special, const char* separator = ", ") {
    std::vector<std::string> values;
    for (int i = 0; i < 20; ++i) values.push_back(i == 17 ? special : std::to_string(i));
    return "[" + elements(values, separator) + "]";
}

void expectSameReading(const std::string& text) {
    SCOPED_TRACE(text.size() > 300 ? text.substr(0, 300) + "…" : text);
    const CompactParse fast = parseCompactJson(text);
    const CompactParse slow = parseCompactJson(text, false);
    ASSERT_EQ(fast.error.has_value(), slow.error.has_value());
    if (slow.error) {
        EXPECT_EQ(fast.error->position, slow.error->position);
        EXPECT_EQ(fast.error->message, slow.error->message);
    }
    ASSERT_EQ(fast.problem.has_value(), slow.problem.has_value());
    if (slow.problem) {
        EXPECT_EQ(fast.problem->pointer, slow.problem->pointer);
    }
    ASSERT_EQ(fast.document.has_value(), slow.document.has_value());
    if (!slow.document) return;
    EXPECT_EQ(fast.document->root.dump(), slow.document->root.dump());
    ASSERT_EQ(fast.document->packed.size(), slow.document->packed.size());
    for (std::size_t i = 0; i < slow.document->packed.size(); ++i) {
        const PackedNumbers& f = fast.document->packed[i];
        const PackedNumbers& s = slow.document->packed[i];
        EXPECT_EQ(f.asIndices, s.asIndices) << "array " << i;
        EXPECT_EQ(f.cells, s.cells) << "array " << i;
        EXPECT_EQ(f.nonIndices, s.nonIndices) << "array " << i;
        EXPECT_EQ(f.nonIndexCount, s.nonIndexCount) << "array " << i;
    }
}

TEST(FastArrays, EveryKindOfElementReadsAsNlohmannReadsIt) {
    for (const char* special :
         {"17", "-0", "-17", "0.5", "-0.0", "1e3", "1E+3", "2.5e-3", "4294967295", "4294967296", "-4294967296",
          "18446744073709551615", "18446744073709551616", "123456789012345678901234567890", "1e38", "3.5e38", "-1e39",
          "1e308", "1e400", "-1e400", "1e-400", "4.9e-324", "0.1", "16777217", "1.00000001", "9999999",
          "-9999999", "10000000", "9999999.9999999", "9999999.99999999", "-0.00000001", "0.123456789", " 5", "5 ",
          "\n-0.5\t"}) {
        for (const char* separator : kSeparators) {
            for (const char* after : kAfterArray) {
                expectSameReading(std::string(R"({"positions": )") + arrayWith(special, separator) + after);
            }
        }
    }
}

TEST(FastArrays, BadNumbersAndBadArraysAreRefusedWhereNlohmannRefusesThem) {
    for (const char* special : {"01", "1.", ".5", "+1", "1e", "1e+", "-", "--1", "0x10", "1 2", "NaN", "Infinity", "",
                                "\"7\"", "null", "[1]", "{}", "true", "1.5e", "1.5x", "-0x", "00.5", "1..5"}) {
        for (const char* separator : kSeparators) {
            for (const char* after : kAfterArray) {
                expectSameReading(std::string(R"({"positions": )") + arrayWith(special, separator) + after);
            }
        }
    }
    // Unclosed, trailing comma, an error after an array read ahead (its position must not move).
    expectSameReading(R"({"positions": [1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18)");
    expectSameReading(R"({"positions": [1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,]})");
    expectSameReading(R"({"positions": [1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18], x})");
    expectSameReading(R"({"positions": [1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18],
                          "positions": [1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18]})");
}

TEST(FastArrays, OnlyAMembersValueIsReadAhead) {
    const std::string a = arrayWith("0.5");
    for (const std::string& text :
         {"[" + a + ", " + a + "]", a, "{" + a + "}", "{\"k\" " + a + "}", "{\"a\": [" + a + "]}",
          "{\"s\": \"" + a + "\", \"t\": \":" + a + "\"}", "{\"s\": \"\\\"\", \"a\": " + a + "}",
          "{\"s\": \"\\\": " + a + "\"}", "{\"s\": \"\\\\\", \"a\": " + a + "}",
          "{\"nul\": \"\\u0000\", \"a\": " + a + "}", "{\"a\":\n" + a + "\n, \"b\": [1, 2]}"}) {
        expectSameReading(text);
    }
}

TEST(FastArrays, ARandomMeshReadsAlike) {
    std::mt19937 random(24);
    std::uniform_real_distribution<double> coordinate(-1e3, 1e3);
    std::uniform_int_distribution<int> index(0, 5000);
    std::vector<std::string> positions, indices;
    for (int i = 0; i < 3000; ++i) {
        char text[40];
        std::snprintf(text, sizeof text, "%.*g", 1 + i % 17, coordinate(random));
        positions.push_back(text);
        indices.push_back(std::to_string(index(random)));
    }
    for (const char* separator : kSeparators) {
        expectSameReading("{\"objects\": [{\"type\": \"mesh\",\n \"positions\": [" + elements(positions, separator) +
                          "],\n \"indices\": [\n" + elements(indices, separator) + "\n]}]}");
    }
}

// What is left for nlohmann is the document without the arrays' characters:
// stepping over them one by one (as padding) was most of the read's cost.
TEST(FastArrays, NlohmannIsLeftOnlyTheTextAroundTheArrays) {
    std::string numbers;
    for (int i = 0; i < 20000; ++i) numbers += (i ? ", " : "") + std::to_string(i) + ".25";
    const std::string around = R"({"objects": [{"type": "mesh", "positions": [)";
    const std::string text = around + numbers + "]}]}";
    const std::optional<PrepackedText> prepacked = prepackNumberArrays(text);
    ASSERT_TRUE(prepacked);
    ASSERT_EQ(prepacked->arrays.size(), 1u);
    EXPECT_EQ(prepacked->arrays[0].size(), 20000u);
    // The text around the array and one placeholder ("\u0000" and its index, quoted).
    EXPECT_EQ(prepacked->text, around.substr(0, around.size() - 1) + "\"\\u00000\"" + "}]}");
    expectSameReading(text);
}

// A string of the document's own spelled as a placeholder ("\u0000" and an
// index) is never taken for one: a document that spells a NUL in any string,
// a key or a value, before or after the arrays, is left to nlohmann whole.
TEST(FastArrays, AStringSpelledAsAPlaceholderStaysAString) {
    const std::string a = arrayWith("0.5", ",");
    for (const std::string& text :
         {"{\"s\": \"\\u00000\", \"a\": " + a + "}", "{\"a\": " + a + ", \"s\": \"\\u00000\"}",
          "{\"\\u00000\": 1, \"a\": " + a + "}", "{\"a\": " + a + ", \"b\": [\"x\\u0000\"]}"}) {
        EXPECT_FALSE(prepackNumberArrays(text).has_value()) << text;
        expectSameReading(text);
    }
    // A backslash outside strings is no JSON: refused as nlohmann refuses it.
    expectSameReading("{\"a\": " + a + ", \\u0000}");
}

// An array read ahead takes at most twice what the memory budget counts for
// it (4 bytes a cell): a vector's growth, no more.
TEST(FastArrays, AnArrayReadAheadTakesAtMostTwiceItsCells) {
    for (int length : {17, 33, 1000, 4097}) {
        std::vector<std::string> values;
        for (int i = 0; i < length; ++i) values.push_back(std::to_string(i) + (i % 3 ? ".5" : ""));
        const std::optional<PrepackedText> prepacked =
            prepackNumberArrays(R"({"a": [)" + elements(values) + R"(], "b": "]"})");
        ASSERT_TRUE(prepacked.has_value()) << length;
        ASSERT_EQ(prepacked->arrays.size(), 1u);
        EXPECT_EQ(prepacked->arrays[0].cells.size(), std::size_t(length));
        EXPECT_LE(prepacked->arrays[0].cells.capacity(), 2 * std::size_t(length));
    }
}

// Where an array may be all numbers is found before any is read: a bracket
// or brace in a string of an array before it does not end that array, and
// the strings after it are still strings.
TEST(FastArrays, BracketsInStringsOfAnArrayDoNotEndIt) {
    const std::string numbers = arrayWith("17.5");
    for (const char* before : {R"(["x]", 5])", R"(["[", 5])", R"(["{", "]"])", R"([5, "]"])"}) {
        const std::string text = R"({"s": )" + std::string(before) + R"(, "a": )" + numbers + "}";
        const std::optional<PrepackedText> prepacked = prepackNumberArrays(text);
        ASSERT_TRUE(prepacked) << text;
        EXPECT_EQ(prepacked->arrays.size(), 1u) << text;
        expectSameReading(text);
    }
}

// Arrays of more than 256 KiB together are read by several threads where
// cores are idle (HelperThreadsTest holds the sharing itself): each is read
// alike, and taken, wherever and in whatever order it was read; the
// arrays around them that are no numbers-only ones (a string with brackets
// in it, a nested array, a word, too few elements) are left as they were.
TEST(FastArrays, LargeArraysReadOnSeveralThreadsReadAlike) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
    std::string text = R"({"s": ["x]", "[y", "{"], "objects": [)";
    std::size_t taken = 0;
    for (int object = 0; object < 6; ++object) {
        std::vector<std::string> floats, indices;
        for (int i = 0; i < 12000; ++i) {
            char number[40];
            std::snprintf(number, sizeof number, "%.6f", coordinate(random));
            floats.push_back(number);
            indices.push_back(std::to_string((i * 7919 + object) % 12000));
        }
        // Every other mesh compact.
        const char* separator = kSeparators[object % 2];
        text += (object ? ", " : "") + std::string(R"({"type": "mesh", "name": "a [b] \"c\" {d}", "positions": [)") +
                elements(floats, separator) + R"(], "indices": [)" + elements(indices, separator) + R"(], "small": [1, 2, 3])" +
                R"(, "nested": [[1, 2], [3]], "word": [1, 2, true, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]})";
        taken += 2;
    }
    text += "]}";
    ASSERT_GT(text.size(), std::size_t(256 * 1024));
    const std::optional<PrepackedText> prepacked = prepackNumberArrays(text);
    ASSERT_TRUE(prepacked);
    EXPECT_EQ(prepacked->arrays.size(), taken) << "each mesh's positions and indices, and nothing else";
    expectSameReading(text);
}

// A long array is read in pieces of kDigestBlockCells elements, cut at
// commas, and joined: the cells, their kind and the first non-indices are
// those of one read, and a bad element anywhere, the first or last of a piece
// included, leaves the whole array to nlohmann. The arrays here are 8 pieces long; the
// element changed is put at every tenth of the array and beside each cut.
TEST(FastArrays, AnArrayReadInPiecesReadsAsOneRead) {
    std::vector<std::string> values;
    for (int i = 0; i < 60000; ++i) values.push_back(std::to_string((i * 7919) % 100000));
    std::vector<std::size_t> places;
    for (std::size_t at = 0; at < values.size(); at += values.size() / 10) places.push_back(at);
    // Where the cuts fall: after every kDigestBlockCells-th element (CellDigest.h).
    const std::string plain = "{\"indices\": [" + elements(values) + "]}";
    std::size_t element = 0;
    for (std::size_t i = kDigestBlockCells; i < values.size(); i += kDigestBlockCells, ++element) {
        places.push_back(i - 1);
        places.push_back(i);
    }
    ASSERT_GE(element, 3u) << "the array must be cut";
    expectSameReading(plain);
    // Read ahead (not left to nlohmann, which would read it alike, only slower),
    // and hashed piece by piece as it was read: the digest of its cells.
    const std::optional<PrepackedText> prepacked = prepackNumberArrays(plain);
    ASSERT_TRUE(prepacked.has_value());
    ASSERT_EQ(prepacked->arrays.size(), 1u);
    const PackedNumbers& read = prepacked->arrays[0];
    ASSERT_EQ(read.size(), values.size());
    ASSERT_TRUE(read.digest.has_value());
    EXPECT_EQ(*read.digest, cellsDigest(read.cells.data(), read.size()));
    // Each place spelled one way, the two ways in turn: the two places beside
    // a cut come as a pair, one spelled each way (and the test's time, a plain
    // reading of the 60,000-element array for each, stays as it was).
    for (std::size_t k = 0; k < places.size(); ++k) {
        for (const char* special : {"0.5", "-1", "1e3", "01", "x", "", "1 2", "4294967296"}) {
            std::vector<std::string> changed = values;
            changed[places[k]] = special;
            expectSameReading("{\"indices\": [" + elements(changed, kSeparators[k % 2]) + "]}");
        }
    }
    // More than 64 non-indices spread over the pieces: the first 64 counted from the array's start.
    std::vector<std::string> mixed = values;
    for (std::size_t at = 100; at < mixed.size(); at += 500) mixed[at] += ".5";
    for (const char* separator : kSeparators) expectSameReading("{\"positions\": [" + elements(mixed, separator) + "]}");
}

}  // namespace
}  // namespace phongd
