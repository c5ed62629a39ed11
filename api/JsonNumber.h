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
JsonNumber readJsonNumber(std::string_view text, std::size_t i);

}  // namespace phongd
