#pragma once
// The service's contract, served as it is kept in the repository:
// api/openapi.json (embedded at build time), and the scene's JSON Schema drawn
// from its components.
#include <string>
#include <string_view>

namespace phongd {

// api/openapi.json, as it is.
std::string_view openApiDocumentText();

// The scene's JSON Schema (draft 2020-12) on its own: the OpenAPI document's
// components.schemas as $defs, "#/components/schemas/X" references rewritten
// to "#/$defs/X", and Scene as the root. Built once.
const std::string& sceneSchemaText();

}  // namespace phongd
