#pragma once
// The long number arrays of a JSON document (mesh positions, normals,
// indices) read straight into packed cells (each number by readJsonNumber,
// JsonNumber.h), before nlohmann's SAX reader sees the document: its lexer
// copies every number's characters into a token and calls strtod on it,
// which made it most of the cost of an inline mesh.
//
// Each array taken here is one nlohmann would have packed (CompactJson.h):
// more than kInlineElements elements, numbers only, every one valid JSON and
// within range; it must also be a member's value (after ':'), so that a
// string in its place leaves the document's grammar as it was. Anything else,
// or any doubt (a number that overflows or underflows, an integer past 64
// bits), is left in the text for nlohmann to read and to refuse, as before;
// and a document refused is read again without this (parseCompactJson), so
// that every error and problem is word for word what it was.
//
// The arrays are found first (a '[' after ':' with no string, array or
// object before its ']'), then read: where they are large together (an
// inline mesh's positions, normals and indices) and cores are idle, on helper
// threads as well as the caller's (HelperThreads.h), each array by one
// thread, so that the result is the same.
#include "CompactJson.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongd {

// The document with every array taken replaced by a placeholder string (a
// JSON string: \u0000 and its index in `arrays`), nothing else: the numbers'
// characters are not handed on as padding, which nlohmann's lexer would step
// over one by one and keep as its "last read" token, most of what was left of
// the cost. Byte positions past a placeholder are therefore not the
// original's; they are never seen, since a document refused is read again
// the plain way (parseCompactJson).
struct PrepackedText {
    std::string text;
    std::vector<PackedNumbers> arrays;  // in document order
};

// nullopt when no array was taken, or when the document spells a NUL
// (\u0000) anywhere, so that no string of its own can pass for a placeholder.
std::optional<PrepackedText> prepackNumberArrays(std::string_view text);

// A placeholder's index, or nullopt for any other string.
std::optional<std::size_t> placeholderIndex(const std::string& text);

// Appends one element as the packed reader does: an index while every element
// so far is one, else every cell a float (±infinity where it overflows one).
void appendPacked(PackedNumbers& packed, bool isIndex, double asDouble);

}  // namespace phongd
