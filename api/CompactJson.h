#pragma once
// A JSON document read into memory at a bounded multiple of its size.
//
// nlohmann's DOM costs 16 bytes a value and more for every container: a
// 16 MiB body of "{}," takes some 36 times its size, "0," some 16 times. A
// scene needs neither: its long arrays are numbers only (mesh positions,
// normals, indices), and everything else is small. So the SAX reader here
//  - packs every array of more than kInlineElements numbers into 4 bytes an
//    element (an index as uint32 while every element is one, else a float),
//    left in the DOM as a binary placeholder that numbers() resolves;
//  - counts what the rest of the DOM allocates, and stops, with a problem at
//    the place it got to, once the whole passes a budget (kBudgetFactor × the
//    text, plus kBudgetSlack): no valid scene comes near it.
#include "CellDigest.h"
#include "Problems.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongd {

// The elements of one packed number array.
struct PackedNumbers {
    // uint32 while asIndices, else float bits. Contiguous, so that the digest
    // hashes it in one call and a mesh's array is one copy of it. Read ahead
    // (FastArrays.h) it is made once, at the length its commas say; read by
    // nlohmann it grows as a vector does: either way its capacity is at most
    // twice the 4 bytes a cell that the memory budget counts.
    std::vector<std::uint32_t> cells;
    bool asIndices = true;           // every element an integer literal in [0, 2^32)
    // Where asIndices is false: the first few elements that were not such an
    // integer (for the "must be an integer" problems), and how many there were.
    std::vector<std::size_t> nonIndices;
    std::size_t nonIndexCount = 0;
    // The cells' digest (CellDigest.h), where the read-ahead took it as it
    // read them; else packedDigests (SceneDigest.h) takes it.
    std::optional<Sha256Bytes> digest;

    std::size_t size() const { return cells.size(); }
    float asFloat(std::size_t i) const;  // ±infinity where the value overflows a float
};

struct CompactDocument {
    nlohmann::json root;
    std::vector<PackedNumbers> packed;  // indexed by a placeholder's subtype

    // The packed array behind a placeholder; nullptr for any other value.
    const PackedNumbers* numbers(const nlohmann::json& value) const;
};

constexpr std::size_t kInlineElements = 16;
constexpr std::size_t kBudgetFactor = 3;
constexpr std::size_t kBudgetSlack = std::size_t(1) << 20;

struct CompactParseError {
    std::size_t position = 0;  // 1-based byte, as nlohmann counts
    std::string message;
};

// Either the document, a syntax error (error set), or a problem: valid JSON
// over the budget (problem set, with its pointer).
struct CompactParse {
    std::optional<CompactDocument> document;
    std::optional<CompactParseError> error;
    std::optional<FieldProblem> problem;
};

// readArraysAhead: the long number arrays read first (FastArrays.h); false
// leaves them all to nlohmann, the baseline that path is tested against.
// maxDepth: a document whose arrays and objects nest deeper is refused
// before nlohmann reads it, with the error "nesting deeper than maxDepth
// levels" at the first bracket past it; 0: not checked.
CompactParse parseCompactJson(std::string_view text, bool readArraysAhead = true, int maxDepth = 0);

}  // namespace phongd
