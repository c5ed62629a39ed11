#include "JsonNumber.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

namespace phongd {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// 10^0 … 10^22: every one exact as a double (5^22 < 2^53).
constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kExactSignificand = std::uint64_t(1) << 53;
constexpr int kMaxDigits = 19;  // 10^19 − 1 < 2^64: the gathered digits cannot wrap

// The number the way the reader did it before the fast path: exact, two passes.
JsonNumber readByFromChars(const char* first, const char* last, bool integer, bool negative, JsonNumber number) {
    if (integer && negative) {  // nlohmann: number_integer; "-0" is 0, an index
        std::int64_t v = 0;
        const auto [end, error] = std::from_chars(first, last, v);
        if (error != std::errc() || end != last) return {};
        number.isIndex = v >= 0;
        number.value = double(v);
    } else if (integer) {  // number_unsigned
        std::uint64_t v = 0;
        const auto [end, error] = std::from_chars(first, last, v);
        if (error != std::errc() || end != last) return {};  // past 64 bits: nlohmann reads it as a float
        number.isIndex = v <= UINT32_MAX;
        number.value = double(v);
    } else {  // number_float: correctly rounded, as strtod
        const auto [end, error] = std::from_chars(first, last, number.value);
        if (error != std::errc() || end != last || !std::isfinite(number.value)) return {};
        number.isIndex = false;
    }
    return number;
}

}  // namespace

JsonNumber readJsonNumber(std::string_view text, std::size_t i) {
    const std::size_t start = i, n = text.size();
    const bool negative = i < n && text[i] == '-';
    if (negative) ++i;
    std::uint64_t digits = 0;  // every digit of the number, integer part and fraction, while at most kMaxDigits
    int digitCount = 0;
    if (i < n && text[i] == '0') {
        ++i;
        ++digitCount;
    } else if (i < n && isDigit(text[i])) {
        for (; i < n && isDigit(text[i]); ++i, ++digitCount) digits = digits * 10 + std::uint64_t(text[i] - '0');
    } else {
        return {};
    }
    bool integer = true;
    int fractionDigits = 0;
    if (i < n && text[i] == '.') {
        ++i;
        if (i >= n || !isDigit(text[i])) return {};
        for (; i < n && isDigit(text[i]); ++i, ++digitCount, ++fractionDigits) {
            digits = digits * 10 + std::uint64_t(text[i] - '0');
        }
        integer = false;
    }
    int exponent = 0;
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        const bool negativeExponent = i < n && text[i] == '-';
        if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
        if (i >= n || !isDigit(text[i])) return {};
        for (; i < n && isDigit(text[i]); ++i) {
            if (exponent < 100000) exponent = exponent * 10 + (text[i] - '0');  // far past any double's range
        }
        if (negativeExponent) exponent = -exponent;
        integer = false;
    }

    JsonNumber number;
    number.end = i;
    if (digitCount <= kMaxDigits) {
        if (integer && !negative) {  // number_unsigned: the digits are the value
            number.isIndex = digits <= UINT32_MAX;
            number.value = double(digits);
            return number;
        }
        if (integer && digitCount < kMaxDigits) {  // number_integer, well inside int64's range
            const std::int64_t v = -std::int64_t(digits);
            number.isIndex = v >= 0;  // "-0"
            number.value = double(v);
            return number;
        }
        const int scale = exponent - fractionDigits;  // the value is ±digits · 10^scale
        if (!integer && digits <= kExactSignificand && scale >= -22 && scale <= 22) {
            const double significand = double(digits);  // exact
            const double magnitude = scale < 0 ? significand / kPowersOfTen[-scale] : significand * kPowersOfTen[scale];
            number.value = negative ? -magnitude : magnitude;
            return number;
        }
    }
    return readByFromChars(text.data() + start, text.data() + i, integer, negative, number);
}

}  // namespace phongd
