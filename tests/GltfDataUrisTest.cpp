// A glTF's data: URIs decoded by phongd under the request's budget, not by
// tinygltf (GltfDataUris.h): their bytes are counted work, a passed deadline
// stops their decoding at its first look at the clock, the mesh is the one
// tinygltf made of them before (.gltf and .glb), and a data: URI phongd
// refuses is a problem at the object's "gltf" field, naming the uri.
#include "Base64.h"
#include "GltfDataUris.h"
#include "GltfLoader.h"
#include "MeshFileWriters.h"
#include "SceneParser.h"
#include "TestSupport.h"
#include "WorkBudget.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

namespace phongd {
namespace {

using Clock = WorkBudget::Clock;
using test::pointersOf;

// A triangle soup of `triangles` triangles in one data: buffer, every byte read.
tinygltf::Model soup(int triangles) {
    test::MeshGeometry geometry;
    for (int i = 0; i < triangles; ++i) {
        const float z = float(i) / float(triangles);
        geometry.positions.insert(geometry.positions.end(), {0, 0, z, 1, 0, z, 0, 1, z});
        for (int k = 0; k < 3; ++k) geometry.indices.push_back(std::uint32_t(3 * i + k));
    }
    return test::gltfModel(geometry);
}

// A .glb whose JSON chunk is the .gltf's text (its buffer a data: URI), and
// an unused BIN chunk after it: what the .glb path must carry over as it is.
std::string glbAround(std::string json) {
    json.append((4 - json.size() % 4) % 4, ' ');
    const std::uint32_t bin[3] = {4, 0x004E4942, 0};  // length, "BIN\0", 4 bytes
    const std::uint32_t header[5] = {0x46546C67, 2, std::uint32_t(20 + json.size() + sizeof bin),
                                     std::uint32_t(json.size()), 0x4E4F534A};
    std::string glb(reinterpret_cast<const char*>(header), sizeof header);
    glb += json;
    glb.append(reinterpret_cast<const char*>(bin), sizeof bin);
    return glb;
}

std::string sceneOf(const std::string& file) {
    return R"({"objects": [{"type": "mesh", "gltf": ")" + encodeBase64(file) + "\"}]}";
}

TEST(GltfDataUris, ABuffersBase64IsCountedWork) {
    const tinygltf::Model model = soup(100'000);  // a 4.4 MB buffer, 5.9 MB of base64
    const std::string gltf = test::gltfTextOf(model);
    const std::size_t base64 = (model.buffers[0].data.size() + 2) / 3 * 4;
    WorkBudget budget(Clock::now() + std::chrono::hours(1), nullptr);
    WorkBudget::Scope scope(budget);
    const LoadedMesh loaded = loadGltf(gltf, Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    EXPECT_EQ(loaded.mesh.indices.size(), 300'000u);
    // A unit per 4 characters of base64 decoded here (tinygltf's own decoding
    // counts none), beside the 256-byte units of the two reads of the JSON.
    EXPECT_GE(budget.checks(), base64 / 4);
}

TEST(GltfDataUris, APassedDeadlineStopsTheDecodingAtItsFirstStride) {
    const std::string gltf = test::gltfTextOf(soup(100'000));
    WorkBudget budget(Clock::now() - std::chrono::milliseconds(1), nullptr);
    WorkBudget::Scope scope(budget);
    EXPECT_THROW(decodeDataUris(gltf, [](const std::string&) { return false; }), WorkBudgetSpent);
    EXPECT_EQ(budget.checks(), WorkBudget::kStride);
}

TEST(GltfDataUris, TheMeshIsTheSameFromAGltfAndFromAGlbThatHoldsTheDataUri) {
    const tinygltf::Model model = soup(50);
    const std::string gltf = test::gltfTextOf(model);
    const LoadedMesh fromText = loadGltf(gltf, Limits{});
    const LoadedMesh fromGlb = loadGltf(glbAround(gltf), Limits{});
    const LoadedMesh fromBin = loadGltf(test::glbOf(model), Limits{});  // its buffer in the BIN chunk
    ASSERT_TRUE(fromText.ok()) << fromText.problem->detail;
    ASSERT_TRUE(fromGlb.ok()) << fromGlb.problem->detail;
    ASSERT_TRUE(fromBin.ok()) << fromBin.problem->detail;
    ASSERT_EQ(fromText.mesh.indices.size(), 150u);
    EXPECT_EQ(fromText.mesh.positions, fromBin.mesh.positions);
    EXPECT_EQ(fromText.mesh.indices, fromBin.mesh.indices);
    EXPECT_EQ(fromGlb.mesh.positions, fromBin.mesh.positions);
    EXPECT_EQ(fromGlb.mesh.indices, fromBin.mesh.indices);
}

TEST(GltfDataUris, TheDecodedBufferTakesNoNameTheAssetUses) {
    const std::string gltf = test::gltfTextOf(soup(2));
    const DecodedDataUris decoded =
        decodeDataUris(gltf, [](const std::string& name) { return name == "data-uri-buffers-0"; });
    ASSERT_EQ(decoded.problem, "");
    ASSERT_EQ(decoded.files.size(), 1u);
    EXPECT_EQ(decoded.files.begin()->first, "data-uri-buffers-0_");
    EXPECT_EQ(decoded.files.begin()->second.size(), soup(2).buffers[0].data.size());
    EXPECT_EQ(decoded.description.find("base64"), std::string::npos) << "the uri is out of the JSON";
    EXPECT_NE(decoded.description.find("\"data-uri-buffers-0_\""), std::string::npos) << decoded.description;
}

// Each refused where the mesh file is, naming the uri.
TEST(GltfDataUris, ADataUriPhongdCannotDecodeIsAProblemAtTheGltfField) {
    const std::string gltf = test::gltfTextOf(soup(2));
    const std::size_t payload = gltf.find(";base64,") + 8;
    const std::size_t size = soup(2).buffers[0].data.size();
    struct Case {
        std::string file, words;
    } cases[] = {
        {std::string(gltf).insert(payload + 4, "\\n"), "buffers[0].uri is a data: URI whose base64 is not valid"},
        {std::string(gltf).erase(payload, 4), "buffers[0].uri holds " + std::to_string(size - 3) + " bytes, but its byteLength is " + std::to_string(size)},
        {std::string(gltf).erase(payload, gltf.find('"', payload) - payload), "buffers[0].uri is a data: URI of no bytes"},
    };
    for (const Case& c : cases) {
        const ParseResult result = parseScene(sceneOf(c.file), Limits{});
        ASSERT_FALSE(result.ok()) << c.words;
        ASSERT_EQ(result.problems.size(), 1u) << pointersOf(result);
        EXPECT_EQ(result.problems[0].pointer, "/objects/0/gltf");
        EXPECT_NE(result.problems[0].detail.find(c.words), std::string::npos) << result.problems[0].detail;
    }
}

}  // namespace
}  // namespace phongd
