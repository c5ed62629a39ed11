#pragma once
// application/problem+json bodies (RFC 9457). Every error phongd answers is
// one of these; its text is written here or is the client's own input echoed
// back (a JSON Pointer, a parse position), never an internal message.
#include "Problems.h"

#include <string>
#include <vector>

namespace phongd {

struct Problem {
    int status = 500;
    std::string type = "about:blank";
    std::string title;
    std::string detail;
    std::vector<FieldProblem> errors;  // each with the JSON Pointer of its field
    // Malformed JSON: where the parser stopped.
    bool hasPosition = false;
    std::size_t byte = 0, line = 0, column = 0;

    std::string toJson() const;
};

inline constexpr const char* kProblemContentType = "application/problem+json";

// The standard reason phrase of a status, used as the title of problems that
// have nothing more specific to say.
const char* statusTitle(int status);

}  // namespace phongd
