#include "FastArrays.h"

#include "JsonNumber.h"
#include "JsonStringScan.h"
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

// The first element that is no index: every cell becomes a float. Once an
// array, so kept out of the per-number path.
__attribute__((noinline)) void cellsBecomeFloats(PackedNumbers& packed) {
    for (std::uint32_t& cell : packed.cells) cell = cellOf(static_cast<float>(cell));
    packed.asIndices = false;
}

// appendPacked, inlined into the read of each number.
inline void appendCell(PackedNumbers& packed, bool isIndex, double asDouble) {
    if (packed.asIndices && !isIndex) cellsBecomeFloats(packed);
    if (!isIndex) {
        if (packed.nonIndices.size() < 64) packed.nonIndices.push_back(packed.cells.size());
        ++packed.nonIndexCount;
    }
    packed.cells.push_back(packed.asIndices ? static_cast<std::uint32_t>(asDouble) : cellOf(floatBits(asDouble)));
}

// The array at text[i] ('['), numbers only: its end (one past ']'), or 0.
std::size_t readArray(std::string_view text, std::size_t i, PackedNumbers& packed) {
    const std::size_t n = text.size();
    ++i;
    while (i < n && isSpace(text[i])) ++i;
    while (true) {
        checkWorkBudget();  // a unit of the request's work, as each number the plain reader reads is
        const JsonNumber number = readJsonNumber(text, i);
        if (number.end == 0) return 0;
        i = number.end;
        appendCell(packed, number.isIndex, number.value);
        while (i < n && isSpace(text[i])) ++i;
        if (i >= n) return 0;
        if (text[i] == ']') return i + 1;
        if (text[i] != ',') return 0;
        ++i;
        while (i < n && isSpace(text[i])) ++i;
    }
}

}  // namespace

void appendPacked(PackedNumbers& packed, bool isIndex, double asDouble) { appendCell(packed, isIndex, asDouble); }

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
    SteppedBytes stepped;    // the request's work: every byte of the body
    for (std::size_t i = 0; i < n;) {
        const char c = text[i];
        if (c == '"') {
            i = jsonStringEnd(text, i + 1, stepped) + 1;
            previous = '"';
            continue;
        }
        stepped.step(1);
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
