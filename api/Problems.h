#pragma once
// What was wrong with a scene, each problem tied to the JSON Pointer of its field.
#include <cstddef>
#include <string>
#include <vector>

namespace phongd {

struct FieldProblem {
    std::string pointer;  // RFC 6901, e.g. "/objects/2/radius"
    std::string detail;   // plain words, e.g. "must be > 0"
};

// Collects problems up to a cap, so a hostile scene cannot make a huge answer.
class Problems {
public:
    explicit Problems(std::size_t cap) : m_cap(cap) {}

    void add(std::string pointer, std::string detail);
    bool empty() const { return m_list.empty(); }
    bool truncated() const { return m_truncated; }
    const std::vector<FieldProblem>& list() const { return m_list; }

private:
    std::size_t m_cap;
    bool m_truncated = false;
    std::vector<FieldProblem> m_list;
};

// Escapes one reference token of a JSON Pointer ("~" → "~0", "/" → "~1").
std::string escapePointerToken(const std::string& token);

}  // namespace phongd
