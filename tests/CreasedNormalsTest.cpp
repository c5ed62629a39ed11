// The normals computed for a mesh without them (api/CreasedNormals.h): flat
// across a box's edges, smooth across a fine surface's, one normal where a
// mesh repeats a point, the same for an OBJ and an inline mesh, and the
// crease angle the docs name.
#include "CreasedNormals.h"
#include "MeshFileWriters.h"
#include "ObjLoader.h"
#include "Tessellation.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>
#include <set>

namespace phongd {
namespace {

glm::vec3 normalOf(const TriangleMesh& mesh, std::uint32_t vertex) {
    return {mesh.normals[3 * vertex], mesh.normals[3 * vertex + 1], mesh.normals[3 * vertex + 2]};
}
glm::vec3 positionOf(const TriangleMesh& mesh, std::uint32_t vertex) {
    return {mesh.positions[3 * vertex], mesh.positions[3 * vertex + 1], mesh.positions[3 * vertex + 2]};
}

// Two faces sharing the edge (0,0,0)–(1,0,0): one in z = 0, the other turned
// about the edge by `degrees`.
CreasedNormals hinge(double degrees) {
    const double r = degrees * 3.14159265358979323846 / 180.0;
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0,
                                          0, -float(std::cos(r)), float(std::sin(r))};
    // Both counter-clockwise seen from the side their normals face.
    return creasedNormals(positions, {0, 1, 2, 1, 0, 3});
}

TEST(CreasedNormals, ACubeWithoutNormalsHasFlatFaces) {
    const test::MeshGeometry cube = test::unitCube();  // 8 positions, no normals
    const LoadedMesh loaded = loadObj(test::objOf(cube), std::nullopt, Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    const TriangleMesh& mesh = loaded.mesh;
    ASSERT_EQ(mesh.indices.size(), cube.indices.size());
    EXPECT_EQ(mesh.positions.size(), 24u * 3u) << "each corner of the cube once per face that meets there";
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        SCOPED_TRACE("triangle " + std::to_string(t / 3));
        const glm::vec3 a = positionOf(mesh, mesh.indices[t]), b = positionOf(mesh, mesh.indices[t + 1]),
                        c = positionOf(mesh, mesh.indices[t + 2]);
        for (int k = 0; k < 3; ++k) {
            // The corners keep the file's positions, in its order ...
            EXPECT_EQ(positionOf(mesh, mesh.indices[t + k]),
                      glm::vec3(cube.positions[3 * cube.indices[t + k]], cube.positions[3 * cube.indices[t + k] + 1],
                                cube.positions[3 * cube.indices[t + k] + 2]));
            // ... and each takes its face's normal, exactly: an axis.
            EXPECT_EQ(normalOf(mesh, mesh.indices[t + k]), glm::normalize(glm::cross(b - a, c - a)));
        }
    }
}

TEST(CreasedNormals, AFineSurfaceStaysSmoothAsAnInlineMeshWouldBe) {
    test::MeshGeometry sphere = test::uvSphere(8);  // 22.5° between neighbouring faces
    sphere.normals.clear();
    const LoadedMesh loaded = loadObj(test::objOf(sphere), std::nullopt, Limits{});
    ASSERT_TRUE(loaded.ok()) << loaded.problem->detail;
    const TriangleMesh& mesh = loaded.mesh;
    // The normal an inline mesh of the same positions gets, at every corner.
    const std::vector<float> smooth = computedVertexNormals(sphere.positions, sphere.indices);
    ASSERT_EQ(mesh.indices.size(), sphere.indices.size());
    for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
        SCOPED_TRACE("corner " + std::to_string(k));
        const std::uint32_t p = sphere.indices[k];
        EXPECT_EQ(normalOf(mesh, mesh.indices[k]), glm::vec3(smooth[3 * p], smooth[3 * p + 1], smooth[3 * p + 2]));
    }
    // No position split: one vertex per position the faces use.
    const std::set<std::uint32_t> used(sphere.indices.begin(), sphere.indices.end());
    EXPECT_EQ(mesh.positions.size() / 3, used.size());
}

TEST(CreasedNormals, FacesMoreThanTheCreaseAngleApartKeepTheirOwnNormals) {
    EXPECT_DOUBLE_EQ(kCreaseAngleDegrees, 60.0) << "docs/scene-format.md names this angle";
    // 50°: one normal at each end of the edge, halfway between the faces.
    const CreasedNormals soft = hinge(50.0);
    EXPECT_EQ(soft.normalOfCorner[0], soft.normalOfCorner[4]) << "(0,0,0), on both faces";
    EXPECT_EQ(soft.normalOfCorner[1], soft.normalOfCorner[3]) << "(1,0,0), on both faces";
    const glm::vec3 shared(soft.normals[3 * soft.normalOfCorner[0]], soft.normals[3 * soft.normalOfCorner[0] + 1],
                           soft.normals[3 * soft.normalOfCorner[0] + 2]);
    EXPECT_NEAR(glm::degrees(std::acos(double(shared.z))), 25.0, 1e-4);
    // The corners off the edge keep their own face's normal.
    EXPECT_NE(soft.normalOfCorner[2], soft.normalOfCorner[5]);

    // 70°: a hard edge, every corner on its own face's normal.
    const CreasedNormals hard = hinge(70.0);
    EXPECT_NE(hard.normalOfCorner[0], hard.normalOfCorner[4]);
    EXPECT_NE(hard.normalOfCorner[1], hard.normalOfCorner[3]);
    for (std::uint32_t corner : {0, 1}) {
        EXPECT_FLOAT_EQ(hard.normals[3 * hard.normalOfCorner[corner] + 2], 1.0f) << "the z = 0 face's own normal";
    }
    EXPECT_NEAR(hard.normals[3 * hard.normalOfCorner[4] + 2], std::cos(70.0 * 3.14159265358979323846 / 180.0), 1e-6)
        << "the turned face's own normal";
}

TEST(CreasedNormals, AFaceWithoutAreaTakesItsNeighboursNormals) {
    // A second face over the same edge with all three corners on a line (as
    // at a UV sphere's poles): it changes no normal, its corners on the edge
    // share the flat face's, and the one it alone has is zero.
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0};
    const CreasedNormals result = creasedNormals(positions, {0, 1, 2, 1, 0, 3});
    EXPECT_EQ(result.normalOfCorner[0], result.normalOfCorner[4]);
    EXPECT_EQ(result.normalOfCorner[1], result.normalOfCorner[3]);
    EXPECT_FLOAT_EQ(result.normals[3 * result.normalOfCorner[0] + 2], 1.0f) << "the flat face's normal, not averaged";
    const std::uint32_t alone = result.normalOfCorner[5];
    EXPECT_EQ(result.normals[3 * alone + 0], 0.0f);
    EXPECT_EQ(result.normals[3 * alone + 1], 0.0f);
    EXPECT_EQ(result.normals[3 * alone + 2], 0.0f);
}

TEST(CreasedNormals, AUvSpheresRepeatedPointsShareOneNormal) {
    // test::uvSphere repeats the points of its seam (φ = 0 and 2π, where
    // sin 2π is not 0 in floats: not the same coordinates) and of its poles
    // (one per slice), and each pole's first face has no area. Computed over
    // each vertex's own faces, the seam's two sides and the pole's points
    // each took their own side's faces: normals 11° off the sphere's, a step
    // in the shading where the two renderers put a pixel on either side.
    test::MeshGeometry sphere = test::uvSphere(8);
    const std::vector<float> exact = sphere.normals;
    const std::vector<float> computed = computedVertexNormals(sphere.positions, sphere.indices);
    ASSERT_EQ(computed.size(), exact.size());
    auto vec = [](const std::vector<float>& v, std::size_t i) { return glm::dvec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
    const std::size_t vertices = computed.size() / 3;
    int repeated = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < vertices; ++i) {
        SCOPED_TRACE("vertex " + std::to_string(i));
        worst = std::max(worst, glm::degrees(std::acos(std::min(glm::dot(vec(computed, i), vec(exact, i)), 1.0))));
        for (std::size_t j = i + 1; j < vertices; ++j) {
            if (glm::length(vec(sphere.positions, i) - vec(sphere.positions, j)) > 1e-6) continue;
            ++repeated;
            EXPECT_EQ(vec(computed, i), vec(computed, j)) << "vertex " << j << " at the same place";
        }
    }
    // A seam pair on each of the 7 rows between the poles, and 17 points at
    // each pole: 7 + 2·(17·16/2) pairs.
    EXPECT_EQ(repeated, 7 + 2 * 136);
    // Area-weighted, the first ring's points lean 4.1° toward the larger
    // faces below them; a pole point or seam side on its own faces alone
    // leaned 11°.
    EXPECT_LT(worst, 4.5);
}

}  // namespace
}  // namespace phongd
