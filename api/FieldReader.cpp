#include "FieldReader.h"

#include <cfloat>
#include <cmath>
#include <limits>
#include <sstream>

namespace phongd {

using nlohmann::json;

Range Range::any() { return {-DBL_MAX, DBL_MAX}; }
Range Range::atLeast(double min) { return {min, DBL_MAX}; }
Range Range::above(double min) { return {min, DBL_MAX, true, false}; }
Range Range::unit() { return {0.0, 1.0}; }

std::string formatNumber(double value) {
    std::ostringstream out;
    out.precision(10);
    out << value;
    return out.str();
}

namespace {

const char* typeName(const json& value) {
    switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::binary: return "binary";
    case json::value_t::discarded: return "nothing";
    default: return "a number";
    }
}

std::string rangeText(Range range) {
    const bool hasMin = range.min > -DBL_MAX;
    const bool hasMax = range.max < DBL_MAX;
    if (hasMin && hasMax) {
        return std::string("must be in ") + (range.minExclusive ? "(" : "[") +
               formatNumber(range.min) + ", " + formatNumber(range.max) +
               (range.maxExclusive ? ")" : "]");
    }
    if (hasMin) return std::string("must be ") + (range.minExclusive ? "> " : ">= ") + formatNumber(range.min);
    return std::string("must be ") + (range.maxExclusive ? "< " : "<= ") + formatNumber(range.max);
}

bool inRange(double value, Range range) {
    if (range.minExclusive ? !(value > range.min) : !(value >= range.min)) return false;
    if (range.maxExclusive ? !(value < range.max) : !(value <= range.max)) return false;
    return true;
}

}  // namespace

FieldReader::FieldReader(const json& node, std::string pointer, Problems& problems)
    : m_node(node), m_pointer(std::move(pointer)), m_problems(problems) {}

bool FieldReader::has(const char* key) const {
    return m_node.is_object() && m_node.contains(key);
}

std::string FieldReader::pointerOf(const char* key) const {
    return m_pointer + "/" + escapePointerToken(key);
}

const json* FieldReader::take(const char* key) {
    m_read.insert(key);
    if (!m_node.is_object()) return nullptr;
    auto it = m_node.find(key);
    return it == m_node.end() ? nullptr : &*it;
}

const json* FieldReader::field(const char* key) { return take(key); }

void FieldReader::problem(const char* key, std::string detail) {
    m_problems.add(pointerOf(key), std::move(detail));
}

std::optional<double> FieldReader::numberValue(const json& value, const std::string& pointer,
                                               Range range) {
    if (!value.is_number()) {
        m_problems.add(pointer, std::string("must be a number, not ") + typeName(value));
        return std::nullopt;
    }
    const double number = value.get<double>();
    // The GL path computes in float: a value that overflows float is not usable.
    if (!std::isfinite(number) || std::fabs(number) > double(FLT_MAX)) {
        m_problems.add(pointer, "must be finite as a 32-bit float");
        return std::nullopt;
    }
    // Nor may it vanish there: a radius of 1e-300 is > 0 as a double and 0
    // (or a subnormal that divides into infinity) as a float.
    if (number != 0.0 && std::fabs(number) < double(FLT_MIN)) {
        m_problems.add(pointer, "must be 0 or at least 1.2e-38 in magnitude, a normal 32-bit float");
        return std::nullopt;
    }
    if (!inRange(number, range)) {
        m_problems.add(pointer, rangeText(range));
        return std::nullopt;
    }
    return number;
}

double FieldReader::number(const char* key, double fallback, Range range) {
    const json* value = take(key);
    if (!value) return fallback;
    return numberValue(*value, pointerOf(key), range).value_or(fallback);
}

int FieldReader::integer(const char* key, int fallback, int min, int max) {
    const json* value = take(key);
    if (!value) return fallback;
    if (!value->is_number()) {
        problem(key, std::string("must be an integer, not ") + typeName(*value));
        return fallback;
    }
    const double number = value->get<double>();
    if (std::floor(number) != number) {
        problem(key, "must be an integer");
        return fallback;
    }
    if (number < min || number > max) {
        problem(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
        return fallback;
    }
    return static_cast<int>(number);
}

bool FieldReader::boolean(const char* key, bool fallback) {
    const json* value = take(key);
    if (!value) return fallback;
    if (!value->is_boolean()) {
        problem(key, std::string("must be true or false, not ") + typeName(*value));
        return fallback;
    }
    return value->get<bool>();
}

glm::dvec3 FieldReader::color(const char* key, glm::dvec3 fallback, Range range) {
    const json* value = take(key);
    if (!value) return fallback;
    const std::string pointer = pointerOf(key);
    if (value->is_number()) {
        auto grey = numberValue(*value, pointer, range);
        return grey ? glm::dvec3(*grey) : fallback;
    }
    if (!value->is_array() || value->size() != 3) {
        m_problems.add(pointer, "must be a number or an array of 3 numbers [r, g, b]");
        return fallback;
    }
    glm::dvec3 rgb = fallback;
    for (int i = 0; i < 3; ++i) {
        auto channel = numberValue((*value)[i], pointer + "/" + std::to_string(i), range);
        if (channel) rgb[i] = *channel;
    }
    return rgb;
}

glm::dvec3 FieldReader::vec3(const char* key, glm::dvec3 fallback) {
    const json* value = take(key);
    if (!value) return fallback;
    const std::string pointer = pointerOf(key);
    if (!value->is_array() || value->size() != 3) {
        m_problems.add(pointer, "must be an array of 3 numbers [x, y, z]");
        return fallback;
    }
    glm::dvec3 xyz = fallback;
    for (int i = 0; i < 3; ++i) {
        auto component = numberValue((*value)[i], pointer + "/" + std::to_string(i), Range::any());
        if (component) xyz[i] = *component;
    }
    return xyz;
}

glm::dvec2 FieldReader::vec2(const char* key, glm::dvec2 fallback, Range range) {
    const json* value = take(key);
    if (!value) return fallback;
    const std::string pointer = pointerOf(key);
    if (value->is_number()) {
        auto both = numberValue(*value, pointer, range);
        return both ? glm::dvec2(*both) : fallback;
    }
    if (!value->is_array() || value->size() != 2) {
        m_problems.add(pointer, "must be a number or an array of 2 numbers");
        return fallback;
    }
    glm::dvec2 ab = fallback;
    for (int i = 0; i < 2; ++i) {
        auto component = numberValue((*value)[i], pointer + "/" + std::to_string(i), range);
        if (component) ab[i] = *component;
    }
    return ab;
}

void FieldReader::notAName(const char* key, std::vector<const char*> names) {
    std::string allowed;
    for (const char* name : names) allowed += std::string(allowed.empty() ? "" : ", ") + '"' + name + '"';
    problem(key, "must be one of " + allowed);
}

void FieldReader::finish() {
    if (!m_node.is_object()) return;
    for (const auto& item : m_node.items()) {
        // The key as a whole: one with a \u0000 in it must not end at its NUL.
        if (!m_read.count(item.key())) m_problems.add(m_pointer + "/" + escapePointerToken(item.key()), "unknown field");
    }
}

}  // namespace phongd
