// Mesh files a client crafts to cost more than their size, or to smuggle in
// numbers the inline path refuses: each bounded or refused, at its field,
// before the library that would take the time or the garbage reads it.
#include "MeshFileWriters.h"
#include "ObjLoader.h"
#include "SceneParser.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace phongd {
namespace {

using test::jsonString;
using test::pointersOf;

std::string objFileScene(const std::string& obj, const std::string& extra = "") {
    return R"({"objects": [{"type": "mesh", "obj": )" + jsonString(obj) + extra + "}]}";
}

// One convex face of n corners: n positions on a circle and one "f 1 2 … n" line.
std::string circleFace(int n) {
    std::string obj;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n;
        obj += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    obj += "f";
    for (int i = 1; i <= n; ++i) obj += " " + std::to_string(i);
    return obj + "\n";
}

FieldProblem onlyProblem(const ParseResult& result) {
    EXPECT_FALSE(result.ok());
    EXPECT_FALSE(result.syntax.has_value());
    EXPECT_EQ(result.problems.size(), 1u) << pointersOf(result);
    return result.problems.empty() ? FieldProblem{} : result.problems[0];
}

// --- One face of many corners: its clipping work counted before it is done -

TEST(MeshFileHardening, AFaceOfManyCornersIsRefusedByItsCountedWork) {
    // 32,000 corners: tinyobjloader's ear clipper took about 4 s on it (and
    // 256,000 corners minutes); the count of the work, 32,000², refuses it first.
    const FieldProblem problem = onlyProblem(parseScene(objFileScene(circleFace(32'000)), Limits{}));
    EXPECT_EQ(problem.pointer, "/objects/0/obj");
    EXPECT_NE(problem.detail.find("sum to 1024000000 (the largest face has 32000 corners), at most " +
                                  std::to_string(kMaxObjClippingWork)),
              std::string::npos)
        << problem.detail;
}

TEST(MeshFileHardening, ManyFacesAddTheirWorkUp) {
    // Two faces of 9,000 corners: each alone within the bound, together past it.
    std::string obj = circleFace(9'000);
    ASSERT_TRUE(parseScene(objFileScene(obj), Limits{}).ok());
    obj += "f";
    for (int i = 9'000; i >= 1; --i) obj += " " + std::to_string(i);
    const FieldProblem problem = onlyProblem(parseScene(objFileScene(obj + "\n"), Limits{}));
    EXPECT_NE(problem.detail.find("sum to 162000000"), std::string::npos) << problem.detail;
}

TEST(MeshFileHardening, AFaceWithinTheWorkIsCutIntoItsTriangles) {
    const ParseResult result = parseScene(objFileScene(circleFace(2'000)), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(std::get<TriangleMesh>(result.scene->objects[0].shape).indices.size(), 3u * 1'998);
}

// --- Numbers that are not numbers, indices that overflow -------------------

struct BadNumber {
    const char* name;
    std::string scene;
    const char* pointer;
    const char* words;
};

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const std::string kMtlPrefix = "mtllib m.mtl\nusemtl m\n";

std::string mtlScene(const std::string& mtl) {
    return objFileScene(kMtlPrefix + kTriangle + "f 1 2 3\n", ", \"mtl\": " + jsonString(mtl));
}

std::string gltfWith(const char* accessorField, double value) {
    nlohmann::json asset = nlohmann::json::parse(test::gltfTextOf(test::gltfModel(test::unitCube())));
    if (value == std::floor(value)) {
        asset["accessors"][0][accessorField] = static_cast<long long>(value);
    } else {
        asset["accessors"][0][accessorField] = value;
    }
    return R"({"objects": [{"type": "mesh", "gltf": ")" + encodeBase64(asset.dump()) + "\"}]}";
}

const BadNumber kBadNumbers[] = {
    {"VertexNan", objFileScene("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "/objects/0/obj",
     "line 1: v value \"nan\" is not a finite number"},
    {"VertexInf", objFileScene("v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n"), "/objects/0/obj", "line 2: v value \"inf\""},
    {"VertexPastFloat", objFileScene("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n"), "/objects/0/obj", "\"1e39\""},
    {"VertexWord", objFileScene("v 0 0 0\nv one 0 0\nv 0 1 0\nf 1 2 3\n"), "/objects/0/obj", "\"one\""},
    {"NormalNan", objFileScene(kTriangle + "vn nan 0 1\nf 1//1 2//1 3//1\n"), "/objects/0/obj",
     "line 4: vn value \"nan\""},
    {"TexCoordInf", objFileScene(kTriangle + "vt -inf 0\nf 1/1 2/1 3/1\n"), "/objects/0/obj", "vt value \"-inf\""},
    {"IndexOverflow", objFileScene(kTriangle + "f 1 2 99999999999999999999\n"), "/objects/0/obj",
     "line 4: face corner \"99999999999999999999\" is not nonzero integer indices"},
    {"NormalIndexOverflow", objFileScene(kTriangle + "vn 0 0 1\nf 1//1 2//1 3//4294967297\n"), "/objects/0/obj",
     "\"3//4294967297\""},
    // Found by the scene fuzzer: tinyobjloader converted the joint id to int.
    {"VertexWeightJointPastInt", objFileScene(kTriangle + "vw 1 1e30 0.5\nf 1 2 3\n"), "/objects/0/obj",
     "line 4: vw value \"1e30\" is not a finite number within a 32-bit int"},
    {"IndexZero", objFileScene(kTriangle + "f 0 1 2\n"), "/objects/0/obj", "face corner \"0\""},
    {"IndexWord", objFileScene(kTriangle + "f 1 2 x\n"), "/objects/0/obj", "face corner \"x\""},
    {"MtlKdNan", mtlScene("newmtl m\nKd nan 0 0\n"), "/objects/0/mtl", "line 2: Kd value \"nan\""},
    {"MtlNsInf", mtlScene("newmtl m\nNs inf\n"), "/objects/0/mtl", "Ns value \"inf\""},
    {"GltfNegativeByteOffset", gltfWith("byteOffset", -12), "/objects/0/gltf",
     "accessors[0].byteOffset must be an integer >= 0"},
    {"GltfFractionalCount", gltfWith("count", 2.5), "/objects/0/gltf", "accessors[0].count must be an integer >= 0"},
    {"GltfNegativeBufferView", gltfWith("bufferView", -1), "/objects/0/gltf", "accessors[0].bufferView must be"},
};

class MeshFileBadNumber : public testing::TestWithParam<BadNumber> {};

TEST_P(MeshFileBadNumber, IsAProblemAtItsField) {
    const FieldProblem problem = onlyProblem(parseScene(GetParam().scene, Limits{}));
    EXPECT_EQ(problem.pointer, GetParam().pointer);
    EXPECT_NE(problem.detail.find(GetParam().words), std::string::npos) << problem.detail;
}

INSTANTIATE_TEST_SUITE_P(Cases, MeshFileBadNumber, testing::ValuesIn(kBadNumbers),
                         [](const testing::TestParamInfo<BadNumber>& p) { return p.param.name; });

TEST(MeshFileHardening, GoodNumbersInEveryFormStillRead) {
    // Signs, exponents, relative indices, texture coordinates, comments, CRLF.
    const std::string obj = "v -0.5 +0 0 # a comment\r\nv 1.5e0 0 0\nv 0 1E0 -0.\nvt 0 0\nvn 0 0 1\n"
                            "f -3/1/1 -2/1/1 -1/1/1\n";
    const ParseResult result = parseScene(objFileScene(obj), Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    EXPECT_EQ(std::get<TriangleMesh>(result.scene->objects[0].shape).indices.size(), 3u);
    ASSERT_TRUE(parseScene(mtlScene("newmtl m\nKa 0.1 0.1 0.1\nKd 0.8 0.4 0.2\nNs 20\nd 1\nillum 2\n"), Limits{}).ok());
    // A negative number in the asset's own extras is not the schema's.
    nlohmann::json asset = nlohmann::json::parse(test::gltfTextOf(test::gltfModel(test::unitCube())));
    asset["accessors"][0]["extras"] = {{"byteOffset", -1}};
    const std::string scene = R"({"objects": [{"type": "mesh", "gltf": ")" + encodeBase64(asset.dump()) + "\"}]}";
    EXPECT_TRUE(parseScene(scene, Limits{}).ok());
}

}  // namespace
}  // namespace phongd
