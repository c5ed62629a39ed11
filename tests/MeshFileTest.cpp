// Mesh objects read from files: glTF (.glb, .gltf with data: URIs) and OBJ
// (with its MTL). What they give, how node transforms and materials map, and
// every class of bad input, each with the JSON Pointer of its field.
#include "MeshFileWriters.h"
#include "SceneParser.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <functional>
#include <string>

namespace phongd {
namespace {

using test::gltfModel;
using test::jsonString;
using test::MeshGeometry;
using test::pointersOf;
using test::unitCube;

std::string gltfScene(const std::string& bytes, const std::string& extra = "") {
    return R"({"objects": [{"type": "mesh", "gltf": ")" + encodeBase64(bytes) + "\"" + extra + "}]}";
}

std::string objScene(const std::string& obj, const std::string& extra = "") {
    return R"({"objects": [{"type": "mesh", "obj": )" + jsonString(obj) + extra + "}]}";
}

const TriangleMesh& meshOf(const ParseResult& result) { return std::get<TriangleMesh>(result.scene->objects[0].shape); }

glm::dvec3 centroid(const TriangleMesh& mesh) {
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < mesh.positions.size(); i += 3) {
        sum += glm::dvec3(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
    }
    return sum / double(mesh.positions.size() / 3);
}

TEST(MeshFiles, GlbAndGltfGiveTheFilesTriangles) {
    const MeshGeometry cube = unitCube();
    for (const std::string& file : {test::glbOf(gltfModel(cube)), test::gltfTextOf(gltfModel(cube))}) {
        const ParseResult result = parseScene(gltfScene(file), Limits{});
        ASSERT_TRUE(result.ok()) << pointersOf(result);
        const TriangleMesh& mesh = meshOf(result);
        EXPECT_EQ(mesh.positions, cube.positions);
        EXPECT_EQ(mesh.indices, cube.indices);
        EXPECT_TRUE(mesh.normals.empty()) << "no NORMAL: computed downstream, as for an inline mesh";
    }
    EXPECT_EQ(test::glbOf(gltfModel(cube)).substr(0, 4), "glTF");
    EXPECT_NE(test::gltfTextOf(gltfModel(cube)).find("data:application/octet-stream;base64,"), std::string::npos);
}

TEST(MeshFiles, NodeTranslationMovesTheMesh) {
    tinygltf::Node node;
    node.translation = {1.0, 2.0, -3.0};
    const ParseResult result = parseScene(gltfScene(test::glbOf(gltfModel(unitCube(), node))), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const glm::dvec3 c = centroid(meshOf(result));
    EXPECT_NEAR(c.x, 1.0, 1e-6);
    EXPECT_NEAR(c.y, 2.0, 1e-6);
    EXPECT_NEAR(c.z, -3.0, 1e-6);
}

TEST(MeshFiles, NodeRotationScaleAndMatrixAreApplied) {
    // 90° about z takes +x to +y; a scale of 2 doubles it.
    tinygltf::Node trs;
    trs.rotation = {0.0, 0.0, std::sqrt(0.5), std::sqrt(0.5)};
    trs.scale = {2.0, 2.0, 2.0};
    MeshGeometry triangle{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {}, {0, 1, 2}};
    ParseResult result = parseScene(gltfScene(test::glbOf(gltfModel(triangle, trs))), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_NEAR(meshOf(result).positions[0], 0.0f, 1e-6f);
    EXPECT_NEAR(meshOf(result).positions[1], 2.0f, 1e-6f);

    // The same as a column-major matrix, with a translation in its last column.
    tinygltf::Node matrix;
    matrix.matrix = {0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 5, 0, 0, 1};
    result = parseScene(gltfScene(test::glbOf(gltfModel(triangle, matrix))), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_NEAR(meshOf(result).positions[0], 5.0f, 1e-6f);
    EXPECT_NEAR(meshOf(result).positions[1], 2.0f, 1e-6f);
}

TEST(MeshFiles, ParentTransformsComposeOverTheirChildren) {
    tinygltf::Node child;
    child.scale = {2.0, 2.0, 2.0};
    tinygltf::Model model = gltfModel(unitCube(), child);
    tinygltf::Node parent;
    parent.translation = {0.0, 10.0, 0.0};
    parent.children = {0};
    model.nodes.push_back(parent);
    model.scenes[0].nodes = {1};
    const ParseResult result = parseScene(gltfScene(test::glbOf(model)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_NEAR(centroid(meshOf(result)).y, 10.0, 1e-6);
    EXPECT_FLOAT_EQ(meshOf(result).positions[0], -1.0f) << "scaled by the child, then moved by the parent";
}

TEST(MeshFiles, AMirroringNodeKeepsTheFrontFaces) {
    tinygltf::Node mirror;
    mirror.scale = {-1.0, 1.0, 1.0};
    MeshGeometry triangle{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 1, 0, 0, 1, 0, 0, 1}, {0, 1, 2}};
    const ParseResult result = parseScene(gltfScene(test::glbOf(gltfModel(triangle, mirror))), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const TriangleMesh& mesh = meshOf(result);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 2, 1}));
    // Normals go through the inverse transpose: a z normal stays z.
    EXPECT_FLOAT_EQ(mesh.normals[2], 1.0f);
}

// A node that scales unevenly turns a face's normal: the normal of the
// triangle (1,0,0), (0,1,0), (0,0,1) is (1,1,1)/√3; scaled [2, 1, 1] the
// triangle lies in x/2 + y + z = 1, whose normal is (1,2,2)/3. The given
// normals must come out as the normal of the triangle as placed (M⁻ᵀ·n), not
// as M·n ∝ (2,1,1).
TEST(MeshFiles, AnUnevenScaleTurnsTheNormalsByTheInverseTranspose) {
    tinygltf::Node stretch;
    stretch.scale = {2.0, 1.0, 1.0};
    const float n = float(1.0 / std::sqrt(3.0));
    MeshGeometry triangle{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {n, n, n, n, n, n, n, n, n}, {0, 1, 2}};
    const ParseResult result = parseScene(gltfScene(test::glbOf(gltfModel(triangle, stretch))), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const TriangleMesh& mesh = meshOf(result);
    ASSERT_EQ(mesh.normals.size(), 9u);
    // The analytic normal, and the one of the triangle as the file placed it.
    const glm::dvec3 analytic = glm::dvec3(1.0, 2.0, 2.0) / 3.0;
    auto position = [&](int i) {
        return glm::dvec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
    };
    const glm::dvec3 placed = glm::normalize(glm::cross(position(1) - position(0), position(2) - position(0)));
    EXPECT_NEAR(glm::dot(placed, analytic), 1.0, 1e-6) << "the positions are scaled as the file says";
    for (int v = 0; v < 3; ++v) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(mesh.normals[3 * v + c], analytic[c], 1e-6) << "vertex " << v << ", component " << c;
        }
    }
}

TEST(MeshFiles, StripsAndFansAreCutIntoTriangles) {
    MeshGeometry square{{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {}, {0, 1, 2, 3}};
    tinygltf::Model strip = gltfModel(square);
    strip.meshes[0].primitives[0].mode = TINYGLTF_MODE_TRIANGLE_STRIP;
    ParseResult result = parseScene(gltfScene(test::glbOf(strip)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(meshOf(result).indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2}));

    tinygltf::Model fan = gltfModel(square);
    fan.meshes[0].primitives[0].mode = TINYGLTF_MODE_TRIANGLE_FAN;
    result = parseScene(gltfScene(test::glbOf(fan)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(meshOf(result).indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));
}

TEST(MeshFiles, PointsAndLinesAreSkippedButNotAlone) {
    tinygltf::Model model = gltfModel(unitCube());
    tinygltf::Primitive lines = model.meshes[0].primitives[0];
    lines.mode = TINYGLTF_MODE_LINE;
    model.meshes[0].primitives.push_back(lines);
    ParseResult result = parseScene(gltfScene(test::glbOf(model)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(meshOf(result).indices.size(), 36u);

    model.meshes[0].primitives.erase(model.meshes[0].primitives.begin());
    result = parseScene(gltfScene(test::glbOf(model)), Limits{});
    ASSERT_EQ(result.problems.size(), 1u) << pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer, "/objects/0/gltf");
    EXPECT_NE(result.problems[0].detail.find("no triangles"), std::string::npos);
}

TEST(MeshFiles, BaseColorFactorIsTheColourAndTheSceneOverridesIt) {
    const std::string glb = test::glbOf(gltfModel(unitCube(), {}, std::vector<double>{0.8, 0.4, 0.2, 1.0}));
    ParseResult result = parseScene(gltfScene(glb), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(result.scene->objects[0].material.color, glm::dvec3(0.8, 0.4, 0.2));
    // glTF's metallicFactor defaults to 1: a metal, with no diffuse term (tests/MeshPartsTest.cpp).
    EXPECT_DOUBLE_EQ(result.scene->objects[0].material.kd, 0.0);

    result = parseScene(gltfScene(glb, R"(, "material": {"ks": 0.1})"), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(result.scene->objects[0].material.color, glm::dvec3(0.8, 0.4, 0.2)) << "kept: not overridden";
    EXPECT_DOUBLE_EQ(result.scene->objects[0].material.ks, 0.1);
    result = parseScene(gltfScene(glb, R"(, "material": {"color": 1})"), Limits{});
    EXPECT_EQ(result.scene->objects[0].material.color, glm::dvec3(1.0));
}

TEST(MeshFiles, ObjGivesItsFacesZeroBased) {
    // With vn, so that each file position is one vertex (without, a cube's
    // corners split at its hard edges: CreasedNormalsTest).
    MeshGeometry cube = unitCube();
    for (std::size_t i = 0; i < cube.positions.size(); ++i) cube.normals.push_back(cube.positions[i] * 2.0f);
    const ParseResult result = parseScene(objScene(test::objOf(cube)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const TriangleMesh& mesh = meshOf(result);
    EXPECT_EQ(mesh.positions.size(), cube.positions.size());
    ASSERT_EQ(mesh.indices.size(), cube.indices.size());
    for (std::size_t k = 0; k < cube.indices.size(); ++k) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(mesh.positions[3 * mesh.indices[k] + c], cube.positions[3 * cube.indices[k] + c]) << "corner " << k;
            EXPECT_EQ(mesh.normals[3 * mesh.indices[k] + c], cube.normals[3 * cube.indices[k] + c]) << "corner " << k;
        }
    }
}

TEST(MeshFiles, ObjNormalsMakeOneVertexPerPositionAndNormalPair) {
    // Two triangles sharing an edge, each with its own face normal: 6 vertices.
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nvn 0 0 1\nvn 0 0.6 0.8\n"
                            "f 1//1 2//1 3//1\nf 2//2 4//2 3//2\n";
    const ParseResult result = parseScene(objScene(obj), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(meshOf(result).positions.size(), 18u);
    EXPECT_EQ(meshOf(result).normals.size(), 18u);
    EXPECT_FLOAT_EQ(meshOf(result).normals[17], 0.8f);
}

TEST(MeshFiles, ObjPolygonsAreCutIntoTriangles) {
    const ParseResult result = parseScene(objScene("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(meshOf(result).indices.size(), 6u);
}

TEST(MeshFiles, MtlColoursSplitIntoCoefficientAndColour) {
    const std::string mtl = "newmtl clay\nKa 0.2 0.1 0.05\nKd 0.8 0.4 0.2\nKs 0.5 0.5 0.25\nNs 20\n";
    ParseResult result = parseScene(objScene(test::objOf(unitCube(), "clay"), ", \"mtl\": " + jsonString(mtl)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const Material& m = result.scene->objects[0].material;
    EXPECT_NEAR(m.kd, 0.8, 1e-6);
    EXPECT_NEAR(m.color.y, 0.5, 1e-6);
    EXPECT_NEAR(m.color.z, 0.25, 1e-6);
    EXPECT_NEAR(m.ks, 0.5, 1e-6);
    EXPECT_NEAR(m.specularColor.z, 0.5, 1e-6);
    EXPECT_NEAR(m.ka, 0.2, 1e-6);
    EXPECT_NEAR(m.shininess, 20.0, 1e-4);

    result = parseScene(objScene(test::objOf(unitCube(), "clay"), ", \"mtl\": " + jsonString(mtl) +
                                                                      R"(, "material": {"kd": 0.3})"),
                        Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_DOUBLE_EQ(result.scene->objects[0].material.kd, 0.3);
    EXPECT_NEAR(result.scene->objects[0].material.ks, 0.5, 1e-6);

    // Without an mtl, the OBJ's usemtl names nothing: phongd's defaults.
    result = parseScene(objScene(test::objOf(unitCube(), "clay")), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_DOUBLE_EQ(result.scene->objects[0].material.kd, 0.7);
}

// --- Bad input: each case, its pointer, and words of its detail ------------

struct BadInput {
    const char* name;
    std::function<std::string()> scene;
    const char* pointer;
    const char* words;
    std::function<void(Limits&)> limits = nullptr;
};

std::string glbWith(const std::function<void(tinygltf::Model&)>& edit, const MeshGeometry& geometry = unitCube()) {
    tinygltf::Model model = gltfModel(geometry);
    edit(model);
    return gltfScene(test::glbOf(model));
}

std::string nested(int depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

const BadInput kBadInputs[] = {
    {"GltfNotAString", [] { return std::string(R"({"objects": [{"type": "mesh", "gltf": 7}]})"); },
     "/objects/0/gltf", "must be a string"},
    {"GltfNotBase64", [] { return std::string(R"({"objects": [{"type": "mesh", "gltf": "Z2x$VEY="}]})"); },
     "/objects/0/gltf", "base64"},
    {"GltfNeitherGlbNorJson", [] { return gltfScene("PK\x03\x04 a zip file"); }, "/objects/0/gltf",
     "neither a .glb"},
    {"GlbTruncated", [] { return gltfScene(test::glbOf(gltfModel(unitCube())).substr(0, 60)); }, "/objects/0/gltf",
     "first chunk is not JSON within the file"},
    {"GlbBinChunkCut",
     [] {
         const std::string glb = test::glbOf(gltfModel(unitCube()));
         return gltfScene(glb.substr(0, glb.size() - 40));
     },
     "/objects/0/gltf", "not a glTF 2.0 asset"},
    {"GltfCorruptJson", [] { return gltfScene(R"({"asset": {"version": "2.0"}, "nodes": [)"); }, "/objects/0/gltf",
     "is not valid JSON"},
    {"GltfNoVersion", [] { return gltfScene(R"({"nodes": []})"); }, "/objects/0/gltf", "not a glTF 2.0 asset"},
    {"AccessorThatDoesNotExist",
     [] { return glbWith([](tinygltf::Model& m) { m.meshes[0].primitives[0].attributes["POSITION"] = 7; }); },
     "/objects/0/gltf", "accessor 7 does not exist"},
    {"AccessorPastItsBufferView", [] { return glbWith([](tinygltf::Model& m) { m.accessors[0].count = 1000; }); },
     "/objects/0/gltf", "reads past the end of bufferViews[0]"},
    {"BufferViewPastItsBuffer", [] { return glbWith([](tinygltf::Model& m) { m.bufferViews[1].byteLength = 4096; }); },
     "/objects/0/gltf", "past the end of buffers[0]"},
    {"IndexPastTheVertices",
     [] {
         MeshGeometry triangle{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {}, {0, 1, 99}};
         return gltfScene(test::glbOf(gltfModel(triangle)));
     },
     "/objects/0/gltf", "element 2 is 99, past the primitive's 3 vertices"},
    {"PositionNotVec3", [] { return glbWith([](tinygltf::Model& m) { m.accessors[0].type = TINYGLTF_TYPE_VEC2; }); },
     "/objects/0/gltf", "must be VEC3"},
    {"SparseAccessor", [] { return glbWith([](tinygltf::Model& m) { m.accessors[0].sparse.isSparse = true; m.accessors[0].sparse.count = 1; }); },
     "/objects/0/gltf", "sparse"},
    {"GltfVerticesOverTheLimit", [] { return gltfScene(test::glbOf(gltfModel(unitCube()))); }, "/objects/0/gltf",
     "has 8 elements: a mesh may have at most 4 vertices", [](Limits& l) { l.maxMeshVertices = 4; }},
    {"GltfTrianglesOverTheLimit", [] { return gltfScene(test::glbOf(gltfModel(unitCube()))); }, "/objects/0/gltf",
     "has 36 elements: a scene may have at most 10 triangles", [](Limits& l) { l.maxTriangles = 10; }},
    {"GltfVerticesOverTheLimitInAll",
     [] {
         return glbWith([](tinygltf::Model& m) {
             tinygltf::Node second;
             second.mesh = 0;
             m.nodes.push_back(second);
             m.scenes[0].nodes.push_back(1);
         });
     },
     "/objects/0/gltf", "its default scene holds more than 10 vertices", [](Limits& l) { l.maxMeshVertices = 10; }},
    {"GltfHugeAccessorCount", [] { return glbWith([](tinygltf::Model& m) { m.accessors[0].count = 4000000000u; }); },
     "/objects/0/gltf", "has 4000000000 elements: a mesh may have at most 1000000 vertices"},
    {"ExternalBuffer",
     [] {
         return gltfScene(R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "/etc/passwd", "byteLength": 12}]})");
     },
     "/objects/0/gltf", "buffers[0].uri \"/etc/passwd\" is an absolute path"},
    {"RequiredExtension",
     [] { return glbWith([](tinygltf::Model& m) { m.extensionsRequired = {"KHR_draco_mesh_compression"}; }); },
     "/objects/0/gltf", "requires the extension KHR_draco_mesh_compression"},
    {"NodeCycle", [] { return glbWith([](tinygltf::Model& m) { m.nodes[0].children = {0}; }); }, "/objects/0/gltf",
     "reached twice"},
    {"SingularNode", [] { return glbWith([](tinygltf::Model& m) { m.nodes[0].scale = {1, 0, 1}; }); },
     "/objects/0/gltf", "singular"},
    {"GltfNestedTooDeep",
     [] { return gltfScene(R"({"asset": {"version": "2.0"}, "extras": )" + nested(100) + "}"); }, "/objects/0/gltf",
     "nests deeper than 64 levels"},
    {"GltfDescriptionTooLarge",
     [] {
         std::string materials;
         for (int i = 0; i < 40000; ++i) materials += i ? ",{}" : "{}";
         return gltfScene(R"({"asset": {"version": "2.0"}, "materials": [)" + materials + "]}");
     },
     "/objects/0/gltf", "too large to read"},
    {"BaseColorOutOfRange",
     [] { return gltfScene(test::glbOf(gltfModel(unitCube(), {}, std::vector<double>{2.0, 0.0, 0.0, 1.0}))); },
     "/objects/0/gltf", "baseColorFactor must be in [0, 1]"},
    {"GltfWithInlinePositions",
     [] { return gltfScene(test::glbOf(gltfModel(unitCube())), R"(, "positions": [0, 0, 0])"); },
     "/objects/0/positions", "cannot be combined with gltf"},
    {"GltfAndObj", [] { return gltfScene(test::glbOf(gltfModel(unitCube())), R"(, "obj": "v 0 0 0")"); },
     "/objects/0/obj", "cannot be combined with gltf"},
    {"MtlWithoutObj", [] { return std::string(R"({"objects": [{"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0], "mtl": ""}]})"); },
     "/objects/0/mtl", "belongs with obj"},
    {"ObjNotAString", [] { return std::string(R"({"objects": [{"type": "mesh", "obj": ["v 0 0 0"]}]})"); },
     "/objects/0/obj", "must be a string"},
    {"ObjIndexPastTheVertices", [] { return objScene("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"); }, "/objects/0/obj",
     "uses vertex 9 of 3"},
    {"ObjNormalPastTheNormals", [] { return objScene("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//4\n"); },
     "/objects/0/obj", "uses normal 4 of 1"},
    {"ObjNoFaces", [] { return objScene("v 0 0 0\nv 1 0 0\nl 1 2\n"); }, "/objects/0/obj", "has no faces"},
    {"ObjVerticesOverTheLimit", [] { return objScene(test::objOf(unitCube())); }, "/objects/0/obj",
     "has 8 vertices: a mesh may have at most 4", [](Limits& l) { l.maxMeshVertices = 4; }},
    {"ObjTrianglesOverTheLimit", [] { return objScene("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 1 2 3 1 2 3 1 2 3\n"); },
     "/objects/0/obj", "has faces of 10 triangles: a scene may have at most 8", [](Limits& l) { l.maxTriangles = 8; }},
    {"MtlWithoutMtllib", [] { return objScene(test::objOf(unitCube()), R"(, "mtl": "newmtl a\nKd 1 1 1\n")"); },
     "/objects/0/mtl", "names no material library"},
    {"MtlColourOutOfRange",
     [] { return objScene(test::objOf(unitCube(), "hot"), R"(, "mtl": "newmtl hot\nKd 2 0.5 0.5\n")"); },
     "/objects/0/mtl", "material \"hot\"'s Kd must be in [0, 1]"},
};

class MeshFileBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(MeshFileBadInput, IsAProblemAtItsField) {
    Limits limits;
    if (GetParam().limits) GetParam().limits(limits);
    const ParseResult result = parseScene(GetParam().scene(), limits);
    ASSERT_FALSE(result.ok());
    ASSERT_FALSE(result.syntax.has_value()) << result.syntax->message;
    ASSERT_EQ(result.problems.size(), 1u) << pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer, GetParam().pointer);
    EXPECT_NE(result.problems[0].detail.find(GetParam().words), std::string::npos) << result.problems[0].detail;
}

INSTANTIATE_TEST_SUITE_P(Cases, MeshFileBadInput, testing::ValuesIn(kBadInputs),
                         [](const testing::TestParamInfo<BadInput>& p) { return p.param.name; });

TEST(Base64, RoundTripsAndRefusesWhatIsNotStrict) {
    const std::string bytes("\x00\xff\x10glTF\x01", 8);
    for (std::size_t n = 0; n <= bytes.size(); ++n) {
        const std::string part = bytes.substr(0, n);
        EXPECT_EQ(decodeBase64(encodeBase64(part)), part) << n;
    }
    EXPECT_EQ(decodeBase64("Z2xURg"), std::string("glTF")) << "padding is optional";
    EXPECT_FALSE(decodeBase64("Z2xU Rg==").has_value());
    EXPECT_FALSE(decodeBase64("Z=xURg==").has_value());
    EXPECT_FALSE(decodeBase64("Z").has_value());
}

}  // namespace
}  // namespace phongd
