#pragma once
// The service's contract, served as it is kept in the repository:
// api/openapi.json (embedded at build time), and the scene's JSON Schema drawn
// from its components.
#include "Limits.h"

#include <string>
#include <string_view>

namespace phongd {

// api/openapi.json, as it is.
std::string_view openApiDocumentText();

// The scene's JSON Schema (draft 2020-12) on its own: the OpenAPI document's
// components.schemas as $defs, "#/components/schemas/X" references rewritten
// to "#/$defs/X", and Scene as the root. Built once.
const std::string& sceneSchemaText();

// The two documents as a service with these limits serves them: each limit's
// "maximum" or "maxItems" (LimitTable.h) set to the value in force, and each
// "enum" of the scene's choices set from its name table (SceneNames.h); the
// documents above where that changes nothing. Built when the service starts.
struct ServedApiDocuments {
    std::string openApi;
    std::string sceneSchema;
};
ServedApiDocuments servedApiDocuments(const Limits& limits);

}  // namespace phongd
