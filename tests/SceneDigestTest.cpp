// The scene digest (api/SceneDigest.h, the ETag and the cache key) covers
// every number of a scene, the long arrays the parser packs included: two
// meshes of the same size but other vertices are other scenes. No GL.
#include "SceneParser.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace phongd {
namespace {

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

std::string digestOf(const std::string& text) {
    const ParseResult result = parseScene(text, Limits{}, "context");
    EXPECT_TRUE(result.ok()) << text;
    return result.digest;
}

TEST(SceneDigestTest, APackedArraysNumbersAreInTheDigest) {
    const std::string a = digestOf(meshScene(0.5)), b = digestOf(meshScene(0.75));
    ASSERT_FALSE(a.empty());
    EXPECT_NE(a, b) << "two meshes of the same size, one vertex apart, share a digest";
    EXPECT_EQ(a, digestOf(meshScene(0.5))) << "the same scene, another digest";
    // The same numbers written otherwise are the same scene.
    EXPECT_EQ(a, digestOf(nlohmann::json::parse(meshScene(0.5)).dump(2)));
}

}  // namespace
}  // namespace phongd
