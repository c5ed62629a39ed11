#pragma once
// The passes over a scene's text before nlohmann reads it (its nesting depth,
// its long number arrays read ahead) step over every byte of the body, a mesh
// file's string of up to the body limit among them. They count those bytes as
// units of work, as BudgetedChars does for the lexer (256 bytes a unit), so the
// request's deadline holds in them too; and they find a string's end with
// memchr instead of a loop over its bytes.
#include "BudgetedChars.h"
#include "WorkBudget.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string_view>

namespace phongd {

// Bytes stepped over, one unit of the current thread's budget every 256.
class SteppedBytes {
public:
    void step(std::size_t bytes) {
        m_pending += bytes;
        while (m_pending >= BudgetedChars::kBytesPerUnit) {
            m_pending -= BudgetedChars::kBytesPerUnit;
            checkWorkBudget();  // may throw WorkBudgetSpent
        }
    }

private:
    std::size_t m_pending = 0;
};

// The index of the quote that ends the JSON string whose first character
// inside is text[start], or text.size() where it does not end. A quote ends
// it where the backslashes just before it are even in number (none, or
// escaped backslashes); the bytes looked at are stepped over.
inline std::size_t jsonStringEnd(std::string_view text, std::size_t start, SteppedBytes& stepped) {
    constexpr std::size_t kChunk = 64 * 1024;
    std::size_t at = start;
    while (at < text.size()) {
        const std::size_t length = std::min(kChunk, text.size() - at);
        const void* found = std::memchr(text.data() + at, '"', length);
        if (!found) {
            stepped.step(length);
            at += length;
            continue;
        }
        const std::size_t quote = static_cast<std::size_t>(static_cast<const char*>(found) - text.data());
        stepped.step(quote + 1 - at);
        std::size_t backslashes = 0;
        while (quote - backslashes > start && text[quote - backslashes - 1] == '\\') ++backslashes;
        if (backslashes % 2 == 0) return quote;
        at = quote + 1;
    }
    return text.size();
}

}  // namespace phongd
