#pragma once
// Each limit of Limits described once: the member it sets, the flag and the
// environment variable that set it (every subcommand takes them), the values
// the flag takes, its help line, its name in /v1/info's "limits", the places
// in api/openapi.json that state it (patched with the value in force when the
// service serves the document), and whether it changes the pixels of a scene
// that is valid under both values (so the scene digest, the ETag, holds it).
#include "Limits.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <variant>
#include <vector>

namespace phongd {

struct LimitDescriptor {
    std::variant<int Limits::*, long long Limits::*, std::size_t Limits::*> member;
    std::string flag;      // "--max-width"; empty: no flag, the default holds
    std::string env;       // "PHONGD_MAX_WIDTH"; empty where there is no flag
    std::string help;      // the flag's line in --help
    long long minimum = 0;  // the flag's values: minimum ≤ value ≤ maximum,
    long long maximum = 0;
    std::vector<long long> allowed;  // or, where not empty, one of these
    std::string name;      // "max_width": its member of /v1/info's "limits" where listed there
    bool inInfo = false;   // listed in /v1/info's "limits"
    // JSON Pointers into api/openapi.json of the keywords ("maximum",
    // "maxItems") that state the limit, each set to the value in force.
    std::vector<std::string> schemaPaths;
    // The planner reads it (levels, samples, the triangle share): two values
    // may draw one scene differently.
    bool changesImage = false;
};

// Every limit, in the order of --help and of README.md's table.
const std::vector<LimitDescriptor>& limitTable();

long long limitValue(const Limits& limits, const LimitDescriptor& limit);

// The limits that change the image, as text for the scene digest's context:
// the same scene under other limits is another image, so another ETag.
std::string limitsDigestContext(const Limits& limits);

// Sets every schemaPath of the OpenAPI document (its members in the file's
// order) to the limit in force. Throws nlohmann's out_of_range where a path
// is not in the document (LimitTableTest reads every path in api/openapi.json).
void applyLimitsToOpenApi(nlohmann::ordered_json& document, const Limits& limits);

}  // namespace phongd
