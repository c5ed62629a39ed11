// readJsonNumber (JsonNumber.h) gives every number the value nlohmann's
// reader gives it, bit for bit: the double strtod rounds it to (and so the
// float a packed array keeps of it), the kind (index or not), and the same
// refusals.
#include "JsonNumber.h"
#include "SampleCount.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <system_error>

namespace phongd {
namespace {

std::uint64_t bitsOf(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

std::uint32_t bitsOf(float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

// Whether the number is one JsonNumber.h leaves to nlohmann: an integer past
// 64 bits, a float std::from_chars calls out of range or that is not finite.
bool leftToNlohmann(const std::string& text) {
    const char* first = text.data();
    const char* last = first + text.size();
    if (text.find_first_of(".eE") == std::string::npos) {
        std::int64_t signedValue = 0;
        std::uint64_t unsignedValue = 0;
        const auto read = text[0] == '-' ? std::from_chars(first, last, signedValue).ec
                                         : std::from_chars(first, last, unsignedValue).ec;
        return read != std::errc();
    }
    double value = 0.0;
    return std::from_chars(first, last, value).ec != std::errc() || !std::isfinite(value);
}

// How many numbers readShortNumberFilling took, and of them how many had
// more than eight fraction digits (its second look): the tests below check
// that its path was walked, not only the general one.
struct FillingCounts {
    long taken = 0;
    long longFractions = 0;
};
FillingCounts g_filling;

// The number as nlohmann reads it, and as the packed arrays then keep it.
void expectAsNlohmann(const std::string& text) {
    SCOPED_TRACE(text);
    const JsonNumber number = readJsonNumber(text, 0);
    if (leftToNlohmann(text)) {
        EXPECT_EQ(number.end, 0u);
        return;
    }
    const nlohmann::json parsed = nlohmann::json::parse(text);
    ASSERT_TRUE(parsed.is_number());
    ASSERT_EQ(number.end, text.size());
    const double expected = parsed.get<double>();
    EXPECT_EQ(bitsOf(number.value), bitsOf(expected)) << number.value << " vs " << expected;
    EXPECT_EQ(bitsOf(static_cast<float>(number.value)), bitsOf(static_cast<float>(expected)));
    const bool index = (parsed.is_number_unsigned() && parsed.get<std::uint64_t>() <= UINT32_MAX) ||
                       (parsed.is_number_integer() && !parsed.is_number_unsigned() && parsed.get<std::int64_t>() >= 0);
    EXPECT_EQ(number.isIndex, index);
    if (parsed.is_number_float()) {  // and strtod's double, what nlohmann calls
        EXPECT_EQ(bitsOf(number.value), bitsOf(std::strtod(text.c_str(), nullptr)));
    }
    // Inside an array, with text after it: short numbers then take the
    // one-look path, longer ones are read eight bytes at a time, a digit run
    // ending anywhere in such a word, digits among the bytes that follow the
    // number included, and the bytes either side of the digits in ASCII ('/'
    // and ':') ending it.
    const bool hasExponent = text.find_first_of("eE") != std::string::npos;
    const bool hasFraction = text.find('.') != std::string::npos;
    for (const char* after : {",", "]", ", 12345678", "]12345678901234567890", "/1234567890123456",
                              ":1234567890123456", "e", "e,1234567890123456", "E]1234567890123456", ".",
                              ".]1234567890123456"}) {
        const std::string inArray = "[" + text + after;
        const JsonNumber within = readJsonNumber(inArray, 1);
        // An 'e' after a number without one is an exponent without digits, a
        // '.' after an integer a fraction without digits: no number.
        if ((after[0] == 'e' || after[0] == 'E') && !hasExponent) {
            EXPECT_EQ(within.end, 0u) << inArray;
            continue;
        }
        if (after[0] == '.' && !hasExponent && !hasFraction) {
            EXPECT_EQ(within.end, 0u) << inArray;
            continue;
        }
        EXPECT_EQ(within.end, 1 + text.size()) << inArray;
        EXPECT_EQ(bitsOf(within.value), bitsOf(number.value)) << inArray;
        EXPECT_EQ(within.isIndex, number.isIndex) << inArray;
        // An array's reader that knows the element ends at its separator:
        // the same value and kind where the short read takes it (the bytes
        // it may look at past the number padded).
        if (after[0] != ',' && after[0] != ']') continue;
        const std::string padded = inArray + std::string(jsonNumber::kFillingNumberBytes, ' ');
        jsonNumber::ShortNumber filling;
        if (!jsonNumber::readShortNumberFilling(padded.data() + 1, padded.data() + 1 + text.size(), filling)) continue;
        ++g_filling.taken;
        const std::size_t point = text.find('.');
        if (point != std::string::npos && text.size() - point - 1 > 8) ++g_filling.longFractions;
        EXPECT_NE(number.end, 0u) << inArray << ": taken short, refused by the general read";
        EXPECT_EQ(bitsOf(filling.value), bitsOf(number.value)) << inArray;
        EXPECT_EQ(filling.isIndex, number.isIndex) << inArray;
        if (filling.isIndex) {
            EXPECT_EQ(double(filling.integer), number.value) << inArray;
        }
    }
}

std::string digitsOf(std::mt19937_64& random, int count, bool leadingZeroAllowed) {
    std::string text;
    for (int i = 0; i < count; ++i) {
        const int low = (i == 0 && !leadingZeroAllowed) ? 1 : 0;
        text += char('0' + std::uniform_int_distribution<int>(low, 9)(random));
    }
    return text;
}

// The edges of the one-operation path: 2^53 as the digits, 10^±22 as the
// scale, 19 digits and 20, zeros, the ends of float's and double's range.
TEST(JsonNumber, TheEdgesOfTheExactPathReadAsNlohmannReadsThem) {
    for (const char* text :
         {"0", "-0", "0.0", "-0.0", "0e0", "-0e-5", "1", "-1", "4294967295", "4294967296", "-4294967296",
          "9007199254740992", "9007199254740993", "9007199254740992.0", "9007199254740993.0", "9007199254740993e-5",
          "900719925474099.3", "900719925474099.5", "9223372036854775807", "-9223372036854775807",
          "-9223372036854775808", "-9223372036854775809", "18446744073709551615", "18446744073709551616",
          "1234567890123456789", "-1234567890123456789", "12345678901234567890", "1234567890123456789.5",
          "0.1234567890123456789", "0.12345678901234567890", "1e22", "1e23", "1e-22", "1e-23", "9007199254740991e22",
          "9007199254740991e-22", "9007199254740991e23", "9007199254740991e-23", "0.1", "0.2", "0.3", "2.5e-3",
          "1E+3", "1e38", "3.4028234663852886e38", "3.4028235677973366e38", "3.5e38", "1.1754943508222875e-38",
          "1.4e-45", "7e-46", "1e308", "1.7976931348623157e308", "1e309", "-1e400", "1e-400", "4.9e-324",
          "2.4703282292062328e-324", "0.000001", "123456.789e-3", "16777217", "16777217.0", "1.00000001",
          "0.7071067811865476", "-0.987654", "1e0000000000000000000001"}) {
        expectAsNlohmann(text);
    }
}

// Random numbers of every shape a mesh's writer makes and more: 1 to 24
// digits, a fraction or none, an exponent or none (within and past the
// one-operation path's ±22), each compared with nlohmann's and strtod's.
TEST(JsonNumber, RandomNumbersReadAsNlohmannReadsThem) {
    g_filling = {};
    std::mt19937_64 random(2024);
    std::uniform_int_distribution<int> coin(0, 1);
    std::uniform_int_distribution<int> integerDigits(1, 17), fractionDigits(1, 20), exponent(-40, 40);
    // A tenth of the numbers under the sanitizers (SampleCount.h): each shape
    // of number (sign, digits, fraction, exponent) is still drawn thousands of times.
    for (int i = 0; i < test::sampleCount(200000, 20000); ++i) {
        std::string text = coin(random) ? "-" : "";
        text += coin(random) ? "0" : digitsOf(random, integerDigits(random), false);
        const bool fraction = i % 7 != 0;
        if (fraction) text += "." + digitsOf(random, fractionDigits(random), true);
        if (i % 3 == 0) text += (coin(random) ? "e" : "E") + std::to_string(exponent(random));
        expectAsNlohmann(text);
        if (::testing::Test::HasFailure()) return;
    }
    // The shortest text of random doubles and floats, as a writer (printf %.17g, %.9g) spells them.
    std::uniform_real_distribution<double> coordinate(-1e3, 1e3);
    for (int i = 0; i < test::sampleCount(100000, 10000); ++i) {
        char text[40];
        std::snprintf(text, sizeof text, "%.*g", 1 + i % 17, coordinate(random));
        expectAsNlohmann(text);
        if (::testing::Test::HasFailure()) return;
    }
    // Coordinates of a unit mesh as float-exact writers spell them (%.9g: "-0.123456791").
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    for (int i = 0; i < test::sampleCount(50000, 5000); ++i) {
        char text[40];
        std::snprintf(text, sizeof text, "%.9g", double(unit(random)));
        expectAsNlohmann(text);
        if (::testing::Test::HasFailure()) return;
    }
    // The short read was walked, its second look at a long fraction too.
    EXPECT_GT(g_filling.taken, test::sampleCount(100000, 10000));
    EXPECT_GT(g_filling.longFractions, test::sampleCount(20000, 2000));
}

TEST(JsonNumber, TextThatIsNoJsonNumberIsRefused) {
    for (const char* text : {"", "-", "+1", "1.", ".5", "1e", "1e+", "1e-", "--1", "NaN",
                             "Infinity", "-Infinity", "e5", "\"7\""}) {
        EXPECT_EQ(readJsonNumber(text, 0).end, 0u) << text;
    }
    // A number ends where its grammar does; what follows is the array's to read.
    EXPECT_EQ(readJsonNumber("12,3", 0).end, 2u);
    EXPECT_EQ(readJsonNumber("[0.5]", 1).end, 4u);
    EXPECT_EQ(readJsonNumber("01", 0).end, 1u);  // "0", then the array's reader refuses the '1'
    EXPECT_EQ(readJsonNumber("-01", 0).end, 2u);
    EXPECT_EQ(readJsonNumber("0x10", 0).end, 1u);
}

}  // namespace
}  // namespace phongd
