// A mesh's facts (MeshFacts.h), measured once and kept by its content digest,
// are the ones a fresh walk of its triangles gives: for the same mesh seen
// again, never for another mesh, and in world units under its transform.
#include "FrameAnalysis.h"
#include "MeshFacts.h"
#include "SceneDigest.h"
#include "SceneParser.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace phongd {
namespace {

std::string joined(const std::vector<double>& values) {
    std::string text;
    char number[32];
    for (std::size_t i = 0; i < values.size(); ++i) {
        std::snprintf(number, sizeof number, "%.9g", values[i]);  // an index as an integer
        text += (i ? ", " : "") + std::string(number);
    }
    return text;
}

// A bumpy sphere of stacks × 2·stacks quads, its normals tilted by `tilt`:
// every triangle's normals turn, every edge has its own length.
std::string meshScene(int stacks, double tilt, const std::string& transform = "") {
    std::vector<double> positions, normals, indices;
    const int slices = 2 * stacks;
    for (int j = 0; j <= stacks; ++j) {
        for (int i = 0; i <= slices; ++i) {
            const double theta = M_PI * j / stacks, phi = 2 * M_PI * i / slices;
            const double r = 1.0 + 0.05 * std::sin(5 * phi) * std::sin(3 * theta);
            const double x = std::sin(theta) * std::sin(phi), y = std::cos(theta), z = std::sin(theta) * std::cos(phi);
            positions.insert(positions.end(), {r * x, r * y, r * z});
            normals.insert(normals.end(), {x + tilt * y, y, z - tilt * x});
        }
    }
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const double a = j * (slices + 1) + i, b = a + 1, c = a + slices + 1, d = c + 1;
            indices.insert(indices.end(), {a, c, b, b, c, d});
        }
    }
    return R"({"camera": {"position": [0.5, 1, 3]}, "image": {"width": 96, "height": 64},
        "objects": [{"type": "mesh", "positions": [)" + joined(positions) + R"(], "normals": [)" + joined(normals) +
           R"(], "indices": [)" + joined(indices) + "]" + transform + "}]}";
}

Scene parsedScene(const std::string& text) {
    ParseResult result = parseScene(text, Limits{});
    EXPECT_TRUE(result.ok()) << (result.problems.empty() ? "" : result.problems[0].pointer + " " + result.problems[0].detail);
    return std::move(*result.scene);
}

const TriangleMesh& meshOf(const Scene& scene) { return std::get<TriangleMesh>(scene.objects[0].shape); }

void expectSameFacts(const MeshFacts& kept, const MeshFacts& fresh) {
    EXPECT_EQ(kept.normalTurn, fresh.normalTurn);
    EXPECT_EQ(kept.longestEdge, fresh.longestEdge);
    EXPECT_EQ(kept.area, fresh.area);
}

TEST(MeshFacts, AParsedMeshCarriesItsDigest) {
    const Scene scene = parsedScene(meshScene(6, 0.1));
    EXPECT_EQ(meshOf(scene).contentDigest, meshDigest(meshOf(scene)));
}

TEST(MeshFacts, KeptFactsAreAFreshWalksOfTheSameMesh) {
    MeshFactsCache cache(8);
    const Scene scene = parsedScene(meshScene(12, 0.1));
    const MeshFacts fresh = measureMesh(meshOf(scene));
    EXPECT_GT(fresh.normalTurn, 0.0);
    EXPECT_GT(fresh.longestEdge, 0.0);
    EXPECT_GT(fresh.area, 4.0 * M_PI * 0.9);  // about a unit sphere's
    expectSameFacts(cache.facts(meshOf(scene)), fresh);
    expectSameFacts(cache.facts(meshOf(scene)), fresh);
    EXPECT_EQ(cache.stats().misses, 1u);
    EXPECT_EQ(cache.stats().hits, 1u) << "the second look-up walks nothing";
}

// The stale entry: another mesh, of the same sizes and positions but other
// normals, must not be given the first one's facts.
TEST(MeshFacts, AnotherMeshIsNeverGivenAKeptEntry) {
    MeshFactsCache cache(8);
    const Scene first = parsedScene(meshScene(12, 0.1));
    const Scene second = parsedScene(meshScene(12, 0.4));
    ASSERT_EQ(meshOf(first).positions, meshOf(second).positions);
    const MeshFacts firstFacts = cache.facts(meshOf(first));
    const MeshFacts secondFacts = cache.facts(meshOf(second));
    expectSameFacts(secondFacts, measureMesh(meshOf(second)));
    EXPECT_GT(secondFacts.normalTurn, firstFacts.normalTurn);
    EXPECT_EQ(cache.stats().misses, 2u);

    // A mesh whose arrays changed after its digest was taken (other sizes) is measured again.
    TriangleMesh cut = meshOf(first);
    cut.indices.resize(cut.indices.size() / 2);
    expectSameFacts(cache.facts(cut), measureMesh(cut));
}

TEST(MeshFacts, WorldFactsFollowTheTransform) {
    const Scene scene = parsedScene(meshScene(12, 0.1));
    const TriangleMesh& mesh = meshOf(scene);
    const MeshFacts own = measureMesh(mesh);
    glm::dmat4 similar = glm::translate(glm::dmat4(1.0), glm::dvec3(3, -2, 7));
    similar = glm::rotate(similar, 0.7, glm::normalize(glm::dvec3(1, 2, 3)));
    similar = glm::scale(similar, glm::dvec3(2.5));
    const MeshFacts scaled = worldMeshFacts(own, mesh, similar), walked = measureWorldMesh(mesh, similar);
    // Scaled rather than walked: the same up to rounding of the sums.
    EXPECT_NEAR(scaled.longestEdge, walked.longestEdge, 1e-12 * walked.longestEdge);
    EXPECT_NEAR(scaled.area, walked.area, 1e-12 * walked.area);
    EXPECT_NEAR(scaled.longestEdge, 2.5 * own.longestEdge, 1e-12 * walked.longestEdge);
    EXPECT_EQ(scaled.normalTurn, own.normalTurn);

    // An unequal scale stretches each edge by its direction: walked.
    const glm::dmat4 stretched = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 3.0, 1.0));
    expectSameFacts(worldMeshFacts(own, mesh, stretched), measureWorldMesh(mesh, stretched));
    EXPECT_GT(worldMeshFacts(own, mesh, stretched).area, 1.5 * own.area);
}

// The frame's analysis of a mesh seen before takes its facts and its
// covered pixels from the shared cache, and they are what a fresh walk gives
// (the same scene, its digest removed, is walked every time).
TEST(MeshFacts, ARepeatedFrameIsAnalysedAlikeWithoutAWalk) {
    const Scene scene = parsedScene(meshScene(16, 0.2, R"(, "transform": {"rotate": [10, 20, 0], "scale": 1.5})"));
    Scene unnamed = scene;
    std::get<TriangleMesh>(unnamed.objects[0].shape).contentDigest.clear();
    const Limits limits;
    const FrameAnalysis fresh = analyseFrame(unnamed, limits);

    analyseFrame(scene, limits);  // the first frame: measured and kept
    const MeshFactsStats before = MeshFactsCache::shared().stats();
    const FrameAnalysis again = analyseFrame(scene, limits);
    const MeshFactsStats after = MeshFactsCache::shared().stats();
    EXPECT_EQ(after.misses, before.misses) << "no walk of the triangles";
    EXPECT_EQ(after.viewMisses, before.viewMisses) << "no walk for the covered pixels";
    EXPECT_GT(after.hits, before.hits);
    EXPECT_GT(after.viewHits, before.viewHits);

    ASSERT_TRUE(fresh.objects[0].visible);
    EXPECT_DOUBLE_EQ(again.objects[0].pixels, fresh.objects[0].pixels);
    EXPECT_DOUBLE_EQ(again.objects[0].view.meshNormalTurn, fresh.objects[0].view.meshNormalTurn);
    EXPECT_DOUBLE_EQ(again.objects[0].view.meshEdge, fresh.objects[0].view.meshEdge);

    // Another view of the same mesh: its own covered pixels, not the last view's.
    Scene moved = scene;
    moved.camera.position = glm::dvec3(0.0, 0.3, 6.0);
    Scene movedUnnamed = unnamed;
    movedUnnamed.camera = moved.camera;
    EXPECT_DOUBLE_EQ(analyseFrame(moved, limits).objects[0].pixels, analyseFrame(movedUnnamed, limits).objects[0].pixels);
    EXPECT_LT(analyseFrame(moved, limits).objects[0].pixels, fresh.objects[0].pixels);
}

}  // namespace
}  // namespace phongd
