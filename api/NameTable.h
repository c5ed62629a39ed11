#pragma once
// A value's name in the scene JSON, kept beside the value itself: one row
// {value, "name"} per choice, so the parser, toString and the served schema
// read one table, and no list of names depends on the order of an enum.
#include <cstddef>
#include <string>

namespace phongd {

template <typename Value>
struct NamedValue {
    Value value;
    const char* name;
};

// A view of a run of rows of a table (C++17 has no std::span).
template <typename Value>
class NameTable {
public:
    template <std::size_t N>
    constexpr NameTable(const NamedValue<Value> (&rows)[N]) : m_rows(rows), m_size(N) {}
    constexpr NameTable(const NamedValue<Value>* rows, std::size_t size) : m_rows(rows), m_size(size) {}

    constexpr const NamedValue<Value>* begin() const { return m_rows; }
    constexpr const NamedValue<Value>* end() const { return m_rows + m_size; }
    constexpr std::size_t size() const { return m_size; }
    constexpr const NamedValue<Value>& operator[](std::size_t i) const { return m_rows[i]; }
    // Rows [first, first + count): a field that takes some of the values only.
    constexpr NameTable slice(std::size_t first, std::size_t count) const { return {m_rows + first, count}; }

    // The row's name; nullptr for a value the table doesn't name.
    constexpr const char* nameOf(Value value) const {
        for (const NamedValue<Value>& row : *this) {
            if (row.value == value) return row.name;
        }
        return nullptr;
    }
    const NamedValue<Value>* find(const std::string& name) const {
        for (const NamedValue<Value>& row : *this) {
            if (name == row.name) return &row;
        }
        return nullptr;
    }

private:
    const NamedValue<Value>* m_rows;
    std::size_t m_size;
};

namespace detail {
constexpr bool sameName(const char* a, const char* b) {
    while (*a && *a == *b) ++a, ++b;
    return *a == *b;
}
}  // namespace detail

// No value and no name twice: what static_asserts beside each table check.
template <typename Value>
constexpr bool isOneToOne(NameTable<Value> table) {
    for (std::size_t i = 0; i < table.size(); ++i) {
        for (std::size_t j = i + 1; j < table.size(); ++j) {
            if (table[i].value == table[j].value || detail::sameName(table[i].name, table[j].name)) return false;
        }
    }
    return true;
}

}  // namespace phongd
