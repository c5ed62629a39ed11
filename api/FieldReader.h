#pragma once
// Reads the fields of one JSON object into plain values, with docs/design.md §3's
// defaults, reporting each problem with the JSON Pointer of its field. A field
// that no reader asked for is reported as unknown by finish(): usually a typo.
#include "NameTable.h"
#include "Problems.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace phongd {

struct Range {
    double min;
    double max;
    bool minExclusive = false;
    bool maxExclusive = false;

    static Range any();
    static Range atLeast(double min);
    static Range above(double min);
    static Range unit();  // [0, 1]
};

class FieldReader {
public:
    // node must outlive the reader; pointer is node's own JSON Pointer ("" for the root).
    FieldReader(const nlohmann::json& node, std::string pointer, Problems& problems);

    bool has(const char* key) const;
    std::string pointerOf(const char* key) const;
    const std::string& pointer() const { return m_pointer; }
    Problems& problems() { return m_problems; }

    double number(const char* key, double fallback, Range range);
    int integer(const char* key, int fallback, int min, int max);
    bool boolean(const char* key, bool fallback);
    // A number (grey) or [r, g, b], each channel in range.
    glm::dvec3 color(const char* key, glm::dvec3 fallback, Range range);
    glm::dvec3 vec3(const char* key, glm::dvec3 fallback);
    // A number (both) or [a, b].
    glm::dvec2 vec2(const char* key, glm::dvec2 fallback, Range range);
    // One of the table's names (NameTable.h): its value; nullopt when absent,
    // and when wrong, reported with every name the table allows.
    template <typename Value>
    std::optional<Value> choice(const char* key, NameTable<Value> names);
    template <typename Value>
    Value choice(const char* key, NameTable<Value> names, Value fallback) {
        return choice(key, names).value_or(fallback);
    }
    // The raw node of key, marked as read; nullptr when absent.
    const nlohmann::json* field(const char* key);

    // Reports every key that no call above asked for.
    void finish();

private:
    const nlohmann::json* take(const char* key);
    void problem(const char* key, std::string detail);
    void notAName(const char* key, std::vector<const char*> names);
    std::optional<double> numberValue(const nlohmann::json& value, const std::string& pointer,
                                      Range range);

    const nlohmann::json& m_node;
    std::string m_pointer;
    Problems& m_problems;
    std::set<std::string> m_read;
};

template <typename Value>
std::optional<Value> FieldReader::choice(const char* key, NameTable<Value> names) {
    const nlohmann::json* value = take(key);
    if (!value) return std::nullopt;
    if (value->is_string()) {
        // The whole string: one with a \u0000 in it must not match at its NUL.
        if (const NamedValue<Value>* row = names.find(value->get_ref<const std::string&>())) return row->value;
    }
    std::vector<const char*> allowed;
    for (const NamedValue<Value>& row : names) allowed.push_back(row.name);
    notAName(key, std::move(allowed));
    return std::nullopt;
}

// Formats a number as a validation message shows it ("0.5", "4096").
std::string formatNumber(double value);

}  // namespace phongd
