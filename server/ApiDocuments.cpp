#include "ApiDocuments.h"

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

}  // namespace

const std::string& sceneSchemaText() {
    static const std::string text = [] {
        const nlohmann::json document = nlohmann::json::parse(openApiDocumentText());
        nlohmann::json defs = document.at("components").at("schemas");
        rewriteReferences(defs, "#/components/schemas/", "#/$defs/");
        nlohmann::json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                                 {"title", "phongd scene"},
                                 {"$ref", "#/$defs/Scene"},
                                 {"$defs", defs}};
        return schema.dump(2);
    }();
    return text;
}

}  // namespace phongd
