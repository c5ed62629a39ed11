// Scene JSON → Scene: defaults, and every class of error with its JSON Pointer.
#include "SceneParser.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <functional>

#include <string>

namespace phongd {
namespace {

using test::pointersOf;

ParseResult parse(const std::string& json, const Limits& limits = Limits{}) { return parseScene(json, limits); }

// True when some problem sits at exactly this pointer and mentions `words`.
bool hasProblem(const ParseResult& result, const std::string& pointer, const std::string& words = "") {
    for (const FieldProblem& problem : result.problems) {
        if (problem.pointer == pointer && problem.detail.find(words) != std::string::npos) return true;
    }
    return false;
}

TEST(SceneParser, MinimalSceneTakesEveryDefault) {
    ParseResult result = parse(R"({"objects": [{"type": "sphere"}]})");
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const Scene& scene = *result.scene;
    EXPECT_EQ(scene.image.width, 512);
    EXPECT_EQ(scene.image.height, 512);
    EXPECT_EQ(scene.image.samples, 1);
    EXPECT_EQ(scene.image.format, ImageFormat::Png);
    EXPECT_EQ(scene.image.encoding, Encoding::Linear);
    EXPECT_EQ(scene.camera.position, glm::dvec3(0, 0, 3));
    EXPECT_DOUBLE_EQ(scene.camera.fovY, 45.0);
    EXPECT_EQ(scene.ambient, glm::dvec3(1.0));
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(std::get<PointLight>(scene.lights[0]).position, glm::dvec3(2, 2, 2));
    ASSERT_EQ(scene.objects.size(), 1u);
    const Material& m = scene.objects[0].material;
    EXPECT_DOUBLE_EQ(m.ka, 0.1);
    EXPECT_DOUBLE_EQ(m.kd, 0.7);
    EXPECT_DOUBLE_EQ(m.ks, 0.5);
    EXPECT_DOUBLE_EQ(m.shininess, 32.0);
    EXPECT_EQ(scene.render.shading, ShadingMethod::Auto);
    EXPECT_EQ(scene.render.specular, SpecularModel::Phong);
    EXPECT_TRUE(scene.render.twoSided);
    EXPECT_FALSE(scene.render.tessellation.has_value());  // auto
}

TEST(SceneParser, ColoursAreGreyNumbersOrTriples) {
    ParseResult result = parse(R"({"ambient": [0.1, 0.2, 0.3],
        "objects": [{"type": "sphere", "material": {"color": 0.5, "specular_color": [1, 0, 0]}}]})");
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(result.scene->ambient, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(result.scene->objects[0].material.color, glm::dvec3(0.5));
    EXPECT_EQ(result.scene->objects[0].material.specularColor, glm::dvec3(1, 0, 0));
}

TEST(SceneParser, MalformedJsonReportsByteLineAndColumn) {
    ParseResult result = parse("{\n  \"objects\": [\n    {\"type\": sphere}\n  ]\n}");
    ASSERT_TRUE(result.syntax.has_value());
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.syntax->line, 3u);
    EXPECT_EQ(result.syntax->column, 14u);  // the 's' of the bare word
    EXPECT_EQ(result.syntax->byte, 30u);
    EXPECT_NE(result.syntax->message.find("syntax error"), std::string::npos) << result.syntax->message;
}

TEST(SceneParser, EmptyBodyIsMalformed) {
    ParseResult result = parse("");
    ASSERT_TRUE(result.syntax.has_value());
}

TEST(SceneParser, NestingDeeperThanTheLimitIsRejectedBeforeParsing) {
    Limits limits;
    limits.maxJsonDepth = 8;
    const std::string deep = std::string(9, '[') + std::string(9, ']');
    ParseResult result = parse(deep, limits);
    ASSERT_TRUE(result.syntax.has_value());
    EXPECT_EQ(result.syntax->byte, 8u);  // the ninth '['
    EXPECT_NE(result.syntax->message.find("nesting"), std::string::npos);
    // Brackets inside strings do not count.
    ParseResult inString = parse(R"({"objects": [], "x": "[[[[[[[[[[[[[["})", limits);
    EXPECT_FALSE(inString.syntax.has_value());
}

// The depth scan steps over blocks of text with no quote, backslash or
// bracket: wherever an escaped quote or a bracket falls in a block, it is
// counted as the byte-by-byte scan counts it.
TEST(SceneParser, NestingIsCountedWhereverAnEscapeOrABracketFalls) {
    Limits limits;
    limits.maxJsonDepth = 8;
    std::string numbers;
    for (int i = 0; i < 100; ++i) numbers += (i ? ", " : "") + std::to_string(i % 7) + ".25";
    for (std::size_t pad = 0; pad < 48; ++pad) {
        SCOPED_TRACE("pad " + std::to_string(pad));
        // Brackets after an escaped quote are in the string; the object and 7 arrays are 8 levels.
        const std::string head = R"({"objects": [], "n": [)" + numbers + R"(], "s": ")" + std::string(pad, 'a') +
                                 R"(\"[[[[[[[[[[", "x": )";
        // A closing bracket alone in a block of spaces counts too, or "y" would be too deep.
        std::string closing;
        for (int i = 0; i < 7; ++i) closing += "]" + std::string(17, ' ');
        const std::string within = head + "[[[[[[[" + closing + R"(, "y": [[[[[[[]]]]]]]})";
        ParseResult fits = parse(within, limits);
        EXPECT_FALSE(fits.syntax.has_value()) << fits.syntax->message << " at byte " << fits.syntax->byte;
        // 8 arrays: the eighth '[' is the one too deep.
        const std::string deep = head + R"([[[[[[[[]]]]]]]]})";
        ParseResult tooDeep = parse(deep, limits);
        ASSERT_TRUE(tooDeep.syntax.has_value());
        EXPECT_EQ(tooDeep.syntax->byte, head.size() + 7);
        EXPECT_NE(tooDeep.syntax->message.find("nesting deeper than 8 levels"), std::string::npos);
    }
}

// A long number array read ahead (FastArrays.h) is left in the text as a
// placeholder string: it still counts as the level it is, and a document too
// deep only by it is refused at its '[' as the plain scan would say.
TEST(SceneParser, ALongArrayReadAheadCountsAsALevel) {
    Limits limits;
    limits.maxJsonDepth = 8;
    std::string numbers;
    for (int i = 0; i < 40; ++i) numbers += (i ? "," : "") + std::to_string(i) + ".5";
    for (int arrays = 5; arrays <= 6; ++arrays) {
        SCOPED_TRACE(std::to_string(arrays) + " arrays around it");
        // The object, `arrays` arrays, then "n"'s object and the long array.
        const std::string head = R"({"objects": [], "x": )" + std::string(arrays, '[') + R"({"n": )";
        const std::string text = head + "[" + numbers + "]}" + std::string(arrays, ']') + "}";
        ParseResult result = parse(text, limits);
        if (arrays == 5) {
            EXPECT_FALSE(result.syntax.has_value()) << result.syntax->message;
        } else {
            ASSERT_TRUE(result.syntax.has_value());
            EXPECT_EQ(result.syntax->byte, head.size()) << "the long array's own '['";
            EXPECT_NE(result.syntax->message.find("nesting deeper than 8 levels"), std::string::npos);
        }
    }
}

TEST(SceneParser, RootMustBeAnObject) {
    ParseResult result = parse("[1, 2]");
    EXPECT_TRUE(hasProblem(result, "", "JSON object"));
}

TEST(SceneParser, ObjectsAreRequired) {
    ParseResult result = parse("{}");
    EXPECT_TRUE(hasProblem(result, "/objects", "required")) << pointersOf(result);
}

TEST(SceneParser, UnknownFieldsAreErrorsAtEveryLevel) {
    ParseResult result = parse(R"({"objets": [], "objects": [{"type": "sphere", "radious": 2,
        "material": {"shine": 3}}], "image": {"widht": 3}})");
    EXPECT_TRUE(hasProblem(result, "/objets", "unknown field")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/objects/0/radious", "unknown field"));
    EXPECT_TRUE(hasProblem(result, "/objects/0/material/shine", "unknown field"));
    EXPECT_TRUE(hasProblem(result, "/image/widht", "unknown field"));
}

TEST(SceneParser, PointerTokensAreEscaped) {
    ParseResult result = parse(R"({"objects": [], "a/b~c": 1})");
    EXPECT_TRUE(hasProblem(result, "/a~1b~0c", "unknown field")) << pointersOf(result);
}

TEST(SceneParser, WrongTypesNameTheField) {
    ParseResult result = parse(R"({"objects": [{"type": "sphere", "radius": "big",
        "center": [0, "x", 0]}], "image": {"width": 1.5}, "render": {"two_sided": 1}})");
    EXPECT_TRUE(hasProblem(result, "/objects/0/radius", "must be a number")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/objects/0/center/1", "must be a number"));
    EXPECT_TRUE(hasProblem(result, "/image/width", "integer"));
    EXPECT_TRUE(hasProblem(result, "/render/two_sided", "true or false"));
}

TEST(SceneParser, OutOfRangeValuesNameTheFieldAndTheRange) {
    ParseResult result = parse(R"({"image": {"width": 0, "height": 5000},
        "objects": [{"type": "sphere", "radius": 0,
                     "material": {"ka": 1.5, "kd": -0.1, "shininess": -1, "color": [1, 2, 0]}}]})");
    EXPECT_TRUE(hasProblem(result, "/image/width", "[1, 4096]")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/image/height", "[1, 4096]"));
    EXPECT_TRUE(hasProblem(result, "/objects/0/radius", "> 0"));
    EXPECT_TRUE(hasProblem(result, "/objects/0/material/ka", "[0, 1]"));
    EXPECT_TRUE(hasProblem(result, "/objects/0/material/kd", "[0, 1]"));
    EXPECT_TRUE(hasProblem(result, "/objects/0/material/shininess", ">= 0"));
    EXPECT_TRUE(hasProblem(result, "/objects/0/material/color/1", "[0, 1]"));
}

TEST(SceneParser, TotalPixelsAreLimited) {
    Limits limits;
    limits.maxPixels = 100 * 100;
    ParseResult result = parse(R"({"image": {"width": 101, "height": 100}, "objects": []})", limits);
    EXPECT_TRUE(hasProblem(result, "/image/height", "10000 pixels")) << pointersOf(result);
}

TEST(SceneParser, NumbersMustBeFiniteAsFloat) {
    ParseResult result = parse(R"({"objects": [{"type": "sphere", "center": [1e39, 0, 0]}]})");
    EXPECT_TRUE(hasProblem(result, "/objects/0/center/0", "32-bit float")) << pointersOf(result);
}

TEST(SceneParser, EnumerationsListTheirChoices) {
    ParseResult result = parse(R"({"objects": [{"type": "teapot"}], "render": {"shading": "toon"},
        "image": {"format": "gif", "samples": 3}})");
    EXPECT_TRUE(hasProblem(result, "/objects/0/type", "\"sphere\"")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/render/shading", "\"gouraud\""));
    EXPECT_TRUE(hasProblem(result, "/image/format", "\"png16\""));
    EXPECT_TRUE(hasProblem(result, "/image/samples", "1, 2, 4 or 8"));
}

TEST(SceneParser, TypeIsRequiredForObjectsAndLights) {
    ParseResult result = parse(R"({"objects": [{"radius": 1}], "lights": [{"intensity": 1}]})");
    EXPECT_TRUE(hasProblem(result, "/objects/0/type", "required")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/lights/0/type", "required"));
}

TEST(SceneParser, CameraMustFormABasis) {
    ParseResult same = parse(R"({"objects": [], "camera": {"position": [1, 2, 3], "target": [1, 2, 3]}})");
    EXPECT_TRUE(hasProblem(same, "/camera/target", "differ")) << pointersOf(same);
    ParseResult parallel = parse(R"({"objects": [], "camera": {"position": [0, 5, 0], "target": [0, 0, 0]}})");
    EXPECT_TRUE(hasProblem(parallel, "/camera/up", "parallel")) << pointersOf(parallel);
    ParseResult planes = parse(R"({"objects": [], "camera": {"near": 10, "far": 1, "fov_y": 180}})");
    EXPECT_TRUE(hasProblem(planes, "/camera/far", "near")) << pointersOf(planes);
    EXPECT_TRUE(hasProblem(planes, "/camera/fov_y", "(0, 180)"));
}

TEST(SceneParser, LightsAreValidated) {
    ParseResult result = parse(R"({"objects": [], "lights": [
        {"type": "directional", "direction": [0, 0, 0]},
        {"type": "point", "intensity": -1, "attenuation": [1, -2, 0]},
        {"type": "point", "attenuation": [1, 0]}]})");
    EXPECT_TRUE(hasProblem(result, "/lights/0/direction", "zero")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/lights/1/intensity", ">= 0"));
    EXPECT_TRUE(hasProblem(result, "/lights/1/attenuation/1", ">= 0"));
    EXPECT_TRUE(hasProblem(result, "/lights/2/attenuation", "3 numbers"));
}

TEST(SceneParser, TooManyLightsOrObjects) {
    Limits limits;
    limits.maxLights = 2;
    limits.maxObjects = 1;
    ParseResult result = parse(R"({"lights": [{"type": "point"}, {"type": "point"}, {"type": "point"}],
        "objects": [{"type": "sphere"}, {"type": "box"}]})", limits);
    EXPECT_TRUE(hasProblem(result, "/lights", "at most 2")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/objects", "at most 1"));
}

TEST(SceneParser, MeshesAreValidated) {
    ParseResult result = parse(R"({"objects": [
        {"type": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1]},
        {"type": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, 1, 3]},
        {"type": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "normals": [0, 0, 1]},
        {"type": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "indices": [0, -1, 2]},
        {"type": "mesh"}]})");
    EXPECT_TRUE(hasProblem(result, "/objects/0/positions", "multiple of 3")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/objects/1/indices/2", "vertex count 3"));
    EXPECT_TRUE(hasProblem(result, "/objects/2/normals", "as many"));
    EXPECT_TRUE(hasProblem(result, "/objects/3/indices/1", "integer in [0, 4294967295]"));
    EXPECT_TRUE(hasProblem(result, "/objects/4/positions", "required"));
}

TEST(SceneParser, MeshesOverTheVertexLimitAreRejected) {
    Limits limits;
    limits.maxMeshVertices = 2;
    ParseResult result = parse(R"({"objects": [{"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0]}]})", limits);
    EXPECT_TRUE(hasProblem(result, "/objects/0/positions", "at most 6")) << pointersOf(result);
}

TEST(SceneParser, MeshWithoutIndicesIsATriangleList) {
    ParseResult result = parse(R"({"objects": [{"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0]}]})");
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const auto& mesh = std::get<TriangleMesh>(result.scene->objects[0].shape);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(SceneParser, TransformsAreValidated) {
    ParseResult result = parse(R"({"objects": [
        {"type": "sphere", "transform": {"scale": [1, 0, 1]}},
        {"type": "sphere", "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]}},
        {"type": "sphere", "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]}},
        {"type": "sphere", "transform": {"matrix": [1,0,0], "translate": [1, 2, 3]}}]})");
    EXPECT_TRUE(hasProblem(result, "/objects/0/transform/scale", "zero")) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/objects/1/transform/matrix", "affine"));
    EXPECT_TRUE(hasProblem(result, "/objects/2/transform/matrix", "invertible"));
    EXPECT_TRUE(hasProblem(result, "/objects/3/transform/translate", "cannot be given with matrix"));
    EXPECT_TRUE(hasProblem(result, "/objects/3/transform/matrix", "16 numbers"));
}

TEST(SceneParser, TransformMatrixIsReadRowByRow) {
    ParseResult result = parse(R"({"objects": [{"type": "sphere",
        "transform": {"matrix": [1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1]}}]})");
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const glm::dvec4 moved = result.scene->objects[0].worldFromObject * glm::dvec4(0, 0, 0, 1);
    EXPECT_EQ(moved, glm::dvec4(5, 6, 7, 1));
}

TEST(SceneParser, TranslateRotateScaleCompose) {
    ParseResult result = parse(R"({"objects": [{"type": "sphere",
        "transform": {"translate": [1, 0, 0], "rotate": [0, 0, 90], "scale": 2}}]})");
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    // x̂ scaled by 2 → (2,0,0), turned 90° about z → (0,2,0), moved by +x → (1,2,0).
    const glm::dvec4 p = result.scene->objects[0].worldFromObject * glm::dvec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 1.0, 1e-12);
    EXPECT_NEAR(p.y, 2.0, 1e-12);
    EXPECT_NEAR(p.z, 0.0, 1e-12);
}

TEST(SceneParser, ExrIsAlwaysLinear) {
    ParseResult result = parse(R"({"objects": [], "image": {"format": "exr", "encoding": "srgb"}})");
    EXPECT_TRUE(hasProblem(result, "/image/encoding", "linear")) << pointersOf(result);
}

TEST(SceneParser, TessellationIsAutoOrALevel) {
    ParseResult good = parse(R"({"objects": [{"type": "sphere", "tessellation": 12}],
        "render": {"tessellation": "auto"}})");
    ASSERT_TRUE(good.ok()) << pointersOf(good);
    EXPECT_EQ(good.scene->objects[0].tessellation, std::optional<TessellationLevel>(12));
    ParseResult bad = parse(R"({"objects": [{"type": "sphere", "tessellation": 0}],
        "render": {"tessellation": "fine"}})");
    EXPECT_TRUE(hasProblem(bad, "/objects/0/tessellation", "auto")) << pointersOf(bad);
    EXPECT_TRUE(hasProblem(bad, "/render/tessellation", "auto"));
}

TEST(SceneParser, ProblemsAreCappedAndTheCapIsReported) {
    Limits limits;
    limits.maxErrors = 3;
    ParseResult result = parse(R"({"a": 1, "b": 2, "c": 3, "d": 4, "e": 5, "objects": []})", limits);
    EXPECT_EQ(result.problems.size(), 3u);
    EXPECT_TRUE(result.problemsTruncated);
}

TEST(SceneParser, EveryProblemIsCollectedNotJustTheFirst) {
    ParseResult result = parse(R"({"objects": [{"type": "sphere", "radius": -1},
                                               {"type": "box", "size": [1, 0, 1]}],
                                   "camera": {"fov_y": -3}})");
    EXPECT_EQ(result.problems.size(), 3u) << pointersOf(result);
    EXPECT_TRUE(hasProblem(result, "/objects/1/size/1", "> 0"));
}

}  // namespace
}  // namespace phongd

namespace phongd {
namespace {

TEST(SceneParserReference, ReferenceIsAWholeSceneMethod) {
    ParseResult good = parseScene(R"({"objects": [{"type": "sphere"}],
        "render": {"shading": "reference", "reference_samples": 4}})", Limits{});
    ASSERT_TRUE(good.ok()) << test::pointersOf(good);
    EXPECT_EQ(good.scene->render.shading, ShadingMethod::Reference);
    EXPECT_EQ(good.scene->render.referenceSamples, 4);

    ParseResult perObject = parseScene(R"({"objects": [{"type": "sphere", "shading": "reference"}],
        "render": {"reference_samples": 17}})", Limits{});
    ASSERT_FALSE(perObject.ok());
    const std::string pointers = test::pointersOf(perObject);
    EXPECT_NE(pointers.find("/objects/0/shading (\"reference\" renders the whole scene"), std::string::npos) << pointers;
    EXPECT_NE(pointers.find("/render/reference_samples ("), std::string::npos) << pointers;
}

}  // namespace
}  // namespace phongd

namespace phongd {
namespace {

bool problemAt(const ParseResult& result, const std::string& pointer, const std::string& words) {
    for (const FieldProblem& problem : result.problems) {
        if (problem.pointer == pointer && problem.detail.find(words) != std::string::npos) return true;
    }
    return false;
}

TEST(SceneParserLights, SpotAndAreaLightsTakeTheirDefaults) {
    ParseResult result = parseScene(R"({"objects": [], "lights": [{"type": "spot"}, {"type": "area"},
        {"type": "area", "shape": "disk"}]})", Limits{});
    ASSERT_TRUE(result.ok()) << test::pointersOf(result);
    const auto& spot = std::get<SpotLight>(result.scene->lights[0]);
    EXPECT_DOUBLE_EQ(spot.cutoff, 30.0);
    EXPECT_DOUBLE_EQ(spot.exponent, 10.0);
    const auto& rect = std::get<AreaLight>(result.scene->lights[1]);
    EXPECT_EQ(rect.shape, AreaLight::Shape::Rect);
    EXPECT_FALSE(rect.samples.has_value()) << "samples default to \"auto\"";
    EXPECT_EQ(glm::cross(rect.u, rect.v), glm::dvec3(0, -1, 0));  // facing down
    EXPECT_EQ(std::get<AreaLight>(result.scene->lights[2]).shape, AreaLight::Shape::Disk);
}

TEST(SceneParserLights, SpotLightsAreValidated) {
    ParseResult result = parseScene(R"({"objects": [], "lights": [
        {"type": "spot", "cutoff": 0, "exponent": -1, "direction": [0, 0, 0]},
        {"type": "spot", "cutoff": 91, "attenuation": [0, 0, -1]},
        {"type": "spot", "cutoff": 90}]})", Limits{});
    EXPECT_TRUE(problemAt(result, "/lights/0/cutoff", "(0, 90]")) << test::pointersOf(result);
    EXPECT_TRUE(problemAt(result, "/lights/0/exponent", ">= 0"));
    EXPECT_TRUE(problemAt(result, "/lights/0/direction", "zero"));
    EXPECT_TRUE(problemAt(result, "/lights/1/cutoff", "(0, 90]"));
    EXPECT_TRUE(problemAt(result, "/lights/1/attenuation/2", ">= 0"));
    EXPECT_EQ(result.problems.size(), 5u);  // 90° itself is allowed
}

TEST(SceneParserLights, AreaLightsAreValidated) {
    Limits limits;
    limits.maxAreaLightSamples = 64;
    limits.maxAreaSamplesTotal = 100;
    ParseResult result = parseScene(R"({"objects": [], "lights": [
        {"type": "area", "shape": "rect", "u": [1, 0, 0], "v": [2, 0, 0], "samples": 65},
        {"type": "area", "shape": "disk", "normal": [0, 0, 0], "radius": 0, "u": [1, 0, 0]},
        {"type": "area", "shape": "hexagon"},
        {"type": "area", "samples": 60}, {"type": "area", "samples": 50}]})", limits);
    EXPECT_TRUE(problemAt(result, "/lights/0/v", "not parallel")) << test::pointersOf(result);
    EXPECT_TRUE(problemAt(result, "/lights/0/samples", "[1, 64]"));
    EXPECT_TRUE(problemAt(result, "/lights/1/normal", "zero"));
    EXPECT_TRUE(problemAt(result, "/lights/1/radius", "> 0"));
    EXPECT_TRUE(problemAt(result, "/lights/1/u", "unknown field"));  // a disk has no edges
    EXPECT_TRUE(problemAt(result, "/lights/2/shape", "\"disk\""));
    EXPECT_TRUE(problemAt(result, "/lights/4/samples", "at most 100 samples in all"));
}

}  // namespace
}  // namespace phongd

namespace phongd {
namespace {

// A number too large for a double is malformed JSON, like any other: 400 with
// its position, not an exception escaping the parser (nlohmann's out_of_range).
TEST(SceneParser, NumberOverflowIsMalformedWithItsPosition) {
    const std::string huge = "1" + std::string(309, '0');  // 310 digits: past every integer and DBL_MAX
    for (const std::string& literal : {std::string("1e400"), std::string("-2.5e999"), huge}) {
        const std::string text = R"({"objects": [{"type": "sphere", "radius": )" + literal + "}]}";
        ParseResult result = parseScene(text, Limits{});
        ASSERT_TRUE(result.syntax.has_value()) << literal;
        EXPECT_NE(result.syntax->message.find("number overflow"), std::string::npos) << result.syntax->message;
        const std::size_t start = text.find(literal);
        EXPECT_GE(result.syntax->byte, start) << literal;
        EXPECT_LE(result.syntax->byte, start + literal.size()) << literal;
        EXPECT_EQ(result.syntax->line, 1u);
    }
}

TEST(SceneParser, MeshIndexPastThirtyTwoBitsIsRejectedNotWrapped) {
    ParseResult result = parseScene(R"({"objects": [{"type": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                                                  "indices": [0, 1, 4294967296]}]})",
                                    Limits{});
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.problems.size(), 1u) << test::pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer, "/objects/0/indices/2");
    EXPECT_EQ(result.problems[0].detail, "must be an integer in [0, 4294967295]");
    // The largest index that fits is still checked against the vertex count.
    ParseResult fits = parseScene(R"({"objects": [{"type": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                                                "indices": [0, 1, 4294967295]}]})",
                                  Limits{});
    ASSERT_EQ(fits.problems.size(), 1u) << test::pointersOf(fits);
    EXPECT_EQ(fits.problems[0].pointer, "/objects/0/indices/2");
    EXPECT_NE(fits.problems[0].detail.find("vertex count"), std::string::npos);
}

TEST(SceneParser, MatrixEntriesMustBeFiniteAsFloats) {
    ParseResult result = parseScene(R"({"objects": [{"type": "sphere", "transform":
        {"matrix": [1e308, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}}]})",
                                    Limits{});
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.problems.size(), 1u) << test::pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer, "/objects/0/transform/matrix/0");
    EXPECT_EQ(result.problems[0].detail, "must be finite as a 32-bit float");
}

TEST(SceneParser, NumbersThatVanishAsFloatsAreRejected) {
    // > 0 as a double, 0 as a float: the reference once divided by it.
    ParseResult result = parseScene(R"({"objects": [{"type": "torus", "minor_radius": 1e-300}]})", Limits{});
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.problems.size(), 1u) << test::pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer, "/objects/0/minor_radius");
    EXPECT_TRUE(parseScene(R"({"objects": [{"type": "sphere", "center": [0, 0, 0]}]})", Limits{}).ok());
}

// Long number arrays are read packed (4 bytes an element): the same values
// and the same problems, at the same pointers, as the short ones.
std::string meshWith(const std::string& positions, const std::string& indices) {
    return R"({"objects": [{"type": "mesh", "positions": [)" + positions + R"(], "indices": [)" + indices + "]}]}";
}

std::string sequence(int count, const std::function<std::string(int)>& element) {
    std::string text;
    for (int i = 0; i < count; ++i) text += (i ? "," : "") + element(i);
    return text;
}

TEST(SceneParser, LongNumberArraysReadAsShortOnesDo) {
    const std::string positions = sequence(30, [](int i) { return std::to_string(i % 3 == 0 ? -i : i) + ".25"; });
    const std::string indices = sequence(27, [](int i) { return std::to_string(i % 10); });
    ParseResult result = parseScene(meshWith(positions, indices), Limits{});
    ASSERT_TRUE(result.ok()) << test::pointersOf(result);
    const auto& mesh = std::get<TriangleMesh>(result.scene->objects[0].shape);
    ASSERT_EQ(mesh.positions.size(), 30u);
    EXPECT_FLOAT_EQ(mesh.positions[0], 0.25f);
    EXPECT_FLOAT_EQ(mesh.positions[3], -3.25f);
    EXPECT_FLOAT_EQ(mesh.positions[29], 29.25f);
    ASSERT_EQ(mesh.indices.size(), 27u);
    EXPECT_EQ(mesh.indices[26], 6u);
}

TEST(SceneParser, LongNumberArraysReportTheirBadElements) {
    const std::string positions =
        sequence(30, [](int i) { return i == 17 ? std::string("1e39") : std::to_string(i); });
    const std::string indices = sequence(27, [](int i) {
        return i == 20 ? std::string("3.0") : i == 22 ? std::string("-1") : std::to_string(i % 10);
    });
    ParseResult result = parseScene(meshWith(positions, indices), Limits{});
    ASSERT_FALSE(result.ok());
    const std::string pointers = test::pointersOf(result);
    EXPECT_NE(pointers.find("/objects/0/positions/17 (must be finite as a 32-bit float)"), std::string::npos) << pointers;
    EXPECT_NE(pointers.find("/objects/0/indices/20 (must be an integer"), std::string::npos) << pointers;
    EXPECT_NE(pointers.find("/objects/0/indices/22 (must be an integer"), std::string::npos) << pointers;
    // An index past 32 bits in a long array is refused, not wrapped.
    const std::string wide = sequence(27, [](int i) { return i == 18 ? std::string("4294967296") : std::to_string(i % 10); });
    ParseResult wrapped = parseScene(meshWith(sequence(30, [](int i) { return std::to_string(i); }), wide), Limits{});
    ASSERT_FALSE(wrapped.ok());
    EXPECT_NE(test::pointersOf(wrapped).find("/objects/0/indices/18"), std::string::npos) << test::pointersOf(wrapped);
}

TEST(SceneParser, ADocumentFarLargerInMemoryThanAnySceneStopsEarly) {
    // 2 MiB of empty objects: some 36 times that as a plain DOM.
    std::string text = R"({"objects": [{"type": "sphere"}], "x": [)";
    for (int i = 0; i < 700000; ++i) text += i ? ",{}" : "{}";
    text += "]}";
    ParseResult result = parseScene(text, Limits{});
    ASSERT_FALSE(result.ok());
    EXPECT_FALSE(result.syntax.has_value());
    ASSERT_EQ(result.problems.size(), 1u) << test::pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer.rfind("/x/", 0), 0u) << result.problems[0].pointer;
    EXPECT_NE(result.problems[0].detail.find("larger in memory"), std::string::npos);
}

}  // namespace
}  // namespace phongd

namespace phongd {
namespace {

// "auto" where the planner decides: the scene's and an object's method, an
// area light's samples; anything else there is a problem at its pointer.
TEST(SceneParserAuto, AutoIsAcceptedWhereThePlannerDecides) {
    const ParseResult result = parseScene(R"({
        "lights": [{"type": "area", "samples": "auto"}, {"type": "area", "samples": 8}],
        "objects": [{"type": "sphere", "shading": "auto"}, {"type": "box", "shading": "gouraud"}],
        "render": {"shading": "auto"}})", Limits{});
    ASSERT_TRUE(result.ok()) << test::pointersOf(result);
    EXPECT_EQ(result.scene->render.shading, ShadingMethod::Auto);
    EXPECT_EQ(result.scene->objects[0].shading, ShadingMethod::Auto);
    EXPECT_EQ(result.scene->objects[1].shading, ShadingMethod::Gouraud);
    EXPECT_FALSE(std::get<AreaLight>(result.scene->lights[0]).samples.has_value());
    EXPECT_EQ(std::get<AreaLight>(result.scene->lights[1]).samples, 8);
}

TEST(SceneParserAuto, AnythingElseIsAProblemAtItsPointer) {
    const ParseResult result = parseScene(R"({
        "lights": [{"type": "area", "samples": "automatic"}],
        "objects": [{"type": "sphere", "shading": "fastest"}]})", Limits{});
    const std::string pointers = test::pointersOf(result);
    EXPECT_NE(pointers.find("/lights/0/samples ("), std::string::npos) << pointers;
    EXPECT_NE(pointers.find("/objects/0/shading ("), std::string::npos) << pointers;
}

// Four lights at 256 fill the shaders' 1024 points: an "auto" light beside
// them would have none left, so the scene is refused at its samples.
TEST(SceneParserAuto, AnAutoAreaLightNeedsAPointLeft) {
    const ParseResult result = parseScene(R"({
        "lights": [{"type": "area", "samples": 256}, {"type": "area", "samples": 256},
                   {"type": "area", "samples": 256}, {"type": "area", "samples": 256},
                   {"type": "area"}],
        "objects": [{"type": "sphere"}]})", Limits{});
    EXPECT_NE(test::pointersOf(result).find("/lights/4/samples ("), std::string::npos) << test::pointersOf(result);
}

TEST(SceneParser, AKeyGivenTwiceIsRefusedAtItsPointer) {
    // In an object inside arrays: the pointer names the element being read.
    ParseResult result = parseScene(R"({"objects": [{"type": "sphere"}, {"type": "box", "size": 1, "size": 2}]})",
                                    Limits{});
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.problems.size(), 1u) << test::pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer, "/objects/1/size");
    EXPECT_NE(result.problems[0].detail.find("twice"), std::string::npos);
    // At the root; and an unknown key given twice is refused the same way.
    EXPECT_EQ(test::pointersOf(parseScene(R"({"render": {}, "render": {}})", Limits{})),
              "/render (is given twice in the same object)\n");
    EXPECT_FALSE(parseScene(R"({"objects": [], "zz": 1, "zz": 1})", Limits{}).ok());
    // The same key in two objects is no repeat.
    EXPECT_TRUE(parseScene(R"({"objects": [{"type": "sphere", "radius": 1}, {"type": "sphere", "radius": 2}]})",
                           Limits{}).ok());
}

TEST(SceneParser, TheMemoryBudgetNamesTheElementItStoppedIn) {
    // Past the budget inside the 3rd member of an array of arrays.
    std::string text = R"({"objects": [{"type": "sphere"}], "x": [[1], [2], [)";
    for (int i = 0; i < 900000; ++i) text += i ? ",{}" : "{}";
    text += "]]}";
    ParseResult result = parseScene(text, Limits{});
    ASSERT_EQ(result.problems.size(), 1u) << test::pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer.rfind("/x/2/", 0), 0u) << result.problems[0].pointer;
}

TEST(SceneParser, APositionsArrayOfArraysIsToldTheArrayIsFlat) {
    ParseResult result = parseScene(R"({"objects": [{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}]})",
                                    Limits{});
    ASSERT_FALSE(result.ok());
    ASSERT_FALSE(result.problems.empty());
    EXPECT_EQ(result.problems[0].pointer, "/objects/0/positions/0");
    EXPECT_NE(result.problems[0].detail.find("flat"), std::string::npos) << result.problems[0].detail;
    EXPECT_EQ(result.problems[0].detail.find("32-bit float"), std::string::npos) << result.problems[0].detail;
}

TEST(SceneParser, AMatrixBesideTranslateIsOneProblemAtTheFieldBesideIt) {
    ParseResult result = parseScene(R"({"objects": [{"type": "sphere", "transform": {
        "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "translate": [1, 0, 0]}}]})",
                                    Limits{});
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.problems.size(), 1u) << test::pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer, "/objects/0/transform/translate");
    EXPECT_NE(result.problems[0].detail.find("cannot be given with matrix"), std::string::npos);
}

}  // namespace
}  // namespace phongd
