// The digests an inline mesh's scene is keyed by (SceneDigest.h, the ETag and
// the cache key): its long arrays are hashed once, and a mesh's digest taken
// from those hashes is the digest of its own bytes, whatever arrays the
// document holds beside; and every number of a scene is in its digest, the long
// arrays the parser packs included. No GL.
#include "CompactJson.h"
#include "FileSet.h"
#include "MeshFileWriters.h"
#include "SceneDigest.h"
#include "SceneParser.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <variant>
#include <vector>

namespace phongd {
namespace {

std::string numbers(const std::vector<std::string>& values) {
    std::string text;
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + values[i];
    return "[" + text + "]";
}

// A strip of `quads` quads in the z = 0 plane: positions and normals of the
// same length (so that the one could be taken for the other), its indices;
// `normalZ` the normals' z, `lift` added to every position's z.
std::string stripObject(int quads, const std::string& normalZ, const std::string& lift) {
    std::vector<std::string> positions, normals, indices;
    for (int i = 0; i <= quads; ++i) {
        for (int j = 0; j < 2; ++j) {
            positions.insert(positions.end(), {std::to_string(i) + ".5", std::to_string(j) + ".25", lift});
            normals.insert(normals.end(), {"0", "0", normalZ});
        }
    }
    for (int i = 0; i < quads; ++i) {
        const int a = 2 * i;
        for (int v : {a, a + 2, a + 1, a + 1, a + 2, a + 3}) indices.push_back(std::to_string(v));
    }
    return R"({"type": "mesh", "positions": )" + numbers(positions) + R"(, "normals": )" + numbers(normals) +
           R"(, "indices": )" + numbers(indices) + "}";
}

std::string stripScene(int quads, const std::string& normalZ, const std::string& lift) {
    return R"({"objects": [)" + stripObject(quads, normalZ, lift) + "]}";
}

const TriangleMesh& digestedMesh(const ParseResult& result) {
    return std::get<TriangleMesh>(result.scene->objects.at(0).shape);
}

// A mesh read from a scene's file: its content digest is that of its arrays
// however often the file comes (from the second time on it is remembered, not
// hashed, MeshDigestMemo.h), and other bytes under the same name are read as
// the other mesh they are.
TEST(SceneDigest, AFileMeshsDigestIsThatOfItsArraysEachTimeItComes) {
    const std::string scene = R"({"objects": [{"type": "mesh", "file": "m.glb"}]})";
    auto parseWith = [&](const std::string& bytes) {
        MemoryFileSet files{Limits{}};
        EXPECT_FALSE(files.add("m.glb", bytes));
        return parseScene(scene, Limits{}, "context", files);
    };
    const std::string sphere = test::glbOf(test::gltfModel(test::uvSphere(6)));
    const std::string cube = test::glbOf(test::gltfModel(test::unitCube()));
    for (int time = 0; time < 2; ++time) {
        SCOPED_TRACE(time);
        const ParseResult a = parseWith(sphere);
        ASSERT_TRUE(a.ok());
        EXPECT_EQ(digestedMesh(a).contentDigest, meshDigest(digestedMesh(a)));
        const ParseResult b = parseWith(cube);
        ASSERT_TRUE(b.ok());
        EXPECT_EQ(digestedMesh(b).contentDigest, meshDigest(digestedMesh(b)));
        EXPECT_NE(digestedMesh(a).contentDigest, digestedMesh(b).contentDigest);
        EXPECT_NE(a.digest, b.digest);
    }
}

// The digest parseScene gives an inline mesh (its arrays' hashes taken from
// the document's packed arrays) is the digest of the mesh's own bytes.
TEST(SceneDigest, AnInlineMeshsDigestIsThatOfItsOwnBytes) {
    for (const std::string& text :
         {stripScene(8, "1", "0.5"), stripScene(8, "-1", "0.5"),
          // Every position an integer: packed as indices, so no packed array has the positions' bytes.
          stripScene(8, "1", "0"),
          // Another mesh's arrays beside, of the same lengths: compared, not taken.
          R"({"objects": [)" + stripObject(8, "-1", "0.75") + ", " + stripObject(8, "1", "0.5") + "]}"}) {
        SCOPED_TRACE(text.substr(0, 120));
        const ParseResult result = parseScene(text, Limits{}, "context");
        ASSERT_TRUE(result.ok());
        const CompactParse compact = parseCompactJson(text);
        ASSERT_TRUE(compact.document);
        EXPECT_GE(compact.document->packed.size(), 3u);
        for (const Object& object : result.scene->objects) {
            const TriangleMesh& mesh = std::get<TriangleMesh>(object.shape);
            EXPECT_EQ(mesh.contentDigest, meshDigest(mesh));
            // And the same with the document's packed arrays offered.
            EXPECT_EQ(meshDigest(mesh, *compact.document, packedDigests(*compact.document)), meshDigest(mesh));
        }
    }
}

// Meshes that differ in one array's bytes only (normals facing the other
// way) have different digests, though every array's length is the same.
TEST(SceneDigest, MeshesThatDifferInOneArrayDifferInDigest) {
    const ParseResult up = parseScene(stripScene(8, "1", "0.5"), Limits{}, "context");
    const ParseResult down = parseScene(stripScene(8, "-1", "0.5"), Limits{}, "context");
    const ParseResult lifted = parseScene(stripScene(8, "1", "0.75"), Limits{}, "context");
    ASSERT_TRUE(up.ok() && down.ok() && lifted.ok());
    EXPECT_NE(digestedMesh(up).contentDigest, digestedMesh(down).contentDigest);
    EXPECT_NE(digestedMesh(up).contentDigest, digestedMesh(lifted).contentDigest);
    EXPECT_NE(up.digest, down.digest);
    EXPECT_NE(up.digest, lifted.digest);
}

// The scene's digest covers each long array's bytes, its kind and its
// length; white space and member order do not change it.
TEST(SceneDigest, TheScenesDigestFollowsItsLongArrays) {
    const std::string a = R"({"objects": [{"type": "mesh", "positions": )";
    std::vector<std::string> values;
    for (int i = 0; i < 30; ++i) values.push_back(std::to_string(i % 3) + ".5");
    const std::string tail = R"(, "indices": [0, 1, 2]}]})";
    auto digestOf = [](const std::string& text) {
        const CompactParse parsed = parseCompactJson(text);
        EXPECT_TRUE(parsed.document);
        return parsed.document ? sceneDigest(*parsed.document, "context") : std::string();
    };
    const std::string base = digestOf(a + numbers(values) + tail);
    EXPECT_EQ(base, digestOf(a + numbers(values) + "\n" + tail));
    EXPECT_EQ(base, digestOf(R"({"objects": [{"indices": [0, 1, 2], "positions": )" + numbers(values) +
                             R"(, "type": "mesh"}]})"));
    std::vector<std::string> changed = values;
    changed[29] = "2.25";
    EXPECT_NE(base, digestOf(a + numbers(changed) + tail));
    std::vector<std::string> longer = values;
    longer.push_back("0");
    EXPECT_NE(base, digestOf(a + numbers(longer) + tail));
    std::vector<std::string> integers(30, "1");
    std::vector<std::string> floats(30, "1.0");  // the same value, another kind of packed array
    EXPECT_NE(digestOf(a + numbers(integers) + tail), digestOf(a + numbers(floats) + tail));
    EXPECT_NE(base, sceneDigest(*parseCompactJson(a + numbers(values) + tail).document, "another context"));
}

// A scene with one inline mesh, a fan of 7 triangles in z = 0 whose last
// vertex sits at (x, 1, 0): 27 positions and 21 indices, over 16 numbers, so
// both arrays are packed (CompactJson.h's kInlineElements).
std::string meshScene(double x) {
    nlohmann::json positions = nlohmann::json::array(), indices = nlohmann::json::array();
    for (int v = 0; v < 8; ++v) positions.insert(positions.end(), {0.1 * v, 0.05 * v * v, 0.0});
    positions.insert(positions.end(), {x, 1.0, 0.0});
    for (int t = 0; t < 7; ++t) indices.insert(indices.end(), {0, t + 1, t + 2});
    return nlohmann::json{{"objects", {{{"type", "mesh"}, {"positions", positions}, {"indices", indices}}}}}.dump();
}

std::string sceneDigestOf(const std::string& text) {
    const ParseResult result = parseScene(text, Limits{}, "context");
    EXPECT_TRUE(result.ok()) << text;
    return result.digest;
}

TEST(SceneDigestTest, APackedArraysNumbersAreInTheDigest) {
    const std::string a = sceneDigestOf(meshScene(0.5)), b = sceneDigestOf(meshScene(0.75));
    ASSERT_FALSE(a.empty());
    EXPECT_NE(a, b) << "two meshes of the same size, one vertex apart, share a digest";
    EXPECT_EQ(a, sceneDigestOf(meshScene(0.5))) << "the same scene, another digest";
    // The same numbers written otherwise are the same scene.
    EXPECT_EQ(a, sceneDigestOf(nlohmann::json::parse(meshScene(0.5)).dump(2)));
}

}  // namespace
}  // namespace phongd
