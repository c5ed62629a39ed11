#include "SceneNames.h"

#include <nlohmann/json.hpp>

namespace phongd {

namespace {

template <typename Value>
NamesInSchema names(std::string pointer, NameTable<Value> table) {
    NamesInSchema entry{std::move(pointer), {}};
    for (const NamedValue<Value>& row : table) entry.names.emplace_back(row.name);
    return entry;
}

}  // namespace

const std::vector<NamesInSchema>& namesInSchema() {
    static const std::vector<NamesInSchema> all = [] {
        const std::string s = "/components/schemas/";
        std::vector<NamesInSchema> t{
            names<ImageFormat>(s + "ImageOptions/properties/format/enum", kImageFormatNames),
            names<Encoding>(s + "ImageOptions/properties/encoding/enum", kEncodingNames),
            names<Projection>(s + "Camera/properties/projection/enum", kProjectionNames),
            names<LightType>(s + "Light/properties/type/enum", kLightTypeNames),
            names<AreaLight::Shape>(s + "AreaLight/properties/shape/enum", kAreaShapeNames),
            names<ShapeType>(s + "Object/properties/type/enum", kShapeTypeNames),
            names<ShadingMethod>(s + "RenderOptions/properties/shading/enum", kShadingMethodNames),
            names<SpecularModel>(s + "RenderOptions/properties/specular/enum", kSpecularModelNames),
            names<bool>(s + "RenderOptions/properties/verify/enum", kVerifyNames),
            // What the service answers with: a plan's and a comparison's method.
            names<ShadingMethod>(s + "ObjectPlan/properties/method/enum", kDrawnMethodNames),
            names<ShadingMethod>(s + "Comparison/properties/method/enum", kObjectShadingNames),
        };
        // Each object schema takes an object's own "shading".
        for (const char* object : {"Sphere", "Plane", "Box", "Cylinder", "Torus", "Mesh"}) {
            t.push_back(names<ShadingMethod>(s + object + "Object/properties/shading/enum", kObjectShadingNames));
        }
        return t;
    }();
    return all;
}

void applyNamesToOpenApi(nlohmann::ordered_json& document) {
    for (const NamesInSchema& entry : namesInSchema()) {
        // at() throws where the pointer is not in the document: a moved
        // schema must move its pointer here too.
        document.at(nlohmann::ordered_json::json_pointer(entry.pointer)) = entry.names;
    }
}

}  // namespace phongd
