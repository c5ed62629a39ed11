#pragma once
// The names the scene JSON gives its choices (docs/scene-format.md), one table
// per choice: SceneParser reads them, toString writes them, and the served
// OpenAPI document's "enum" arrays are set from them (applyNamesToOpenApi).
#include "NameTable.h"
#include "Scene.h"

#include <nlohmann/json_fwd.hpp>

#include <iterator>
#include <string>
#include <variant>
#include <vector>

namespace phongd {

// A light's and an object's "type": which alternative of Light and Shape it is.
enum class LightType { Point, Directional, Spot, Area };
enum class ShapeType { Sphere, Plane, Box, Cylinder, Torus, Mesh };

inline constexpr NamedValue<LightType> kLightTypeNames[] = {
    {LightType::Point, "point"}, {LightType::Directional, "directional"}, {LightType::Spot, "spot"},
    {LightType::Area, "area"}};
inline constexpr NamedValue<ShapeType> kShapeTypeNames[] = {
    {ShapeType::Sphere, "sphere"},     {ShapeType::Plane, "plane"}, {ShapeType::Box, "box"},
    {ShapeType::Cylinder, "cylinder"}, {ShapeType::Torus, "torus"}, {ShapeType::Mesh, "mesh"}};
// A new alternative of Light or Shape needs its name here (and a case in the parser).
static_assert(std::size(kLightTypeNames) == std::variant_size_v<Light>);
static_assert(std::size(kShapeTypeNames) == std::variant_size_v<Shape>);

// "auto" first: the first four are what an object's own "shading" may say
// ("reference" renders the whole scene, so only render.shading takes it).
inline constexpr NamedValue<ShadingMethod> kShadingMethodNames[] = {
    {ShadingMethod::Auto, "auto"},   {ShadingMethod::Flat, "flat"}, {ShadingMethod::Gouraud, "gouraud"},
    {ShadingMethod::Phong, "phong"}, {ShadingMethod::Reference, "reference"}};
inline constexpr NameTable<ShadingMethod> kObjectShadingNames = NameTable<ShadingMethod>(kShadingMethodNames).slice(0, 4);
// The methods a plan draws an object with: neither "auto" nor "reference".
inline constexpr NameTable<ShadingMethod> kDrawnMethodNames = NameTable<ShadingMethod>(kShadingMethodNames).slice(1, 3);

inline constexpr NamedValue<ImageFormat> kImageFormatNames[] = {
    {ImageFormat::Png, "png"}, {ImageFormat::Png16, "png16"}, {ImageFormat::Exr, "exr"}};
inline constexpr NamedValue<Encoding> kEncodingNames[] = {{Encoding::Linear, "linear"}, {Encoding::Srgb, "srgb"}};
inline constexpr NamedValue<Projection> kProjectionNames[] = {{Projection::Perspective, "perspective"},
                                                              {Projection::Orthographic, "orthographic"}};
inline constexpr NamedValue<SpecularModel> kSpecularModelNames[] = {{SpecularModel::Phong, "phong"},
                                                                    {SpecularModel::Blinn, "blinn"}};
inline constexpr NamedValue<AreaLight::Shape> kAreaShapeNames[] = {{AreaLight::Shape::Rect, "rect"},
                                                                   {AreaLight::Shape::Disk, "disk"}};
// render.verify: "full" measures the image against the reference (RenderOptions::verify).
inline constexpr NamedValue<bool> kVerifyNames[] = {{false, "none"}, {true, "full"}};

static_assert(isOneToOne<LightType>(kLightTypeNames) && isOneToOne<ShapeType>(kShapeTypeNames) &&
              isOneToOne<ShadingMethod>(kShadingMethodNames) && isOneToOne<ImageFormat>(kImageFormatNames) &&
              isOneToOne<Encoding>(kEncodingNames) && isOneToOne<Projection>(kProjectionNames) &&
              isOneToOne<SpecularModel>(kSpecularModelNames) && isOneToOne<AreaLight::Shape>(kAreaShapeNames) &&
              isOneToOne<bool>(kVerifyNames));

// An "enum" array of api/openapi.json and the table whose names it lists, in
// the table's order.
struct NamesInSchema {
    std::string pointer;  // JSON Pointer of the "enum" keyword
    std::vector<std::string> names;
};
const std::vector<NamesInSchema>& namesInSchema();

// Sets every namesInSchema() pointer of the OpenAPI document to its table's
// names. Throws nlohmann's out_of_range where a pointer is not in the document
// (SceneNamesTest reads each one in api/openapi.json).
void applyNamesToOpenApi(nlohmann::ordered_json& document);

}  // namespace phongd
