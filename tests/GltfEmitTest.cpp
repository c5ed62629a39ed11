// A glTF primitive its node leaves where it is, and a triangle list by
// indices: read without the per-vertex transform and the per-corner
// triangulation, to exactly the floats and indices those would give.
#include "Base64.h"
#include "MeshFileWriters.h"
#include "SceneParser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace phongd {
namespace {

using test::gltfModel;
using test::MeshGeometry;

std::string gltfScene(const std::string& bytes) {
    return R"({"objects": [{"type": "mesh", "gltf": ")" + encodeBase64(bytes) + "\"}]}";
}

// Four vertices with what a transform would change: a -0, a tiny and a huge
// coordinate; normals of other lengths than one, and a zero one.
MeshGeometry awkwardQuad() {
    MeshGeometry quad;
    quad.positions = {-0.0f, 0.0f, 1e-30f, 3e38f, 0.0f, 0.0f, 3e38f, 1.0f, -0.0f, 0.0f, 1.0f, -2.5f};
    quad.normals = {0.0f, 0.0f, 2.0f, 3.0f, 4.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f};
    quad.indices = {0, 1, 2, 0, 2, 3};
    return quad;
}

std::string problemsOf(const ParseResult& result) {
    std::string text;
    for (const FieldProblem& problem : result.problems) text += problem.pointer + ": " + problem.detail + "\n";
    return text;
}

TEST(GltfUnplacedPrimitive, GivesTheFilesFloatsAndUnitNormals) {
    const MeshGeometry quad = awkwardQuad();
    const ParseResult result = parseScene(gltfScene(test::glbOf(gltfModel(quad))), Limits{});
    ASSERT_TRUE(result.ok()) << problemsOf(result);
    const TriangleMesh& mesh = std::get<TriangleMesh>(result.scene->objects[0].shape);
    ASSERT_EQ(mesh.positions.size(), quad.positions.size());
    for (std::size_t i = 0; i < quad.positions.size(); ++i) {
        EXPECT_EQ(mesh.positions[i], quad.positions[i]) << "coordinate " << i;
        // Placed by the identity, a -0 is +0 (its sum ends with 0 · 1): the same bits either way.
        if (quad.positions[i] == 0.0f) {
            EXPECT_FALSE(std::signbit(mesh.positions[i])) << "coordinate " << i;
        }
    }
    ASSERT_EQ(mesh.normals.size(), quad.normals.size());
    for (std::size_t v = 0; v < 4; ++v) {
        const double x = quad.normals[3 * v], y = quad.normals[3 * v + 1], z = quad.normals[3 * v + 2];
        const double length = std::sqrt(x * x + y * y + z * z);
        for (int c = 0; c < 3; ++c) {
            const double expected = length > 0.0 ? double(quad.normals[3 * v + c]) / length : 0.0;
            EXPECT_EQ(mesh.normals[3 * v + c], static_cast<float>(expected)) << "normal " << v << " component " << c;
        }
    }
    EXPECT_EQ(mesh.indices, quad.indices);
}

TEST(GltfUnplacedPrimitive, ASecondNodeOfTheSameMeshAppendsAfterTheFirst) {
    // Two nodes of one mesh, both unmoved: the second's vertices follow the
    // first's, and its indices count from them.
    tinygltf::Model model = gltfModel(awkwardQuad());
    tinygltf::Node second;
    second.mesh = 0;
    model.nodes.push_back(second);
    model.scenes[0].nodes.push_back(1);
    const ParseResult result = parseScene(gltfScene(test::glbOf(model)), Limits{});
    ASSERT_TRUE(result.ok()) << problemsOf(result);
    const TriangleMesh& mesh = std::get<TriangleMesh>(result.scene->objects[0].shape);
    ASSERT_EQ(mesh.positions.size(), 24u);
    for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(mesh.positions[12 + i], mesh.positions[i]);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7}));
}

TEST(GltfUnplacedPrimitive, ANonFinitePositionIsRefusedAtItsVertex) {
    MeshGeometry quad = awkwardQuad();
    quad.positions[7] = std::numeric_limits<float>::infinity();  // vertex 2's y
    const ParseResult result = parseScene(gltfScene(test::glbOf(gltfModel(quad))), Limits{});
    ASSERT_FALSE(result.ok());
    EXPECT_NE(problemsOf(result).find("/objects/0/gltf: meshes[0].primitives[0] POSITION 2 is not finite"),
              std::string::npos)
        << problemsOf(result);
}

TEST(GltfUnplacedPrimitive, ANonFiniteNormalIsRefusedAtItsVertex) {
    MeshGeometry quad = awkwardQuad();
    quad.normals[9] = std::nanf("");  // vertex 3's x
    const ParseResult result = parseScene(gltfScene(test::glbOf(gltfModel(quad))), Limits{});
    ASSERT_FALSE(result.ok());
    EXPECT_NE(problemsOf(result).find("/objects/0/gltf: meshes[0].primitives[0] NORMAL 3 is not finite"),
              std::string::npos)
        << problemsOf(result);
}

TEST(GltfListedTriangles, TheFirstIndexPastTheVerticesIsNamed) {
    MeshGeometry quad = awkwardQuad();
    quad.indices = {0, 1, 2, 0, 9, 3, 0, 1, 7};  // elements 4 and 8 are past; 4 is named
    const ParseResult result = parseScene(gltfScene(test::glbOf(gltfModel(quad))), Limits{});
    ASSERT_FALSE(result.ok());
    EXPECT_NE(problemsOf(result).find("indices: element 4 is 9, past the primitive's 4 vertices"), std::string::npos)
        << problemsOf(result);
}

}  // namespace
}  // namespace phongd
