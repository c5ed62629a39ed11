#include "ApiDocuments.h"

#include "LimitTable.h"
#include "SceneNames.h"

#include <nlohmann/json.hpp>

namespace phongd {

namespace {

// Every string equal to or starting with from, in every value of j.
void rewriteReferences(nlohmann::json& j, const std::string& from, const std::string& to) {
    if (j.is_object()) {
        for (auto& [key, value] : j.items()) {
            if (key == "$ref" && value.is_string() && value.get<std::string>().rfind(from, 0) == 0) {
                value = to + value.get<std::string>().substr(from.size());
            } else {
                rewriteReferences(value, from, to);
            }
        }
    } else if (j.is_array()) {
        for (auto& value : j) rewriteReferences(value, from, to);
    }
}

// The scene's schema drawn from an OpenAPI document.
std::string sceneSchemaOf(const nlohmann::json& document) {
    nlohmann::json defs = document.at("components").at("schemas");
    rewriteReferences(defs, "#/components/schemas/", "#/$defs/");
    nlohmann::json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                             {"title", "phongd scene"},
                             {"$ref", "#/$defs/Scene"},
                             {"$defs", defs}};
    return schema.dump(2);
}

}  // namespace

const std::string& sceneSchemaText() {
    static const std::string text = sceneSchemaOf(nlohmann::json::parse(openApiDocumentText()));
    return text;
}

ServedApiDocuments servedApiDocuments(const Limits& limits) {
    const nlohmann::ordered_json kept = nlohmann::ordered_json::parse(openApiDocumentText());
    nlohmann::ordered_json document = kept;
    applyLimitsToOpenApi(document, limits);
    applyNamesToOpenApi(document);
    // Under the limits the file states, the file as it is, byte for byte.
    if (document == kept) return {std::string(openApiDocumentText()), sceneSchemaText()};
    return {document.dump(2) + "\n", sceneSchemaOf(nlohmann::json(document))};
}

}  // namespace phongd
