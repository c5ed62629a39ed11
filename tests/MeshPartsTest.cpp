// Materials per part: each glTF primitive and each OBJ usemtl group keeps its
// own material, mapped as docs/scene-format.md says; a scene's "material"
// overrides the fields it gives in every part.
#include "ErrorModel.h"
#include "MeshFileWriters.h"
#include "ObjectMaterials.h"
#include "SceneDigest.h"
#include "SceneParser.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <string>

namespace phongd {
namespace {

using test::jsonString;
using test::pointersOf;

std::string gltfPartsScene(const std::string& bytes, const std::string& extra = "") {
    return R"({"objects": [{"type": "mesh", "gltf": ")" + encodeBase64(bytes) + "\"" + extra + "}]}";
}

const TriangleMesh& partedMesh(const ParseResult& result) { return std::get<TriangleMesh>(result.scene->objects[0].shape); }

// The unit cube's 12 triangles as two primitives of one mesh: the first four
// triangles (−z, +z) in material 0, the other eight in material 1.
tinygltf::Model twoMaterialCube(tinygltf::Material first, tinygltf::Material second) {
    tinygltf::Model model = test::gltfModel(test::unitCube(), {}, std::vector<double>{1, 1, 1, 1});
    tinygltf::Primitive whole = model.meshes[0].primitives[0];
    const tinygltf::Accessor all = model.accessors[std::size_t(whole.indices)];
    // Two index accessors over the same buffer view: 12 and 24 indices.
    tinygltf::Accessor head = all, tail = all;
    head.count = 12;
    tail.count = 24;
    tail.byteOffset = 12 * sizeof(std::uint32_t);
    model.accessors.push_back(head);
    model.accessors.push_back(tail);
    tinygltf::Primitive a = whole, b = whole;
    a.indices = int(model.accessors.size()) - 2;
    b.indices = int(model.accessors.size()) - 1;
    a.material = 0;
    b.material = 1;
    model.meshes[0].primitives = {a, b};
    model.materials = {first, second};
    return model;
}

tinygltf::Material metallicRoughness(std::vector<double> base, double metallic, double roughness) {
    tinygltf::Material material;
    material.pbrMetallicRoughness.baseColorFactor = std::move(base);
    material.pbrMetallicRoughness.metallicFactor = metallic;
    material.pbrMetallicRoughness.roughnessFactor = roughness;
    return material;
}

TEST(MeshParts, EachGltfPrimitiveKeepsItsMaterial) {
    const auto model = twoMaterialCube(metallicRoughness({0.8, 0.1, 0.1, 1}, 0.0, 0.5),
                                       metallicRoughness({0.1, 0.2, 0.9, 1}, 1.0, 0.5));
    const ParseResult result = parseScene(gltfPartsScene(test::glbOf(model)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const TriangleMesh& mesh = partedMesh(result);
    ASSERT_EQ(mesh.parts.size(), 2u);
    EXPECT_EQ(mesh.parts[0].firstTriangle, 0u);
    EXPECT_EQ(mesh.parts[0].triangleCount, 4u);
    EXPECT_EQ(mesh.parts[1].firstTriangle, 4u);
    EXPECT_EQ(mesh.parts[1].triangleCount, 8u);
    const Material& dielectric = mesh.parts[0].material;
    const Material& metal = mesh.parts[1].material;
    EXPECT_EQ(dielectric.color, glm::dvec3(0.8, 0.1, 0.1));
    EXPECT_EQ(metal.color, glm::dvec3(0.1, 0.2, 0.9));
    // Worked by hand: roughness 0.5, α = 0.25, n = 2/α² − 2 = 30; the
    // dielectric's F0 = 0.04: ks = 0.04·(30 + 8)/8 = 0.19, Os white, kd = 1.
    EXPECT_DOUBLE_EQ(dielectric.kd, 1.0);
    EXPECT_NEAR(dielectric.shininess, 30.0, 1e-9);
    EXPECT_NEAR(dielectric.ks, 0.19, 1e-9);
    EXPECT_EQ(dielectric.specularColor, glm::dvec3(1.0));
    // The metal: no diffuse term; F0 is its base colour, largest 0.9:
    // ks = min(1, 0.9·38/8) = 1, Os = base / 0.9.
    EXPECT_DOUBLE_EQ(metal.kd, 0.0);
    EXPECT_DOUBLE_EQ(metal.ks, 1.0);
    EXPECT_NEAR(metal.specularColor.x, 0.1 / 0.9, 1e-9);
    EXPECT_NEAR(metal.specularColor.z, 1.0, 1e-9);
    EXPECT_EQ(result.scene->objects[0].material.color, dielectric.color) << "the first part is the object's base";
}

TEST(MeshParts, KhrMaterialsSpecularScalesTheDielectricF0) {
    tinygltf::Material tinted = metallicRoughness({0.5, 0.5, 0.5, 1}, 0.0, 0.5);
    tinygltf::Value::Object extension;
    extension["specularFactor"] = tinygltf::Value(0.5);
    extension["specularColorFactor"] =
        tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(1.0), tinygltf::Value(0.5), tinygltf::Value(0.25)});
    tinted.extensions["KHR_materials_specular"] = tinygltf::Value(extension);
    const auto model = twoMaterialCube(tinted, metallicRoughness({1, 1, 1, 1}, 0.0, 1.0));
    const ParseResult result = parseScene(gltfPartsScene(test::glbOf(model)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const Material& m = partedMesh(result).parts[0].material;
    // F0 = 0.04·[1, 0.5, 0.25]·0.5 = [0.02, 0.01, 0.005]; ks = 0.02·38/8 = 0.095.
    EXPECT_NEAR(m.ks, 0.095, 1e-9);
    EXPECT_NEAR(m.specularColor.y, 0.5, 1e-9);
    EXPECT_NEAR(m.specularColor.z, 0.25, 1e-9);
    // Roughness 1: α = 1, n = 0 (S = 1 wherever N·L > 0), ks = 0.04·8/8.
    const Material& rough = partedMesh(result).parts[1].material;
    EXPECT_NEAR(rough.shininess, 0.0, 1e-12);
    EXPECT_NEAR(rough.ks, 0.04, 1e-12);
}

TEST(MeshParts, AFactorOutOfRangeIsAProblemNamingTheMaterial) {
    const auto model = twoMaterialCube(metallicRoughness({1, 1, 1, 1}, 0.0, 0.5),
                                       metallicRoughness({1, 1, 1, 1}, 1.5, 0.5));
    const ParseResult result = parseScene(gltfPartsScene(test::glbOf(model)), Limits{});
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.problems.size(), 1u);
    EXPECT_EQ(result.problems[0].pointer, "/objects/0/gltf");
    EXPECT_NE(result.problems[0].detail.find("materials[1].pbrMetallicRoughness.metallicFactor"), std::string::npos)
        << result.problems[0].detail;
}

TEST(MeshParts, TheScenesMaterialOverridesWhatItGivesInEveryPart) {
    const auto model = twoMaterialCube(metallicRoughness({0.8, 0.1, 0.1, 1}, 0.0, 0.5),
                                       metallicRoughness({0.1, 0.2, 0.9, 1}, 0.0, 0.5));
    ParseResult result = parseScene(gltfPartsScene(test::glbOf(model), R"(, "material": {"ks": 0.0, "ka": 0.3})"), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    for (const MeshPart& part : partedMesh(result).parts) {
        EXPECT_DOUBLE_EQ(part.material.ks, 0.0);
        EXPECT_DOUBLE_EQ(part.material.ka, 0.3);
    }
    EXPECT_EQ(partedMesh(result).parts[0].material.color, glm::dvec3(0.8, 0.1, 0.1)) << "not given: the file's";
    EXPECT_EQ(partedMesh(result).parts[1].material.color, glm::dvec3(0.1, 0.2, 0.9));
    result = parseScene(gltfPartsScene(test::glbOf(model), R"(, "material": {"color": [0, 1, 0]})"), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    for (const MeshPart& part : partedMesh(result).parts) EXPECT_EQ(part.material.color, glm::dvec3(0, 1, 0));
}

TEST(MeshParts, PrimitivesOfOneMaterialAreOnePart) {
    const tinygltf::Material same = metallicRoughness({0.3, 0.6, 0.9, 1}, 0.0, 0.5);
    tinygltf::Model model = twoMaterialCube(same, same);
    model.meshes[0].primitives[1].material = 0;
    const ParseResult result = parseScene(gltfPartsScene(test::glbOf(model)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_TRUE(partedMesh(result).parts.empty()) << "one material: the object's own";
    EXPECT_EQ(result.scene->objects[0].material.color, glm::dvec3(0.3, 0.6, 0.9));
}

// cube_usemtl.obj's pattern: usemtl groups interleaved, and one name the
// library lacks (a face of it takes phongd's default material).
TEST(MeshParts, ObjUsemtlGroupsAreRegroupedIntoParts) {
    const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                            "usemtl red\nf 1 2 3\nusemtl blue\nf 2 4 3\nusemtl missing\nf 1 3 4\n"
                            "usemtl red\nf 1 2 4\n";
    const std::string mtl = "newmtl red\nKd 0.8 0 0\nKs 0.2 0.2 0.2\nNs 10\nnewmtl blue\nKd 0 0 0.5\n";
    const ParseResult result = parseScene(
        R"({"objects": [{"type": "mesh", "obj": )" + jsonString(obj) + ", \"mtl\": " + jsonString(mtl) + "}]}", Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    const TriangleMesh& mesh = partedMesh(result);
    ASSERT_EQ(mesh.parts.size(), 3u);
    EXPECT_EQ(mesh.parts[0].triangleCount, 2u) << "both red faces, first";
    EXPECT_EQ(mesh.parts[1].triangleCount, 1u);
    EXPECT_EQ(mesh.parts[2].triangleCount, 1u);
    // The faces in part order, by the file's positions (the vertices are the
    // corners' positions and normals: the "missing" face, wound the other way,
    // meets the others at a hard edge and has vertices of its own).
    const std::vector<std::uint32_t> filePositions = {0, 1, 2, 0, 1, 3, 1, 3, 2, 0, 2, 3};
    ASSERT_EQ(mesh.indices.size(), filePositions.size());
    for (std::size_t k = 0; k < filePositions.size(); ++k) {
        const float expected[3] = {float(filePositions[k] & 1), float(filePositions[k] >> 1), 0.0f};  // v lines 1-4
        for (int c = 0; c < 3; ++c) EXPECT_EQ(mesh.positions[3 * mesh.indices[k] + c], expected[c]) << "corner " << k;
    }
    EXPECT_NEAR(mesh.parts[0].material.kd, 0.8, 1e-6);
    EXPECT_EQ(mesh.parts[0].material.color, glm::dvec3(1, 0, 0));
    EXPECT_NEAR(mesh.parts[0].material.ks, 0.2, 1e-6);
    EXPECT_NEAR(mesh.parts[1].material.kd, 0.5, 1e-6);
    EXPECT_EQ(mesh.parts[1].material.color, glm::dvec3(0, 0, 1));
    EXPECT_DOUBLE_EQ(mesh.parts[2].material.kd, Material{}.kd) << "a name the library lacks: phongd's default";
}

// The error model sees every part: a mesh of a matte part and a shiny one is
// predicted as the shiny one alone, not as its first (matte) part.
TEST(MeshParts, TheErrorModelTakesEachTermAtItsLargestPart) {
    const auto model = twoMaterialCube(metallicRoughness({0.8, 0.1, 0.1, 1}, 0.0, 1.0),
                                       metallicRoughness({0.1, 0.2, 0.9, 1}, 1.0, 0.3));
    const std::string camera = R"(, "camera": {"position": [1.5, 1.2, 2.5]}})";
    Scene scene = *parseScene(gltfPartsScene(test::glbOf(model)).substr(0, gltfPartsScene(test::glbOf(model)).size() - 1) + camera,
                              Limits{}).scene;
    Object& object = scene.objects[0];
    TriangleMesh& mesh = std::get<TriangleMesh>(object.shape);
    ASSERT_EQ(mesh.parts.size(), 2u);
    const Material shiny = mesh.parts[1].material;
    EXPECT_EQ(envelopeMaterial(object).shininess, shiny.shininess);
    EXPECT_EQ(envelopeMaterial(object).ks, shiny.ks);
    EXPECT_DOUBLE_EQ(envelopeMaterial(object).kd, 1.0) << "the matte part's";
    // What the error model reads of the object: its highlight's sharpness and
    // the specular light it reflects, the shiny part's.
    const ObjectAtView withParts = describeObject(scene, object, 64);
    Object firstOnly = object;
    std::get<TriangleMesh>(firstOnly.shape).parts.clear();  // as if drawn all in the first part's material
    const ObjectAtView firstPart = describeObject(scene, firstOnly, 64);
    EXPECT_EQ(withParts.shininess, shiny.shininess);
    EXPECT_LT(firstPart.shininess, withParts.shininess);
    ASSERT_EQ(withParts.lights.size(), 1u);
    EXPECT_GT(withParts.lights[0].specular, firstPart.lights[0].specular) << "the shiny part's highlight must count";
}

// The GL renderer keeps one GPU mesh per meshDigest: texture coordinates are
// part of what it uploads, so two meshes that differ only there must not share one.
TEST(MeshParts, MeshesThatDifferOnlyInTextureCoordinatesHaveTwoDigests) {
    TriangleMesh a;
    a.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    a.indices = {0, 1, 2};
    a.texcoords = {0, 0, 1, 0, 0, 1};
    TriangleMesh b = a;
    b.texcoords = {0, 0, 0.5f, 0, 0, 0.5f};
    EXPECT_NE(meshDigest(a), meshDigest(b));
    b.texcoords = a.texcoords;
    EXPECT_EQ(meshDigest(a), meshDigest(b));
}

}  // namespace
}  // namespace phongd

