#pragma once
// Text read under the current thread's work budget (WorkBudget.h), for a
// third-party reader that takes iterators and runs no loop of ours while it
// reads: nlohmann's lexer spends the whole of one long JSON string (a mesh
// file is one: up to the body limit) inside itself, with no SAX event, so no
// check of ours, until the string ends. This iterator counts every
// kBytesPerUnit bytes it steps over as one unit of work, so the budget is
// looked at inside such a stretch too, as often as anywhere else.
#include "WorkBudget.h"

#include <cstddef>
#include <iterator>
#include <string_view>

namespace phongd {

class BudgetedChars {
public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    // As the OBJ passes count text: 256 bytes a unit.
    static constexpr unsigned kBytesPerUnit = 256;

    BudgetedChars() = default;
    explicit BudgetedChars(const char* at) : m_at(at) {}

    reference operator*() const { return *m_at; }
    BudgetedChars& operator++() {
        ++m_at;
        if (--m_untilUnit == 0) {
            m_untilUnit = kBytesPerUnit;
            checkWorkBudget();  // may throw WorkBudgetSpent, out through the reader
        }
        return *this;
    }
    BudgetedChars operator++(int) {
        BudgetedChars before = *this;
        ++*this;
        return before;
    }
    friend bool operator==(const BudgetedChars& a, const BudgetedChars& b) { return a.m_at == b.m_at; }
    friend bool operator!=(const BudgetedChars& a, const BudgetedChars& b) { return a.m_at != b.m_at; }

private:
    const char* m_at = nullptr;
    unsigned m_untilUnit = kBytesPerUnit;
};

inline BudgetedChars budgetedBegin(std::string_view text) { return BudgetedChars(text.data()); }
inline BudgetedChars budgetedEnd(std::string_view text) { return BudgetedChars(text.data() + text.size()); }

}  // namespace phongd
