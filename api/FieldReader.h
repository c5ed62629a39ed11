#pragma once
// Reads the fields of one JSON object into plain values, with docs/design.md §3's
// defaults, reporting each problem with the JSON Pointer of its field. A field
// that no reader asked for is reported as unknown by finish(): usually a typo.
#include "Problems.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <utility>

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
    // One of names; returns its index, or fallbackIndex when absent or wrong.
    int choice(const char* key, std::initializer_list<const char*> names, int fallbackIndex);
    // The raw node of key, marked as read; nullptr when absent.
    const nlohmann::json* field(const char* key);

    // Reports every key that no call above asked for.
    void finish();

private:
    const nlohmann::json* take(const char* key);
    void problem(const char* key, std::string detail);
    std::optional<double> numberValue(const nlohmann::json& value, const std::string& pointer,
                                      Range range);

    const nlohmann::json& m_node;
    std::string m_pointer;
    Problems& m_problems;
    std::set<std::string> m_read;
};

// Formats a number as a validation message shows it ("0.5", "4096").
std::string formatNumber(double value);

}  // namespace phongd
