// Tessellation: counts, normals, winding, flat meshes, auto levels. No GL.
#include "CreasedNormals.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace phongd {
namespace {

glm::dvec3 vertexAt(const std::vector<float>& data, std::uint32_t index) {
    return {data[3 * index], data[3 * index + 1], data[3 * index + 2]};
}

std::vector<Shape> primitiveShapes() {
    return {Sphere{}, Plane{}, Box{}, Cylinder{}, Torus{}};
}

TEST(Tessellation, TriangleCountPredictsTheMesh) {
    for (const Shape& shape : primitiveShapes()) {
        for (int level : {1, 2, 3, 8, 31}) {
            const MeshData mesh = tessellate(shape, level);
            EXPECT_EQ(static_cast<long long>(mesh.triangleCount()), triangleCount(shape, level))
                << "shape " << shape.index() << " level " << level;
            EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
        }
    }
}

TEST(Tessellation, TrianglesWindCounterClockwiseAroundTheirNormals) {
    // The front face, and so two-sided lighting, depends on it.
    for (const Shape& shape : primitiveShapes()) {
        const MeshData mesh = tessellate(shape, 6);
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            const std::uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
            const glm::dvec3 face = glm::cross(vertexAt(mesh.positions, b) - vertexAt(mesh.positions, a),
                                               vertexAt(mesh.positions, c) - vertexAt(mesh.positions, a));
            const glm::dvec3 normal = vertexAt(mesh.normals, a) + vertexAt(mesh.normals, b) + vertexAt(mesh.normals, c);
            ASSERT_GT(glm::dot(face, normal), 0.0) << "shape " << shape.index() << " triangle " << t;
        }
    }
}

TEST(Tessellation, SphereVerticesLieOnTheUnitSphereWithRadialNormals) {
    const MeshData mesh = tessellate(Sphere{}, 10);
    for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v) {
        const glm::dvec3 p = vertexAt(mesh.positions, v);
        EXPECT_NEAR(glm::length(p), 1.0, 1e-6);
        EXPECT_NEAR(glm::length(vertexAt(mesh.normals, v) - p), 0.0, 1e-6);
    }
}

TEST(Tessellation, TorusVerticesLieOnTheTorus) {
    const Torus torus{{0, 0, 0}, 2.0, 0.5};
    const MeshData mesh = tessellate(torus, 7);  // unit form: major 1, minor 0.25
    for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v) {
        const glm::dvec3 p = vertexAt(mesh.positions, v);
        const double ring = std::sqrt(p.x * p.x + p.z * p.z) - 1.0;
        EXPECT_NEAR(std::sqrt(ring * ring + p.y * p.y), 0.25, 1e-6);
    }
}

TEST(Tessellation, PlaneFrameFacesTheGivenNormal) {
    Plane plane;
    plane.normal = {0, 0, 5};
    plane.size = {4, 2};
    plane.center = {1, 1, 1};
    const glm::dmat4 m = shapeFromUnit(plane);
    const glm::dvec3 up = glm::normalize(glm::dvec3(glm::transpose(glm::inverse(glm::dmat3(m))) * glm::dvec3(0, 1, 0)));
    EXPECT_NEAR(up.z, 1.0, 1e-12);
    EXPECT_EQ(glm::dvec3(m * glm::dvec4(0, 0, 0, 1)), glm::dvec3(1, 1, 1));
    EXPECT_NEAR(glm::length(glm::dvec3(m[0])), 4.0, 1e-12);  // the unit square's x edge
    EXPECT_NEAR(glm::length(glm::dvec3(m[2])), 2.0, 1e-12);  // and its z edge
}

// shapeFromUnit() takes each unit mesh onto the shape the scene names, which
// is the surface the reference intersects exactly: a vertex off it is an
// outline the GL path draws where the reference does not. Shapes of uneven
// sizes, off the origin, so that no dimension can stand in for another.
TEST(Tessellation, EachPrimitiveIsPlacedOnTheSurfaceTheSceneNames) {
    constexpr double kTolerance = 1e-5;  // the mesh is float
    auto placed = [](const Shape& shape, int level) {
        const MeshData mesh = tessellate(shape, level);
        const glm::dmat4 m = shapeFromUnit(shape);
        std::vector<glm::dvec3> points;
        for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v) points.emplace_back(m * glm::dvec4(vertexAt(mesh.positions, v), 1.0));
        return points;
    };
    const Sphere sphere{{1, -2, 0.5}, 1.5};
    for (const glm::dvec3& p : placed(sphere, 9)) ASSERT_NEAR(glm::length(p - sphere.center), 1.5, kTolerance);

    const Box box{{-1, 0.5, 2}, {1, 2, 3}};
    for (const glm::dvec3& p : placed(box, 4)) {
        const glm::dvec3 q = glm::abs(p - box.center) / (box.size / 2.0);
        ASSERT_NEAR(std::max({q.x, q.y, q.z}), 1.0, kTolerance) << "a box's vertex off its faces";
    }

    // Radius 0.7, height 2.5: the side at distance 0.7 from the axis, the caps
    // at y = ±1.25 within it, and the caps' rims reach it.
    const Cylinder cylinder{{0.5, 1, -1}, 0.7, 2.5};
    double widest = 0.0;
    for (const glm::dvec3& p : placed(cylinder, 9)) {
        const glm::dvec3 q = p - cylinder.center;
        const double axial = std::sqrt(q.x * q.x + q.z * q.z);
        widest = std::max(widest, axial);
        ASSERT_LE(std::abs(q.y), 1.25 + kTolerance);
        const bool onSide = std::abs(axial - 0.7) < kTolerance, onCap = std::abs(std::abs(q.y) - 1.25) < kTolerance;
        ASSERT_TRUE(onSide || (onCap && axial <= 0.7 + kTolerance)) << "a cylinder's vertex at " << axial << " from its axis";
    }
    EXPECT_NEAR(widest, 0.7, kTolerance);

    const Torus torus{{2, 0, 1}, 2.0, 0.5};
    for (const glm::dvec3& p : placed(torus, 7)) {
        const glm::dvec3 q = p - torus.center;
        const double ring = std::sqrt(q.x * q.x + q.z * q.z) - 2.0;
        ASSERT_NEAR(std::sqrt(ring * ring + q.y * q.y), 0.5, kTolerance);
    }
}

TEST(Tessellation, AreaWeightedNormalsFavourTheLargerFace) {
    // Two triangles sharing vertex 0: a big one facing +z, a small one facing +x.
    const std::vector<float> positions = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0.1f, 0, 0, 0, 0.1f};
    const std::vector<std::uint32_t> indices = {0, 1, 2, 0, 3, 4};
    const std::vector<float> normals = computedVertexNormals(positions, indices);
    const glm::dvec3 shared = vertexAt(normals, 0);
    EXPECT_NEAR(glm::length(shared), 1.0, 1e-6);
    // cross products: (0,0,4) and (0.01,0,0): the weights are the areas.
    EXPECT_NEAR(shared.z / shared.x, 4.0 / 0.01, 1e-2);
    EXPECT_NEAR(vertexAt(normals, 1).z, 1.0, 1e-6);
}

TEST(Tessellation, DegenerateTrianglesGetZeroNormalsNotNaN) {
    const std::vector<float> positions = {0, 0, 0, 1, 1, 1, 2, 2, 2};
    const std::vector<float> normals = computedVertexNormals(positions, {0, 1, 2});
    for (float n : normals) EXPECT_EQ(n, 0.0f);
    TriangleMesh mesh{positions, {}, {0, 1, 2}};
    const MeshData flat = flatten(tessellate(mesh, 1));
    for (float n : flat.normals) EXPECT_EQ(n, 0.0f);
}

TEST(Tessellation, FlattenGivesEachTriangleItsFaceNormalAndCentroid) {
    TriangleMesh mesh{{0, 0, 0, 3, 0, 0, 0, 3, 0}, {1, 0, 0, 1, 0, 0, 1, 0, 0}, {0, 1, 2}};
    const MeshData flat = flatten(tessellate(mesh, 1));
    ASSERT_EQ(flat.vertexCount(), 3u);
    for (std::uint32_t v = 0; v < 3; ++v) {
        EXPECT_EQ(vertexAt(flat.normals, v), glm::dvec3(0, 0, 1));  // the face, not the given normals
        EXPECT_EQ(vertexAt(flat.faceCenters, v), glm::dvec3(1, 1, 0));
    }
}

TEST(Tessellation, AutoLevelGrowsWithProjectedSize) {
    Camera camera;
    Object small{Sphere{{0, 0, 0}, 0.1}, glm::dmat4(1.0), {}, {}, {}};
    Object large{Sphere{{0, 0, 0}, 1.0}, glm::dmat4(1.0), {}, {}, {}};
    const int smallLevel = autoTessellationLevel(small, camera, 512, 512);
    const int largeLevel = autoTessellationLevel(large, camera, 512, 512);
    EXPECT_LT(smallLevel, largeLevel);
    EXPECT_GT(autoTessellationLevel(large, camera, 2048, 512), largeLevel);
    // The textbook sphere spans ~220 px of radius: a chord of 2·level segments
    // must stray less than half a pixel: r·(1 − cos(π / (2·level))) ≤ ½.
    const double radiusPixels = 512.0 / (2.0 * 2.0 * std::tan(glm::radians(22.5)));  // nearest depth 2
    EXPECT_LE(radiusPixels * (1.0 - std::cos(glm::pi<double>() / (2.0 * largeLevel))), 0.5);
    EXPECT_GT(radiusPixels * (1.0 - std::cos(glm::pi<double>() / (2.0 * (largeLevel - 1)))), 0.5);
}

}  // namespace
}  // namespace phongd

namespace phongd {
namespace {

TEST(Culling, BoundingSpheresHoldEveryVertex) {
    const glm::dmat4 sheared = glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0.8, 1, 0, 0), glm::dvec4(0, 0.5, 2, 0),
                                          glm::dvec4(3, -1, 2, 1));
    TriangleMesh mesh{{5, 5, 5, 7, 5, 5, 5, 9, 6}, {}, {0, 1, 2}};
    for (const Shape& shape : {Shape{Sphere{{1, 2, 3}, 2.0}}, Shape{Plane{}}, Shape{Box{{0, 1, 0}, {1, 2, 3}}},
                               Shape{Cylinder{}}, Shape{Torus{{0, 0, 0}, 1.0, 0.4}}, Shape{mesh}}) {
        const Object object{shape, sheared, {}, {}, {}};
        const BoundingSphere bound = worldBoundingSphere(object);
        const glm::dmat4 worldFromUnit = object.worldFromObject * shapeFromUnit(shape);
        const MeshData data = tessellate(shape, 12);
        for (std::uint32_t v = 0; v < data.vertexCount(); ++v) {
            const glm::dvec3 p(worldFromUnit * glm::dvec4(vertexAt(data.positions, v), 1.0));
            ASSERT_LE(glm::length(p - bound.center), bound.radius + 1e-9) << "shape " << shape.index();
        }
    }
}

TEST(Culling, OnlySpheresWhollyOutsideTheViewAreCulled) {
    const ViewTransform view = makeViewTransform(Camera{}, 512, 512);  // at (0, 0, 3), looking at the origin
    EXPECT_TRUE(view.mayBeVisible({0, 0, 0}, 1.0));
    EXPECT_FALSE(view.mayBeVisible({0, 0, 6}, 1.0));     // behind the camera
    EXPECT_FALSE(view.mayBeVisible({50, 0, 0}, 1.0));    // far to the side
    EXPECT_FALSE(view.mayBeVisible({0, 0, -200}, 1.0));  // past the far plane (100)
    // The right edge of the view at depth 3 is x = 3·tan(22.5°) = 1.243: a unit
    // sphere centred just beyond it still reaches in.
    EXPECT_TRUE(view.mayBeVisible({2.0, 0, 0}, 1.0));
}

}  // namespace
}  // namespace phongd
