#include "FastArrays.h"

#include "WorkBudget.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <system_error>

namespace phongd {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

float floatBits(double value) {
    if (std::fabs(value) > double(std::numeric_limits<float>::max())) {
        return value > 0 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
    }
    return static_cast<float>(value);
}

std::uint32_t cellOf(float value) {
    std::uint32_t cell;
    std::memcpy(&cell, &value, sizeof cell);
    return cell;
}

// One JSON number at text[i]: its end, whether nlohmann would call it an
// index (an integer in [0, 2^32)), and its value; 0 where it is no valid
// number or one to leave to nlohmann.
std::size_t readNumber(std::string_view text, std::size_t i, bool& isIndex, double& value) {
    const std::size_t start = i, n = text.size();
    const bool negative = i < n && text[i] == '-';
    if (negative) ++i;
    if (i < n && text[i] == '0') {
        ++i;
    } else if (i < n && isDigit(text[i])) {
        while (i < n && isDigit(text[i])) ++i;
    } else {
        return 0;
    }
    bool integer = true;
    if (i < n && text[i] == '.') {
        ++i;
        if (i >= n || !isDigit(text[i])) return 0;
        while (i < n && isDigit(text[i])) ++i;
        integer = false;
    }
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
        if (i >= n || !isDigit(text[i])) return 0;
        while (i < n && isDigit(text[i])) ++i;
        integer = false;
    }
    const char* first = text.data() + start;
    const char* last = text.data() + i;
    if (integer && negative) {  // nlohmann: number_integer; "-0" is 0, an index
        std::int64_t v = 0;
        const auto [end, error] = std::from_chars(first, last, v);
        if (error != std::errc() || end != last) return 0;
        isIndex = v >= 0;
        value = double(v);
    } else if (integer) {  // number_unsigned
        std::uint64_t v = 0;
        const auto [end, error] = std::from_chars(first, last, v);
        if (error != std::errc() || end != last) return 0;  // past 64 bits: nlohmann reads it as a float
        isIndex = v <= UINT32_MAX;
        value = double(v);
    } else {  // number_float: correctly rounded, as strtod
        const auto [end, error] = std::from_chars(first, last, value);
        if (error != std::errc() || end != last || !std::isfinite(value)) return 0;
        isIndex = false;
    }
    return i;
}

// The array at text[i] ('['), numbers only: its end (one past ']'), or 0.
std::size_t readArray(std::string_view text, std::size_t i, PackedNumbers& packed) {
    const std::size_t n = text.size();
    ++i;
    while (i < n && isSpace(text[i])) ++i;
    while (true) {
        bool isIndex = false;
        double value = 0.0;
        checkWorkBudget();  // a unit of the request's work, as each number the plain reader reads is
        i = readNumber(text, i, isIndex, value);
        if (i == 0) return 0;
        appendPacked(packed, isIndex, value);
        while (i < n && isSpace(text[i])) ++i;
        if (i >= n) return 0;
        if (text[i] == ']') return i + 1;
        if (text[i] != ',') return 0;
        ++i;
        while (i < n && isSpace(text[i])) ++i;
    }
}

}  // namespace

void appendPacked(PackedNumbers& packed, bool isIndex, double asDouble) {
    if (packed.asIndices && !isIndex) {
        // The first element that is no index: every cell becomes a float.
        for (std::uint32_t& cell : packed.cells) cell = cellOf(static_cast<float>(cell));
        packed.asIndices = false;
    }
    if (!isIndex) {
        if (packed.nonIndices.size() < 64) packed.nonIndices.push_back(packed.cells.size());
        ++packed.nonIndexCount;
    }
    packed.cells.push_back(packed.asIndices ? static_cast<std::uint32_t>(asDouble) : cellOf(floatBits(asDouble)));
}

std::optional<std::size_t> placeholderIndex(const std::string& text) {
    if (text.size() < 2 || text[0] != '\0') return std::nullopt;
    std::size_t index = 0;
    const auto [end, error] = std::from_chars(text.data() + 1, text.data() + text.size(), index);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return index;
}

std::optional<PrepackedText> prepackNumberArrays(std::string_view text) {
    if (text.find("\\u0000") != std::string_view::npos) return std::nullopt;
    PrepackedText result;
    const std::size_t n = text.size();
    std::size_t copied = 0;  // text[0, copied) is in result.text
    char previous = 0;       // the last character outside strings and white space
    for (std::size_t i = 0; i < n;) {
        const char c = text[i];
        if (c == '"') {
            for (++i; i < n && text[i] != '"'; ++i) {
                if (text[i] == '\\') ++i;
            }
            ++i;
            previous = '"';
            continue;
        }
        if (c == '[' && previous == ':') {
            PackedNumbers packed;
            const std::size_t end = readArray(text, i, packed);
            const std::string placeholder = "\"\\u0000" + std::to_string(result.arrays.size()) + "\"";
            if (end != 0 && packed.size() > kInlineElements) {
                result.text.append(text.substr(copied, i - copied));
                result.text.append(placeholder);
                copied = end;
                result.arrays.push_back(std::move(packed));
                i = end;
                previous = ']';
                continue;
            }
        }
        if (!isSpace(c)) previous = c;
        ++i;
    }
    if (result.arrays.empty()) return std::nullopt;
    result.text.append(text.substr(copied));
    return result;
}

}  // namespace phongd
