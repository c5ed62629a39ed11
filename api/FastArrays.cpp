#include "FastArrays.h"

#include "CellDigest.h"
#include "HelperThreads.h"
#include "JsonNumber.h"
#include "JsonStringScan.h"
#include "WorkBudget.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <system_error>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// The first element that is no index: every cell so far becomes a float. Once an
// array, so kept out of the per-number path.
__attribute__((noinline)) void cellsBecomeFloats(std::uint32_t* cells, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) cells[k] = cellOf(static_cast<float>(cells[k]));
}

// Each number is a unit of the request's work, as each number the plain
// reader reads is; they are counted this many at a time, ahead of reading
// them, a call per number costing more than a short number's read.
constexpr std::uint64_t kNumbersPerBudgetCheck = 64;

// Where the elements of an array of numbers end: its separators (',' and
// ']'), found 64 bytes at a time as a mask and taken from it in order, one
// per element, each a bit cleared. Each number's read then starts after the
// last separator and must end at the next one: the reads of successive
// numbers need not wait for each other (the processor runs several at once),
// and a number's read needs not find its own end.
class SeparatorBits {
public:
    // The separators at or after `from`.
    SeparatorBits(std::string_view text, std::size_t from) : m_text(text), m_block(from & ~std::size_t(63)) {
        m_mask = maskAt(m_block) & (~std::uint64_t(0) << (from - m_block));
    }

    // The next separator, or the text's size where none is left.
    std::size_t next() {
        while (m_mask == 0) {
            m_block += 64;
            if (m_block >= m_text.size()) return m_text.size();
            m_mask = maskAt(m_block);
        }
        const std::size_t at = m_block + std::size_t(__builtin_ctzll(m_mask));
        m_mask &= m_mask - 1;
        return at;
    }

private:
    // Bit k: text[block + k] is a separator.
    std::uint64_t maskAt(std::size_t block) const {
        const char* bytes = m_text.data() + block;
#if defined(__SSE2__)
        if (block + 64 <= m_text.size()) {
            std::uint64_t mask = 0;
            for (int part = 0; part < 4; ++part) {
                const __m128i chunk = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bytes + 16 * part));
                const __m128i hits = _mm_or_si128(_mm_cmpeq_epi8(chunk, _mm_set1_epi8(',')),
                                                  _mm_cmpeq_epi8(chunk, _mm_set1_epi8(']')));
                mask |= std::uint64_t(std::uint32_t(_mm_movemask_epi8(hits)) & 0xffffu) << (16 * part);
            }
            return mask;
        }
#endif
        std::uint64_t mask = 0;
        const std::size_t end = std::min(block + 64, m_text.size());
        for (std::size_t k = block; k < end; ++k) {
            if (m_text[k] == ',' || m_text[k] == ']') mask |= std::uint64_t(1) << (k - block);
        }
        return mask;
    }

    std::string_view m_text;
    std::size_t m_block;
    std::uint64_t m_mask;  // the separators of text[m_block, m_block + 64) not taken yet
};

// A piece of an array: text[begin, stop), stop being the ',' where the next
// piece starts, or the array's ']'; its elements go to the array's cells
// from `first` on, `count` of them (its commas and one: an array that may be
// all numbers holds no string, so each of its commas is a separator).
struct Piece {
    std::size_t candidate;
    std::size_t begin;
    std::size_t stop;
    std::size_t first = 0;
    std::size_t count = 0;
    // Read: whether every element was a number, whether each was an index,
    // and the first few that were not (counted from the piece's start).
    bool read = false;
    bool asIndices = true;
    std::vector<std::size_t> nonIndices{};
    std::size_t nonIndexCount = 0;
    // Its cells' digest, taken as it was read where its array is long enough
    // to be packed: a piece is one of the digest's blocks (CellDigest.h).
    Sha256Bytes digest{};
};

// The piece's numbers into out[0, piece.count): true where every element is
// a number, each followed by at most white space before its separator. Its
// separators are exactly piece.count (its commas, counted when it was cut,
// and its stop), so the count-th is its stop. A short number that fills its
// element (no white space: what a compact writer sends) is read by
// readShortNumberFilling; any other element by readJsonNumber, between white
// space.
template <bool kShortNumbersFit>
bool readPieceNumbers(std::string_view text, Piece& piece, std::uint32_t* out) {
    SeparatorBits separators(text, piece.begin);
    std::size_t start = piece.begin;  // the element's first byte
    std::uint64_t counted = 0;        // numbers counted in the budget and not read yet
    // Counted and kept in locals, in registers: a store to the piece's
    // members for each number made each number wait on the last one's.
    std::size_t nonIndexCount = 0;
    bool asIndices = true;
    for (std::size_t count = 0; count < piece.count; ++count) {
        if (counted == 0) {
            checkWorkBudget(kNumbersPerBudgetCheck);
            counted = kNumbersPerBudgetCheck;
        }
        --counted;
        const std::size_t separator = separators.next();
        bool isIndex;
        std::uint32_t indexCell = 0;
        double value;
        jsonNumber::ShortNumber shortNumber;
        if (kShortNumbersFit &&
            jsonNumber::readShortNumberFilling(text.data() + start, text.data() + separator, shortNumber)) {
            isIndex = shortNumber.isIndex;
            indexCell = static_cast<std::uint32_t>(shortNumber.integer);
            value = shortNumber.value;  // below 10^8: a float's range
        } else {
            std::size_t i = start;
            while (i < separator && isSpace(text[i])) ++i;
            const JsonNumber number = readJsonNumber(text, i);
            if (number.end == 0) return false;
            // White space, else something that makes the array no numbers-only one.
            std::size_t after = number.end;
            while (after < separator && isSpace(text[after])) ++after;
            if (after != separator) return false;
            isIndex = number.isIndex;
            indexCell = isIndex ? static_cast<std::uint32_t>(number.value) : 0;
            value = floatBits(number.value);
        }
        if (!isIndex) {
            if (asIndices) {
                cellsBecomeFloats(out, count);
                asIndices = false;
            }
            if (nonIndexCount < 64) piece.nonIndices.push_back(count);
            ++nonIndexCount;
        }
        out[count] = asIndices ? indexCell : cellOf(static_cast<float>(value));
        start = separator + 1;
    }
    piece.asIndices = asIndices;
    piece.nonIndexCount = nonIndexCount;
    return start == piece.stop + 1;  // the last separator was its stop
}

bool readPiece(std::string_view text, Piece& piece, std::uint32_t* out) {
    // Where the text goes on kFillingNumberBytes past the stop (all but the
    // document's last few bytes), each element's first byte has them.
    if (piece.stop + jsonNumber::kFillingNumberBytes <= text.size()) return readPieceNumbers<true>(text, piece, out);
    return readPieceNumbers<false>(text, piece, out);
}

}  // namespace

// One number at a time (CompactJson's reader); readPiece does the same with
// its cells in a buffer of its own.
void appendPacked(PackedNumbers& packed, bool isIndex, double asDouble) {
    if (packed.asIndices && !isIndex) {
        cellsBecomeFloats(packed.cells.data(), packed.cells.size());
        packed.asIndices = false;
    }
    if (!isIndex) {
        if (packed.nonIndexCount < 64) packed.nonIndices.push_back(packed.cells.size());  // nonIndices.size() < 64
        ++packed.nonIndexCount;
    }
    packed.cells.push_back(packed.asIndices ? static_cast<std::uint32_t>(asDouble) : cellOf(floatBits(asDouble)));
}

std::optional<std::size_t> placeholderIndex(const std::string& text) {
    if (text.size() < 2 || text[0] != '\0') return std::nullopt;
    std::size_t index = 0;
    const auto [end, error] = std::from_chars(text.data() + 1, text.data() + text.size(), index);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return index;
}

namespace {

// Where text[begin, end) is an array that may be all numbers: '[', then
// neither string nor array nor object before its ']'.
struct Candidate {
    std::size_t begin;
    std::size_t end;
};

// The first '[', ']', '{' or '"' at or after `at`, or the text's size.
std::size_t firstStructural(std::string_view text, std::size_t at) {
    const std::size_t n = text.size();
#if defined(__SSE2__)
    for (; at + 16 <= n; at += 16) {
        const __m128i chunk = _mm_loadu_si128(reinterpret_cast<const __m128i*>(text.data() + at));
        const __m128i hits = _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(chunk, _mm_set1_epi8('[')),
                                                       _mm_cmpeq_epi8(chunk, _mm_set1_epi8(']'))),
                                          _mm_or_si128(_mm_cmpeq_epi8(chunk, _mm_set1_epi8('{')),
                                                       _mm_cmpeq_epi8(chunk, _mm_set1_epi8('"'))));
        const int mask = _mm_movemask_epi8(hits);
        if (mask) return at + std::size_t(__builtin_ctz(unsigned(mask)));
    }
#endif
    for (; at < n; ++at) {
        const char c = text[at];
        if (c == '[' || c == ']' || c == '{' || c == '"') return at;
    }
    return n;
}

// One candidate read: its end (0 where it is no array of numbers) and cells.
struct ReadCandidate {
    std::size_t end = 0;
    PackedNumbers packed;
};

// How many of a 16-bit mask's bits are set, by table: the baseline x86-64
// set has no popcount instruction.
int bitsSet(unsigned mask) {
    static constexpr auto kBits = [] {
        std::array<std::uint8_t, 256> bits{};
        for (unsigned i = 1; i < 256; ++i) bits[i] = std::uint8_t(bits[i / 2] + (i & 1));
        return bits;
    }();
    return kBits[mask & 0xff] + kBits[(mask >> 8) & 0xff];
}

// The candidate's pieces: a block of the digest's (kDigestBlockCells
// elements, CellDigest.h) each, the last the rest, so that each piece is
// hashed by the thread that read it, and whoever read it the array's digest
// is the same: cut at every kDigestBlockCells-th comma (an array that may be
// all numbers holds no string, so each comma is a separator), found 16 bytes
// at a time; each piece's count is its commas and one, so that each array's
// cells are made once, at their length.
void cutIntoPieces(std::string_view text, std::size_t k, const Candidate& candidate, std::vector<Piece>& pieces) {
    const std::size_t close = candidate.end - 1;  // its ']'
    std::size_t begin = candidate.begin + 1, at = begin, commas = 0;
    auto cut = [&](std::size_t comma) {
        pieces.push_back({k, begin, comma, 0, kDigestBlockCells});
        begin = at = comma + 1;
        commas = 0;
    };
#if defined(__SSE2__)
    while (at + 16 <= close) {
        const __m128i chunk = _mm_loadu_si128(reinterpret_cast<const __m128i*>(text.data() + at));
        unsigned mask = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(chunk, _mm_set1_epi8(','))));
        const std::size_t here = std::size_t(bitsSet(mask));
        if (commas + here < kDigestBlockCells) {
            commas += here;
            at += 16;
            continue;
        }
        // The block's last comma is in this chunk: the (kDigestBlockCells − commas)-th of its commas.
        for (std::size_t skip = kDigestBlockCells - commas; skip > 1; --skip) mask &= mask - 1;
        cut(at + std::size_t(__builtin_ctz(mask)));
    }
#endif
    while (at < close) {
        if (text[at] == ',' && ++commas == kDigestBlockCells) cut(at);  // on from the comma's next byte
        else ++at;
    }
    pieces.push_back({k, begin, close, 0, commas + 1});
}

// Every candidate read, on this thread and, where they are large together
// (an inline mesh's positions, normals and indices), on helpers too, piece
// by piece (HelperThreads.h): first each piece's commas counted, so that
// each array's cells are made once, at their length, and each piece is read
// straight into its part of them; the same cells whoever read which piece.
std::vector<ReadCandidate> readCandidates(std::string_view text, const std::vector<Candidate>& candidates) {
    std::vector<Piece> pieces;
    std::size_t bytes = 0;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        cutIntoPieces(text, k, candidates[k], pieces);
        bytes += candidates[k].end - candidates[k].begin;
    }
    std::vector<ReadCandidate> read(candidates.size());
    std::vector<std::size_t> lengths(candidates.size(), 0);
    for (Piece& piece : pieces) {
        piece.first = lengths[piece.candidate];
        lengths[piece.candidate] += piece.count;
    }
    // Once, at their length: grown piece by piece, they were copied as they grew.
    for (std::size_t k = 0; k < candidates.size(); ++k) read[k].packed.cells.resize(lengths[k]);
    // Only an array that will be packed is hashed (a short one stays in the document).
    auto packable = [&](const Piece& piece) { return read[piece.candidate].packed.cells.size() > kInlineElements; };
    shareWorkOnIdleCores(pieces.size(), helpersFor(bytes, pieces.size()), [&](std::size_t p) {
        Piece& piece = pieces[p];
        std::uint32_t* cells = read[piece.candidate].packed.cells.data() + piece.first;
        piece.read = readPiece(text, piece, cells);
        if (piece.read && packable(piece)) piece.digest = sha256Of(cells, piece.count * sizeof(cells[0]));
    });
    // Each array as one read would have made it: floats throughout where any
    // piece holds a number that is no index, its first non-indices counted
    // from its start; or left to nlohmann where any piece is no numbers-only one.
    for (std::size_t k = 0; k < candidates.size(); ++k) read[k].end = candidates[k].end;
    for (const Piece& piece : pieces) {
        ReadCandidate& array = read[piece.candidate];
        if (!piece.read) array.end = 0;
        array.packed.asIndices = array.packed.asIndices && piece.asIndices;
    }
    std::vector<std::vector<Sha256Bytes>> blockDigests(candidates.size());
    for (Piece& piece : pieces) {
        PackedNumbers& packed = read[piece.candidate].packed;
        if (read[piece.candidate].end == 0) continue;
        if (piece.asIndices && !packed.asIndices) {
            std::uint32_t* cells = packed.cells.data() + piece.first;
            cellsBecomeFloats(cells, piece.count);
            if (packable(piece)) piece.digest = sha256Of(cells, piece.count * sizeof(cells[0]));  // its cells changed
        }
        for (std::size_t at : piece.nonIndices) {
            if (packed.nonIndices.size() < 64) packed.nonIndices.push_back(piece.first + at);
        }
        packed.nonIndexCount += piece.nonIndexCount;
        blockDigests[piece.candidate].push_back(piece.digest);
    }
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        ReadCandidate& array = read[k];
        if (array.end == 0) {
            array.packed = PackedNumbers();
        } else if (array.packed.size() > kInlineElements) {
            array.packed.digest = cellsDigestOfBlocks(blockDigests[k]);
        }
    }
    return read;
}

}  // namespace

std::optional<PrepackedText> prepackNumberArrays(std::string_view text) {
    // First where the arrays that may be all numbers are, then their reads
    // (readCandidates, on more than one thread where they are large), then
    // the text with those that are replaced by their placeholders.
    std::vector<Candidate> candidates;
    const std::size_t n = text.size();
    char previous = 0;       // the last character outside strings and white space
    SteppedBytes stepped;    // the request's work: every byte of the body
    for (std::size_t i = 0; i < n;) {
        const char c = text[i];
        if (c == '"') {
            const std::size_t end = jsonStringEnd(text, i + 1, stepped);
            // A NUL spelled in a string of the document's own: then a string
            // could pass for a placeholder. Outside strings \u0000 is no JSON
            // at all, and nlohmann refuses it.
            if (text.substr(i + 1, end - (i + 1)).find("\\u0000") != std::string_view::npos) return std::nullopt;
            i = end + 1;
            previous = '"';
            continue;
        }
        stepped.step(1);
        if (c == '[' && previous == ':') {
            // No string, array or object before its ']': its bytes hold no
            // other candidate and no string, and are stepped over at once.
            const std::size_t close = firstStructural(text, i + 1);
            if (close < n && text[close] == ']') {
                candidates.push_back({i, close + 1});
                stepped.step(close - i);
                i = close + 1;
                previous = ']';
                continue;
            }
        }
        if (!isSpace(c)) previous = c;
        ++i;
    }
    std::vector<ReadCandidate> read = readCandidates(text, candidates);
    PrepackedText result;
    std::size_t copied = 0;  // text[0, copied) is in result.text
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        if (read[k].end == 0 || read[k].packed.size() <= kInlineElements) continue;
        result.text.append(text.substr(copied, candidates[k].begin - copied));
        result.text.append("\"\\u0000" + std::to_string(result.arrays.size()) + "\"");
        copied = read[k].end;
        result.arrays.push_back(std::move(read[k].packed));
    }
    if (result.arrays.empty()) return std::nullopt;
    result.text.append(text.substr(copied));
    return result;
}

}  // namespace phongd
