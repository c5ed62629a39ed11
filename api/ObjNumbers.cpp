#include "ObjNumbers.h"

#include "WorkBudget.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <system_error>

namespace phongd {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// The token as the message quotes it: short, whatever the client sent.
std::string quoted(std::string_view token) {
    std::string text(token.substr(0, 40));
    for (char& c : text) {
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    }
    return "\"" + text + (token.size() > 40 ? "…\"" : "\"");
}

// A decimal number as OBJ and MTL write it: an optional sign, digits, an
// optional fraction and exponent. Not "nan", "inf" or hexadecimal, which
// std::from_chars would take.
bool finiteNumber(std::string_view token) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    if (token.empty()) return false;
    for (char c : token) {
        const bool allowed = (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
        if (!allowed) return false;
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error != std::errc() || end != token.data() + token.size()) return false;
    return std::isfinite(value) && std::fabs(value) <= double(std::numeric_limits<float>::max());
}

// A number tinyobjloader turns into an int (a "vw" line's vertex and joint
// ids): converting one past an int's range is undefined behaviour.
bool intRangeNumber(std::string_view token) {
    if (!finiteNumber(token)) return false;
    double value = 0.0;
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    std::from_chars(token.data(), token.data() + token.size(), value);
    return std::fabs(value) < 2147483647.0;
}

// One part of a face corner ("v", "vt" or "vn" of "v/vt/vn"): a nonzero
// integer that fits a 32-bit int (OBJ numbers from 1; negative: relative).
bool faceIndex(std::string_view part) {
    if (part.empty()) return false;
    std::int32_t value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    return error == std::errc() && end == part.data() + part.size() && value != 0;
}

// "v/vt/vn", "v//vn", "v/vt" or "v": the vertex is required, the others may be empty.
bool faceCorner(std::string_view corner) {
    for (int part = 0; part < 3; ++part) {
        const std::size_t slash = corner.find('/');
        const std::string_view index = corner.substr(0, slash);
        if (!(index.empty() && part > 0) && !faceIndex(index)) return false;
        if (slash == std::string_view::npos) return true;
        corner.remove_prefix(slash + 1);
    }
    return false;  // a fourth part
}

// Calls check(keyword, token) for every token after the line's first, line by
// line (numbered from 1); the first refusal's words, naming the line.
template <typename Check>
std::optional<std::string> eachToken(std::string_view text, Check check) {
    std::size_t lineNumber = 0;
    for (std::size_t at = 0; at < text.size();) {
        checkWorkBudget();
        std::size_t end = text.find('\n', at);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(at, end - at);
        at = end + 1;
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        line = line.substr(0, line.find('#'));
        std::string_view keyword;
        for (std::size_t i = 0; i < line.size();) {
            while (i < line.size() && isBlank(line[i])) ++i;
            const std::size_t start = i;
            while (i < line.size() && !isBlank(line[i])) ++i;
            if (i == start) break;
            const std::string_view token = line.substr(start, i - start);
            if (keyword.empty()) {
                keyword = token;
                continue;
            }
            if (std::optional<std::string> problem = check(keyword, token)) {
                return "line " + std::to_string(lineNumber) + ": " + *problem;
            }
        }
    }
    return std::nullopt;
}

bool isOneOf(std::string_view word, std::initializer_list<std::string_view> words) {
    for (std::string_view w : words) {
        if (w == word) return true;
    }
    return false;
}

}  // namespace

std::optional<std::string> checkObjNumbers(std::string_view obj) {
    return eachToken(obj, [](std::string_view keyword, std::string_view token) -> std::optional<std::string> {
        if (isOneOf(keyword, {"v", "vn", "vt"}) && !finiteNumber(token)) {
            return std::string(keyword) + " value " + quoted(token) + " is not a finite number";
        }
        if (keyword == "vw" && !intRangeNumber(token)) {
            // Skin weights are not read, but tinyobjloader converts their ids to int.
            return "vw value " + quoted(token) + " is not a finite number within a 32-bit int";
        }
        if (keyword == "f" && !faceCorner(token)) {
            return "face corner " + quoted(token) + " is not nonzero integer indices within a 32-bit int";
        }
        return std::nullopt;
    });
}

std::optional<std::string> checkMtlNumbers(std::string_view mtl) {
    return eachToken(mtl, [](std::string_view keyword, std::string_view token) -> std::optional<std::string> {
        if (isOneOf(keyword, {"Ka", "Kd", "Ks", "Ke", "Tf", "Ns", "Ni", "d", "Tr", "illum"}) && !finiteNumber(token)) {
            return std::string(keyword) + " value " + quoted(token) + " is not a finite number";
        }
        return std::nullopt;
    });
}

}  // namespace phongd
