#include "CompactJson.h"

#include "BudgetedChars.h"
#include "FastArrays.h"
#include "JsonStringScan.h"
#include "WorkBudget.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace phongd {

using nlohmann::json;

float PackedNumbers::asFloat(std::size_t i) const {
    const std::uint32_t cell = cells[i];
    if (asIndices) return static_cast<float>(cell);
    float value;
    std::memcpy(&value, &cell, sizeof value);
    return value;
}

const PackedNumbers* CompactDocument::numbers(const json& value) const {
    if (!value.is_binary() || !value.get_binary().has_subtype()) return nullptr;
    const auto id = static_cast<std::size_t>(value.get_binary().subtype());
    return id < packed.size() ? &packed[id] : nullptr;
}

namespace {

// What the DOM allocates, roughly, per value of each kind (libstdc++, 64-bit).
constexpr std::size_t kValueBytes = 16;
constexpr std::size_t kArrayElementBytes = 2 * kValueBytes;  // vector growth slack included
constexpr std::size_t kContainerBytes = 64;
constexpr std::size_t kMemberBytes = 96;  // map node, key string, value
constexpr std::size_t kStringBytes = 48;

class CompactBuilder {
public:
    CompactBuilder(CompactDocument& document, std::size_t budget, std::vector<PackedNumbers>* prepacked)
        : m_document(document), m_budget(budget), m_prepacked(prepacked) {}

    bool null() { return value(json(nullptr), kValueBytes); }
    bool boolean(bool b) { return value(json(b), kValueBytes); }
    bool number_integer(json::number_integer_t n) {
        return number(json(n), n >= 0 && n <= json::number_integer_t(UINT32_MAX), double(n));
    }
    bool number_unsigned(json::number_unsigned_t n) { return number(json(n), n <= UINT32_MAX, double(n)); }
    bool number_float(json::number_float_t x, const json::string_t& /*text*/) { return number(json(x), false, x); }
    bool string(json::string_t& s) {
        if (m_prepacked) {
            if (const auto index = placeholderIndex(s); index && *index < m_prepacked->size()) return prepacked(*index);
        }
        const std::size_t bytes = kStringBytes + s.size();
        return value(json(std::move(s)), bytes);
    }
    bool binary(json::binary_t& b) { return value(json::binary(std::move(b)), kContainerBytes + b.size()); }

    bool start_object(std::size_t /*elements*/) {
        if (!value(json::object(), kContainerBytes)) return false;
        m_stack.push_back(Frame{m_current, false, {}, 0, std::nullopt});
        return true;
    }
    bool key(json::string_t& k) {
        if (!charge(kMemberBytes + k.size())) return false;
        Frame& frame = m_stack.back();
        frame.key = k;
        // RFC 8259 leaves a repeated name's meaning to the reader; nlohmann
        // keeps the last. A scene that says two things of one field is refused
        // rather than read as one of them.
        if (frame.node->contains(k)) {
            if (!m_problem) m_problem = FieldProblem{pointer(), "is given twice in the same object"};
            return false;
        }
        return true;
    }
    bool end_object() {
        m_stack.pop_back();
        return true;
    }
    bool start_array(std::size_t /*elements*/) {
        if (!value(json::array(), kContainerBytes)) return false;
        m_stack.push_back(Frame{m_current, true, {}, 0, std::nullopt});
        return true;
    }
    bool end_array() {
        Frame& frame = m_stack.back();
        if (frame.packed) {
            const auto id = m_document.packed.size();
            m_document.packed.push_back(std::move(*frame.packed));
            *frame.node = json::binary({}, static_cast<std::uint64_t>(id));
        }
        m_stack.pop_back();
        return true;
    }

    bool parse_error(std::size_t position, const std::string& /*lastToken*/, const nlohmann::detail::exception& error) {
        // nlohmann's messages read "[json.exception.parse_error.101] parse error at
        // line 1, column 5: syntax error while parsing value - ..." or
        // "[json.exception.out_of_range.406] number overflow parsing '1e400'"; the
        // position is reported in fields of its own, so keep only the words.
        const std::string what = error.what();
        std::size_t cut = what.find("parse error");
        cut = cut == std::string::npos ? what.find("] ") : what.find(": ", cut);
        m_error = CompactParseError{position, cut == std::string::npos ? "malformed JSON" : what.substr(cut + 2)};
        return false;
    }

    const std::optional<CompactParseError>& error() const { return m_error; }
    const std::optional<FieldProblem>& problem() const { return m_problem; }

private:
    struct Frame {
        json* node;
        bool isArray;
        std::string key;        // objects: the member being read
        std::size_t count = 0;  // arrays: elements so far
        std::optional<PackedNumbers> packed;
    };

    bool charge(std::size_t bytes) {
        m_used += bytes;
        if (m_used <= m_budget) return true;
        if (!m_problem) {
            m_problem = FieldProblem{pointer(), "the document is larger in memory than any scene: stopped reading here, "
                                                "past " + std::to_string(m_budget >> 20) + " MiB"};
        }
        return false;
    }

    // Where the reader is. An array's count includes the element being read
    // once that element has begun (an outer array); the innermost array's
    // element being added is not counted yet.
    std::string pointer() const {
        std::string text;
        for (std::size_t i = 0; i < m_stack.size(); ++i) {
            const Frame& frame = m_stack[i];
            const bool innermost = i + 1 == m_stack.size();
            const std::size_t index = innermost || frame.count == 0 ? frame.count : frame.count - 1;
            text += "/" + (frame.isArray ? std::to_string(index) : escapePointerToken(frame.key));
        }
        return text;
    }

    // An array read ahead (FastArrays.h), charged as the packed reader would
    // have: the array, its first kInlineElements as values, then a cell each.
    bool prepacked(std::size_t index) {
        PackedNumbers& packed = (*m_prepacked)[index];
        const auto id = m_document.packed.size();
        if (!value(json::binary({}, static_cast<std::uint64_t>(id)), kContainerBytes)) return false;
        if (!charge(kInlineElements * kArrayElementBytes + packed.size() * sizeof(std::uint32_t))) return false;
        m_document.packed.push_back(std::move(packed));
        return true;
    }

    bool number(json n, bool isIndex, double asDouble) {
        checkWorkBudget();
        if (!m_stack.empty() && m_stack.back().isArray) {
            Frame& frame = m_stack.back();
            if (frame.packed) {
                if (!pack(*frame.packed, isIndex, asDouble)) return false;
                ++frame.count;
                return true;
            }
            if (frame.count == kInlineElements && allNumbers(*frame.node)) {
                // Long and numbers only so far: from here on, packed.
                frame.packed.emplace();
                for (const json& element : *frame.node) {
                    const bool index = element.is_number_unsigned() ||
                                       (element.is_number_integer() && element.get<json::number_integer_t>() >= 0);
                    if (!pack(*frame.packed, index && element.get<double>() <= double(UINT32_MAX), element.get<double>())) {
                        return false;
                    }
                }
                *frame.node = json::array();
                if (!pack(*frame.packed, isIndex, asDouble)) return false;
                ++frame.count;
                return true;
            }
        }
        return value(std::move(n), kValueBytes);
    }

    static bool allNumbers(const json& array) {
        for (const json& element : array) {
            if (!element.is_number()) return false;
        }
        return true;
    }

    bool pack(PackedNumbers& packed, bool isIndex, double asDouble) {
        if (!charge(sizeof(std::uint32_t))) return false;
        appendPacked(packed, isIndex, asDouble);
        return true;
    }

    // A value in an array, as a member, or as the root.
    bool value(json v, std::size_t bytes) {
        checkWorkBudget();
        if (!m_stack.empty() && m_stack.back().isArray) {
            Frame& frame = m_stack.back();
            if (frame.packed) {
                // A packed array turns out mixed: back to plain values (as
                // floats: a mixed array is no valid number array anyway).
                json plain = json::array();
                for (std::size_t i = 0; i < frame.packed->size(); ++i) plain.push_back(frame.packed->asFloat(i));
                if (!charge(frame.packed->size() * kArrayElementBytes)) return false;
                *frame.node = std::move(plain);
                frame.packed.reset();
            }
            if (!charge(bytes + kArrayElementBytes - kValueBytes)) return false;
            ++frame.count;
            frame.node->push_back(std::move(v));
            m_current = &frame.node->back();
            return true;
        }
        if (!charge(bytes)) return false;
        if (m_stack.empty()) {
            m_document.root = std::move(v);
            m_current = &m_document.root;
        } else {
            json& slot = (*m_stack.back().node)[m_stack.back().key];
            slot = std::move(v);
            m_current = &slot;
        }
        return true;
    }

    CompactDocument& m_document;
    std::size_t m_budget;
    std::size_t m_used = 0;
    std::vector<PackedNumbers>* m_prepacked;  // nullptr: no array was read ahead
    std::vector<Frame> m_stack;
    json* m_current = nullptr;
    std::optional<CompactParseError> m_error;
    std::optional<FieldProblem> m_problem;
};

}  // namespace

namespace {

// 16 bytes of text that hold no quote, backslash or bracket: nothing in them
// changes the depth scan's state, in a string or out of one. Most of a mesh's
// text (its numbers) is such blocks, so the scan steps over them 16 at a time.
bool plainBlock(const char* bytes) {
    using Block = unsigned char __attribute__((vector_size(16)));
    Block b;
    std::memcpy(&b, bytes, sizeof b);
    const auto hits = (b == '"') | (b == '\\') | (b == '[') | (b == ']') | (b == '{') | (b == '}');
    std::uint64_t halves[2];
    std::memcpy(halves, &hits, sizeof halves);
    return (halves[0] | halves[1]) == 0;
}

// The byte of the first '[' or '{' that nests deeper than maxDepth, else
// npos. In a prepacked text (FastArrays.h) a string that starts with \u0000
// is an array's placeholder: one level deeper than where it stands.
std::size_t firstTooDeep(std::string_view text, int maxDepth, bool placeholders) {
    int depth = 0;
    SteppedBytes stepped;  // the request's work: every byte of the text
    for (std::size_t i = 0; i < text.size(); ++i) {
        while (i + 16 <= text.size() && plainBlock(text.data() + i)) i += 16;
        if (i >= text.size()) break;
        const char c = text[i];
        stepped.step(1);
        if (c == '"') {
            if (placeholders && depth + 1 > maxDepth && text.compare(i + 1, 6, "\\u0000") == 0) return i;
            i = jsonStringEnd(text, i + 1, stepped);  // at its closing quote
        } else if (c == '[' || c == '{') {
            if (++depth > maxDepth) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::string_view::npos;
}

}  // namespace

CompactParse parseCompactJson(std::string_view text, bool readArraysAhead, int maxDepth) {
    CompactParse result;
    auto tooDeep = [&](std::size_t at) {
        result.error = CompactParseError{at + 1, "nesting deeper than " + std::to_string(maxDepth) + " levels"};
        return result;
    };
    // nlohmann's lexer takes a NUL byte for the end of the input, so that
    // '{"objects":[]}\0junk' would read as the scene before it. JSON has no
    // raw NUL anywhere (in a string it is written \u0000). (Nesting is said
    // first, as for any other document.)
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
        if (maxDepth > 0) {
            if (const std::size_t at = firstTooDeep(text, maxDepth, false); at != std::string_view::npos) return tooDeep(at);
        }
        result.error = CompactParseError{nul + 1, "a NUL byte is not JSON (write \\u0000 inside a string)"};
        return result;
    }
    CompactDocument document;
    // The long number arrays read ahead; nlohmann reads the rest, each array a short placeholder.
    std::optional<PrepackedText> prepacked = readArraysAhead ? prepackNumberArrays(text) : std::nullopt;
    const std::string_view input = prepacked ? std::string_view(prepacked->text) : text;
    // Nesting is checked before nlohmann reads a byte, so that a hostile
    // document of a million '[' costs one linear scan. Where the long arrays
    // were read ahead, in the short text they left (each placeholder a
    // level), and only where that is too deep in the whole text again, for
    // the place: the arrays' bytes are scanned once, by the read-ahead.
    if (maxDepth > 0) {
        std::size_t at = firstTooDeep(input, maxDepth, prepacked.has_value());
        if (at != std::string_view::npos && prepacked) at = firstTooDeep(text, maxDepth, false);
        if (at != std::string_view::npos) return tooDeep(at);
    }
    CompactBuilder builder(document, kBudgetFactor * text.size() + kBudgetSlack, prepacked ? &prepacked->arrays : nullptr);
    const bool ok = json::sax_parse(budgetedBegin(input), budgetedEnd(input), &builder);
    if (prepacked && (!ok || builder.error() || builder.problem())) {
        // A document refused is read again the plain way, so that its error
        // says what it said before: nlohmann's "last read" quotes the text,
        // placeholders and all, and the memory budget stops at another place.
        return parseCompactJson(text, false);
    }
    if (builder.error()) {
        result.error = builder.error();
    } else if (builder.problem()) {
        result.problem = builder.problem();
    } else if (!ok) {
        result.error = CompactParseError{text.size(), "malformed JSON"};
    } else {
        result.document = std::move(document);
    }
    return result;
}

}  // namespace phongd
