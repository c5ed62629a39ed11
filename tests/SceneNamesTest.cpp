// The name tables of the scene's choices (api/SceneNames.h) against what they
// drive: the parser reads each name as its row's value, toString writes it
// back, and api/openapi.json lists each table's names where a field takes them.
#include "SceneNames.h"
#include "SceneParser.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#ifndef PHONGD_OPENAPI_DOCUMENT
#error "PHONGD_OPENAPI_DOCUMENT must name api/openapi.json"
#endif

namespace phongd {
namespace {

using nlohmann::json;
using test::pointersOf;

nlohmann::ordered_json openApiDocument() {
    std::ifstream in(PHONGD_OPENAPI_DOCUMENT);
    return nlohmann::ordered_json::parse(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

// The scene {"objects": [{"type": "sphere"}]} with `edit` applied, parsed.
Scene parsed(const std::function<void(json&)>& edit) {
    json scene = {{"objects", json::array({{{"type", "sphere"}}})}};
    edit(scene);
    ParseResult result = parseScene(scene.dump(), Limits{});
    EXPECT_TRUE(result.ok()) << scene.dump() << ": " << pointersOf(result);
    return result.ok() ? *result.scene : Scene{};
}

TEST(SceneNamesTest, TheOpenApiDocumentListsEachTablesNames) {
    const nlohmann::ordered_json document = openApiDocument();
    for (const NamesInSchema& entry : namesInSchema()) {
        const nlohmann::ordered_json::json_pointer pointer(entry.pointer);
        ASSERT_TRUE(document.contains(pointer)) << entry.pointer << " is not in api/openapi.json";
        EXPECT_EQ(document.at(pointer), nlohmann::ordered_json(entry.names)) << "api/openapi.json at " << entry.pointer;
    }
    EXPECT_EQ(namesInSchema().size(), 17u);

    // Served, a document that lists other names lists the table's.
    nlohmann::ordered_json wrong = document;
    wrong.at(nlohmann::ordered_json::json_pointer("/components/schemas/ImageOptions/properties/format/enum")) = {"png"};
    applyNamesToOpenApi(wrong);
    EXPECT_TRUE(wrong == document);
}

// The other way round: every "enum" api/openapi.json holds is one a table
// sets (so none is a list of names kept by hand beside the parser's), but for
// the image's samples, numbers the parser checks itself: it accepts exactly
// those the enum lists.
TEST(SceneNamesTest, EveryEnumOfTheDocumentComesFromTheParser) {
    const nlohmann::ordered_json document = openApiDocument();
    std::set<std::string> patched;
    for (const NamesInSchema& entry : namesInSchema()) patched.insert(entry.pointer);
    const std::string samples = "/components/schemas/ImageOptions/properties/samples/enum";
    std::vector<std::string> found;
    std::function<void(const nlohmann::ordered_json&, const std::string&)> walk =
        [&](const nlohmann::ordered_json& node, const std::string& at) {
            if (node.is_array()) {
                for (std::size_t i = 0; i < node.size(); ++i) walk(node[i], at + "/" + std::to_string(i));
            }
            if (!node.is_object()) return;
            for (const auto& [key, value] : node.items()) {
                std::string token;  // the key as a JSON Pointer token
                for (char c : key) token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
                if (key == "enum") found.push_back(at + "/" + token);
                walk(value, at + "/" + token);
            }
        };
    walk(document, "");
    for (const std::string& pointer : found) {
        if (pointer != samples) {
            EXPECT_EQ(patched.count(pointer), 1u) << pointer << " lists values no table sets";
        }
    }
    EXPECT_EQ(found.size(), patched.size() + 1) << "every table's enum, and the samples'";

    // The samples: with the limit out of the way, accepted where listed and nowhere else.
    const std::set<int> listed = document.at(nlohmann::ordered_json::json_pointer(samples)).get<std::set<int>>();
    Limits limits;
    limits.maxSamples = 64;
    for (int n = 0; n <= 64; ++n) {
        const json scene = {{"image", {{"samples", n}}}, {"objects", json::array({{{"type", "sphere"}}})}};
        EXPECT_EQ(parseScene(scene.dump(), limits).ok(), listed.count(n) == 1) << "samples " << n;
    }
}

// Each light and object type has its own branch in the schema (Light's and
// Object's allOf: if type is X, then X's schema).
TEST(SceneNamesTest, EachTypeHasItsBranchInTheSchema) {
    const nlohmann::ordered_json schemas = openApiDocument().at("components").at("schemas");
    const auto branchTypes = [&](const char* schema) {
        std::set<std::string> types;
        for (const auto& branch : schemas.at(schema).at("allOf")) {
            types.insert(branch.at("if").at("properties").at("type").at("const").get<std::string>());
        }
        return types;
    };
    std::set<std::string> lights, shapes;
    for (const auto& row : kLightTypeNames) lights.insert(row.name);
    for (const auto& row : kShapeTypeNames) shapes.insert(row.name);
    EXPECT_EQ(branchTypes("Light"), lights);
    EXPECT_EQ(branchTypes("Object"), shapes);
}

TEST(SceneNamesTest, TheParserReadsEachNameAsItsValue) {
    for (const auto& row : kImageFormatNames) {
        EXPECT_EQ(parsed([&](json& s) { s["image"]["format"] = row.name; }).image.format, row.value) << row.name;
    }
    for (const auto& row : kEncodingNames) {
        EXPECT_EQ(parsed([&](json& s) { s["image"]["encoding"] = row.name; }).image.encoding, row.value) << row.name;
    }
    for (const auto& row : kProjectionNames) {
        EXPECT_EQ(parsed([&](json& s) { s["camera"]["projection"] = row.name; }).camera.projection, row.value)
            << row.name;
    }
    for (const auto& row : kSpecularModelNames) {
        EXPECT_EQ(parsed([&](json& s) { s["render"]["specular"] = row.name; }).render.specular, row.value) << row.name;
    }
    for (const auto& row : kShadingMethodNames) {
        EXPECT_EQ(parsed([&](json& s) { s["render"]["shading"] = row.name; }).render.shading, row.value) << row.name;
        EXPECT_STREQ(toString(row.value), row.name);
    }
    for (const auto& row : kObjectShadingNames) {
        EXPECT_EQ(parsed([&](json& s) { s["objects"][0]["shading"] = row.name; }).objects.at(0).shading, row.value)
            << row.name;
    }
    for (const auto& row : kVerifyNames) {
        EXPECT_EQ(parsed([&](json& s) { s["render"]["verify"] = row.name; }).render.verify, row.value) << row.name;
    }
    for (const auto& row : kAreaShapeNames) {
        const Scene scene = parsed([&](json& s) { s["lights"] = {{{"type", "area"}, {"shape", row.name}}}; });
        ASSERT_EQ(scene.lights.size(), 1u);
        EXPECT_EQ(std::get<AreaLight>(scene.lights[0]).shape, row.value) << row.name;
    }
    // A type's value is the index of its alternative in Light and in Shape.
    for (const auto& row : kLightTypeNames) {
        const Scene scene = parsed([&](json& s) { s["lights"] = {{{"type", row.name}}}; });
        ASSERT_EQ(scene.lights.size(), 1u);
        EXPECT_EQ(scene.lights[0].index(), static_cast<std::size_t>(row.value)) << row.name;
    }
    for (const auto& row : kShapeTypeNames) {
        const Scene scene = parsed([&](json& s) {
            s["objects"][0]["type"] = row.name;
            if (row.value == ShapeType::Mesh) s["objects"][0]["positions"] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        });
        ASSERT_EQ(scene.objects.size(), 1u);
        EXPECT_EQ(scene.objects[0].shape.index(), static_cast<std::size_t>(row.value)) << row.name;
    }
}

// Each name means the value docs/scene-format.md gives it: stated here apart
// from the tables, since a row that pairs a value with another's name reads
// back as itself above.
TEST(SceneNamesTest, EachNameMeansItsDocumentedValue) {
    const auto format = [](const char* name) { return parsed([&](json& s) { s["image"]["format"] = name; }).image.format; };
    EXPECT_EQ(format("png"), ImageFormat::Png);
    EXPECT_EQ(format("png16"), ImageFormat::Png16);
    EXPECT_EQ(format("exr"), ImageFormat::Exr);
    EXPECT_EQ(parsed([](json& s) { s["image"]["encoding"] = "srgb"; }).image.encoding, Encoding::Srgb);
    EXPECT_EQ(parsed([](json& s) { s["image"]["encoding"] = "linear"; }).image.encoding, Encoding::Linear);
    EXPECT_EQ(parsed([](json& s) { s["camera"]["projection"] = "orthographic"; }).camera.projection,
              Projection::Orthographic);
    EXPECT_EQ(parsed([](json& s) { s["camera"]["projection"] = "perspective"; }).camera.projection,
              Projection::Perspective);
    EXPECT_EQ(parsed([](json& s) { s["render"]["specular"] = "blinn"; }).render.specular, SpecularModel::Blinn);
    EXPECT_EQ(parsed([](json& s) { s["render"]["specular"] = "phong"; }).render.specular, SpecularModel::Phong);
    const auto shading = [](const char* name) { return parsed([&](json& s) { s["render"]["shading"] = name; }).render.shading; };
    EXPECT_EQ(shading("auto"), ShadingMethod::Auto);
    EXPECT_EQ(shading("flat"), ShadingMethod::Flat);
    EXPECT_EQ(shading("gouraud"), ShadingMethod::Gouraud);
    EXPECT_EQ(shading("phong"), ShadingMethod::Phong);
    EXPECT_EQ(shading("reference"), ShadingMethod::Reference);
    EXPECT_EQ(parsed([](json& s) { s["objects"][0]["shading"] = "gouraud"; }).objects.at(0).shading, ShadingMethod::Gouraud);
    EXPECT_TRUE(parsed([](json& s) { s["render"]["verify"] = "full"; }).render.verify);
    EXPECT_FALSE(parsed([](json& s) { s["render"]["verify"] = "none"; }).render.verify);
    const auto light = [](const json& l) {
        const Scene scene = parsed([&](json& s) { s["lights"] = json::array({l}); });
        return scene.lights.empty() ? Light{} : scene.lights[0];
    };
    EXPECT_TRUE(std::holds_alternative<PointLight>(light({{"type", "point"}})));
    EXPECT_TRUE(std::holds_alternative<DirectionalLight>(light({{"type", "directional"}})));
    EXPECT_TRUE(std::holds_alternative<SpotLight>(light({{"type", "spot"}})));
    const Light disk = light({{"type", "area"}, {"shape", "disk"}});
    ASSERT_TRUE(std::holds_alternative<AreaLight>(disk));
    EXPECT_EQ(std::get<AreaLight>(disk).shape, AreaLight::Shape::Disk);
    EXPECT_EQ(std::get<AreaLight>(light({{"type", "area"}, {"shape", "rect"}})).shape, AreaLight::Shape::Rect);
    const auto shape = [](const char* type) {
        return parsed([&](json& s) { s["objects"][0]["type"] = type; }).objects.at(0).shape;
    };
    EXPECT_TRUE(std::holds_alternative<Sphere>(shape("sphere")));
    EXPECT_TRUE(std::holds_alternative<Plane>(shape("plane")));
    EXPECT_TRUE(std::holds_alternative<Box>(shape("box")));
    EXPECT_TRUE(std::holds_alternative<Cylinder>(shape("cylinder")));
    EXPECT_TRUE(std::holds_alternative<Torus>(shape("torus")));
}

TEST(SceneNamesTest, AWrongNameIsAnsweredWithTheTablesNames) {
    ParseResult result = parseScene(R"({"image": {"format": "jpeg"}, "lights": [{"type": "laser"}],
        "objects": [{"type": "sphere", "shading": "reference"}, {"type": "sphere", "shading": 3}]})", Limits{});
    ASSERT_FALSE(result.ok());
    std::map<std::string, std::string> details;
    for (const FieldProblem& problem : result.problems) details[problem.pointer] = problem.detail;
    EXPECT_EQ(details["/image/format"], R"(must be one of "png", "png16", "exr")");
    EXPECT_EQ(details["/lights/0/type"], R"(must be one of "point", "directional", "spot", "area")");
    EXPECT_EQ(details["/objects/1/shading"], R"(must be one of "auto", "flat", "gouraud", "phong")");
    EXPECT_NE(details["/objects/0/shading"].find("/render/shading"), std::string::npos) << details["/objects/0/shading"];
    // A name followed by a NUL is not the name.
    EXPECT_FALSE(parseScene(std::string(R"({"image": {"format": "png\u0000"}})"), Limits{}).ok());
}

}  // namespace
}  // namespace phongd
