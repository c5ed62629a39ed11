#pragma once
// One JSON number read in one pass, to the value nlohmann's reader gives it:
// the read-ahead of long number arrays (FastArrays.h) calls it for each of an
// inline mesh's hundreds of thousands of numbers.
//
// nlohmann reads an integer as a 64-bit integer (unsigned, or signed when it
// has a minus sign) and anything else as a double, correctly rounded
// (strtod). Here the digits are gathered while the grammar is checked, and a
// number of at most 19 digits whose value is m·10^e with m ≤ 2^53 and
// |e| ≤ 22 is converted by one IEEE multiplication or division of two exact
// doubles, which is correctly rounded too (Clinger's fast path): the same
// double, bit for bit. Every other number goes to std::from_chars, which is
// correctly rounded as well.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace phongd {

struct JsonNumber {
    std::size_t end = 0;   // one past the number's last character; 0: no valid number, or one to leave to nlohmann
    bool isIndex = false;  // an integer in [0, 2^32), what nlohmann's packed arrays keep as an index
    double value = 0.0;    // the integer as a double, or the float
};

// The number starting at text[i] (JSON's grammar: no '+', no leading zeros,
// digits on both sides of '.'). end is 0 where the text is no number, where
// an integer does not fit nlohmann's 64 bits (it reads it as a float), and
// where a float is not finite: nlohmann refuses or reads those itself.
//
// Defined here, inline, so that the array loop that calls it keeps the
// number in registers: a call per number, its answer returned through
// memory, cost more than reading the number.
JsonNumber readJsonNumber(std::string_view text, std::size_t i);

namespace jsonNumber {

inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

// 10^0 … 10^22: every one exact as a double (5^22 < 2^53).
inline constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
inline constexpr std::uint64_t kExactSignificand = std::uint64_t(1) << 53;
inline constexpr int kMaxDigits = 19;  // 10^19 − 1 < 2^64: the gathered digits cannot wrap
inline constexpr std::uint64_t kIntegerPowersOfTen[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// Eight bytes of text as one word, the first byte lowest, each XORed with
// '0': a digit's byte becomes its value 0…9, any other byte something else.
inline std::uint64_t digitValuesAt(const char* bytes) {
    std::uint64_t word;
    std::memcpy(&word, bytes, sizeof word);
    return word ^ 0x3030303030303030u;
}

// How many of the word's bytes, from the first, are digits: a byte is one
// where its value is below 10, i.e. where adding 0x76 to its low seven bits
// leaves the top bit clear and that bit was clear already (no carry leaves a
// byte: 0x7f + 0x76 < 0x100).
inline int leadingDigits(std::uint64_t values) {
    const std::uint64_t notDigit =
        (((values & 0x7f7f7f7f7f7f7f7fu) + 0x7676767676767676u) | values) & 0x8080808080808080u;
    return notDigit ? __builtin_ctzll(notDigit) / 8 : 8;
}

// The number written by eight digit values, the first the most significant
// (leading zeros allowed): pairs, then fours, then all eight, each step one
// multiplication of the whole word (the SWAR conversion simdjson uses).
inline std::uint64_t eightDigitsValue(std::uint64_t values) {
    values = (values * 10) + (values >> 8);  // each byte pair: 10·first + second
    values = (((values & 0x000000ff000000ffu) * (100 + (1000000ull << 32))) +
              (((values >> 16) & 0x000000ff000000ffu) * (1 + (10000ull << 32)))) >>
             32;
    return values & 0xffffffffu;
}

// Steps over the digits that start at text[i], eight at a time where eight
// bytes are left: adds their count to `count`, and their value to `digits`
// while the count stays within kMaxDigits (past it the digits are never
// used: such a number goes to from_chars). Returns the index after them.
inline std::size_t digitRun(std::string_view text, std::size_t i, std::uint64_t& digits, int& count) {
    const std::size_t n = text.size();
    while (i + 8 <= n) {
        const std::uint64_t values = digitValuesAt(text.data() + i);
        const int run = leadingDigits(values);
        if (run == 0) return i;
        // Shifted up, the bytes past the run drop off and the run reads as
        // eight digits with leading zeros.
        if (count + run <= kMaxDigits) digits = digits * kIntegerPowersOfTen[run] + eightDigitsValue(values << (8 * (8 - run)));
        count += run;
        i += run;
        if (run < 8) return i;
    }
    for (; i < n && isDigit(text[i]); ++i, ++count) {
        if (count < kMaxDigits) digits = digits * 10 + std::uint64_t(text[i] - '0');
    }
    return i;
}

// The number text[first, last) as nlohmann would read it, by std::from_chars:
// what the one-operation path leaves (past 19 digits, 2^53 or 10^±22).
JsonNumber readByFromChars(const char* first, const char* last, bool integer, bool negative, JsonNumber number);

// The bytes readShortNumber may look at from the number's first.
inline constexpr std::size_t kShortNumberBytes = 17;

// A short number's sign and integer part, [-]d{1,7} with no leading zero,
// read with one eight-byte look; p moves past them. false: no such start.
inline bool readShortInteger(const char*& p, bool& negative, std::uint64_t& integerPart) {
    negative = *p == '-';
    p += negative;
    const std::uint64_t integerValues = digitValuesAt(p);
    const int integerRun = leadingDigits(integerValues);
    if (integerRun == 0 || integerRun == 8 || (integerRun > 1 && *p == '0')) return false;
    // One digit (a coordinate's "0." or "-1."), else the run shifted up: the
    // bytes past it drop off and it reads as eight digits with leading zeros.
    integerPart =
        integerRun == 1 ? (integerValues & 0xff) : eightDigitsValue(integerValues << (8 * (8 - integerRun)));
    p += integerRun;
    return true;
}

// integerPart.fraction, the fraction's `fractionRun` digit values (1 … 8)
// the first bytes of fractionValues: at most 15 digits, below 2^53, and the
// scale within 10^-8, so one exact division, correctly rounded (Clinger's path).
inline double shortFractionMagnitude(std::uint64_t integerPart, std::uint64_t fractionValues, int fractionRun) {
    const std::uint64_t digits = integerPart * kIntegerPowersOfTen[fractionRun] +
                                 eightDigitsValue(fractionValues << (8 * (8 - fractionRun)));
    return double(digits) / kPowersOfTen[fractionRun];
}

// The common short number, [-]d{1,7}[.d{1,7}] with no exponent, read with
// one eight-byte look at each of its digit runs and no loop: what a mesh's
// writer spells nearly every number as. The same operations as the general
// reading below, so the same double. false leaves the number to that
// reading (a longer run, an exponent, a leading zero, no digit, …).
inline bool readShortNumber(const char* text, std::size_t i, JsonNumber& number) {
    const char* p = text + i;
    bool negative;
    std::uint64_t integerPart;
    if (!readShortInteger(p, negative, integerPart)) return false;
    if (*p != '.') {
        if ((*p | 0x20) == 'e') return false;
        number.end = std::size_t(p - text);
        if (negative) {  // number_integer; "-0" is 0, an index
            const std::int64_t v = -std::int64_t(integerPart);
            number.isIndex = v >= 0;
            number.value = double(v);
        } else {  // number_unsigned, at most 7 digits: an index
            number.isIndex = true;
            number.value = double(integerPart);
        }
        return true;
    }
    ++p;
    const std::uint64_t fractionValues = digitValuesAt(p);
    const int fractionRun = leadingDigits(fractionValues);
    if (fractionRun == 0 || fractionRun == 8 || (p[fractionRun] | 0x20) == 'e') return false;
    const double magnitude = shortFractionMagnitude(integerPart, fractionValues, fractionRun);
    number.end = std::size_t(p + fractionRun - text);
    number.isIndex = false;
    number.value = negative ? -magnitude : magnitude;
    return true;
}

// The bytes readShortNumberFilling may look at from the number's first.
inline constexpr std::size_t kFillingNumberBytes = 25;

// The short number that fills text[first, end) exactly, where an array's
// reader knows its end already (the separator after it): readShortNumber's
// shape with a fraction of up to 15 digits, and at most 15 digits in all (a
// float's shortest exact spelling, "-0.123456791", is 10): below 2^53 and the
// scale within 10^-15, still one exact division. Read to the value
// readJsonNumber gives it, with neither readShortNumber's look for an
// exponent after it nor its end to work out. An integer keeps its digits as
// an integer, so that an index needs no conversion. false: anything else
// (white space, an exponent, a longer run, a leading zero, no number), for
// readJsonNumber to read or refuse. kFillingNumberBytes bytes from `first`
// must be readable.
struct ShortNumber {
    bool isIndex = false;       // a non-negative integer ("-0" too): every one here is below 2^32
    std::uint64_t integer = 0;  // its value, where isIndex
    double value = 0.0;         // the number as nlohmann reads it
};

inline bool readShortNumberFilling(const char* first, const char* end, ShortNumber& number) {
    const char* p = first;
    bool negative;
    std::uint64_t integerPart;
    if (!readShortInteger(p, negative, integerPart)) return false;
    if (p == end) {  // number_unsigned, or number_integer: "-0" is 0, an index
        number.isIndex = !negative || integerPart == 0;
        number.integer = integerPart;
        number.value = double(negative ? -std::int64_t(integerPart) : std::int64_t(integerPart));
        return true;
    }
    if (*p != '.') return false;
    ++p;
    const std::uint64_t fractionValues = digitValuesAt(p);
    const int fractionRun = leadingDigits(fractionValues);
    double magnitude;
    if (fractionRun != 0 && p + fractionRun == end) {
        magnitude = shortFractionMagnitude(integerPart, fractionValues, fractionRun);
    } else if (fractionRun == 8) {  // eight fraction digits, and more in the next eight bytes
        const std::uint64_t moreValues = digitValuesAt(p + 8);
        const int moreRun = leadingDigits(moreValues);
        const std::ptrdiff_t integerDigits = (p - 1 - first) - negative;
        if (moreRun == 0 || p + 8 + moreRun != end || integerDigits + 8 + moreRun > 15) return false;
        const std::uint64_t digits =
            (integerPart * kIntegerPowersOfTen[8] + eightDigitsValue(fractionValues)) * kIntegerPowersOfTen[moreRun] +
            eightDigitsValue(moreValues << (8 * (8 - moreRun)));
        magnitude = double(digits) / kPowersOfTen[8 + moreRun];
    } else {
        return false;
    }
    number.isIndex = false;
    number.value = negative ? -magnitude : magnitude;
    return true;
}

}  // namespace jsonNumber

inline JsonNumber readJsonNumber(std::string_view text, std::size_t i) {
    using namespace jsonNumber;
    const std::size_t start = i, n = text.size();
    if (i + kShortNumberBytes <= n) {
        JsonNumber number;
        if (readShortNumber(text.data(), i, number)) return number;
    }
    const bool negative = i < n && text[i] == '-';
    if (negative) ++i;
    std::uint64_t digits = 0;  // every digit of the number, integer part and fraction, while at most kMaxDigits
    int digitCount = 0;
    if (i < n && text[i] == '0') {
        ++i;
        ++digitCount;
    } else if (i < n && isDigit(text[i])) {
        i = digitRun(text, i, digits, digitCount);
    } else {
        return {};
    }
    bool integer = true;
    int fractionDigits = 0;
    if (i < n && text[i] == '.') {
        ++i;
        if (i >= n || !isDigit(text[i])) return {};
        const int before = digitCount;
        i = digitRun(text, i, digits, digitCount);
        fractionDigits = digitCount - before;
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
