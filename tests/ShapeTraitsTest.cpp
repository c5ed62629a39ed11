// One traits struct per shape (geometry/ShapeTraits.h): every alternative of
// Shape has each member, and each member says what the tessellation builds.
// No GL.
#include "ShapeTraits.h"
#include "Tessellation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <variant>

namespace phongd {
namespace {

// True where ShapeTraits<S> is defined with every member ShapeTraits.h lists.
// ShapeTraits<S> with no specialisation is an incomplete type, and naming a
// member of it here is a substitution failure, not an error: so a shape
// without traits reads false, which the visits in ShapeTraits.cpp turn into a
// compile error.
template <class S, class = void>
struct HasShapeTraits : std::false_type {};
template <class S>
struct HasShapeTraits<
    S, std::void_t<decltype(ShapeTraits<S>::form), decltype(ShapeTraits<S>::curvesOneWay),
                   decltype(ShapeTraits<S>::unitBound(std::declval<const S&>())),
                   decltype(ShapeTraits<S>::triangles(std::declval<const S&>(), 1)),
                   decltype(ShapeTraits<S>::normalTurn(std::declval<const S&>(), 1)),
                   decltype(ShapeTraits<S>::cellSize(std::declval<const S&>(), 1.0, 1)),
                   decltype(ShapeTraits<S>::rayTests(std::declval<const S&>(), 1LL))>> : std::true_type {};

template <class Variant>
struct EveryAlternativeHasTraits;
template <class... S>
struct EveryAlternativeHasTraits<std::variant<S...>> : std::conjunction<HasShapeTraits<S>...> {};

static_assert(EveryAlternativeHasTraits<Shape>::value,
              "every alternative of Shape needs a complete ShapeTraits<S> specialisation (geometry/ShapeTraits.h)");
struct NotAShape {};
static_assert(!HasShapeTraits<NotAShape>::value, "a type with no specialisation has no traits: the visits refuse it");

std::vector<Shape> primitives() { return {Sphere{}, Plane{}, Box{}, Cylinder{}, Torus{}}; }

glm::dvec3 at(const std::vector<float>& data, std::uint32_t index) {
    return {data[3 * index], data[3 * index + 1], data[3 * index + 2]};
}

double angle(const glm::dvec3& a, const glm::dvec3& b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0));
}

TEST(ShapeTraits, FormsAsThePlannerTreatsThem) {
    EXPECT_EQ(shapeForm(Sphere{}), ShapeForm::Curved);
    EXPECT_EQ(shapeForm(Cylinder{}), ShapeForm::Curved);
    EXPECT_EQ(shapeForm(Torus{}), ShapeForm::Curved);
    EXPECT_EQ(shapeForm(Plane{}), ShapeForm::Planar);
    EXPECT_EQ(shapeForm(Box{}), ShapeForm::Planar);
    EXPECT_EQ(shapeForm(TriangleMesh{}), ShapeForm::Mesh);
    // Only the cylinder bends around one axis alone.
    for (const Shape& shape : primitives()) {
        EXPECT_EQ(curvesOneWay(shape), std::holds_alternative<Cylinder>(shape)) << "shape " << shape.index();
    }
}

// A planar shape's tessellation has one normal per triangle; a curved one's
// normal turns across its triangles.
TEST(ShapeTraits, PlanarFormsHaveAConstantNormalPerTriangle) {
    for (const Shape& shape : primitives()) {
        const MeshData mesh = tessellate(shape, 4);
        double largest = 0.0;
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            const glm::dvec3 a = at(mesh.normals, mesh.indices[3 * t]), b = at(mesh.normals, mesh.indices[3 * t + 1]),
                             c = at(mesh.normals, mesh.indices[3 * t + 2]);
            largest = std::max({largest, angle(a, b), angle(b, c), angle(c, a)});
        }
        if (shapeForm(shape) == ShapeForm::Planar) {
            EXPECT_LT(largest, 1e-6) << "shape " << shape.index();
        } else {
            EXPECT_GT(largest, 0.1) << "shape " << shape.index();
        }
    }
}

// The normal turn is one segment's step: every triangle of a curved shape
// has an edge that turns no further (the edges along the tessellation's grid
// lines), and some edge turns that far.
TEST(ShapeTraits, NormalTurnIsOneSegmentOfTheTessellation) {
    for (const Shape& shape : primitives()) {
        for (int level : {1, 2, 3, 8, 17}) {
            const double turn = normalTurn(shape, level);
            if (shapeForm(shape) == ShapeForm::Planar) {
                EXPECT_EQ(turn, 0.0);
                continue;
            }
            const MeshData mesh = tessellate(shape, level);
            double largestEdge = 0.0, largestShortest = 0.0;
            for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
                const glm::dvec3 a = at(mesh.normals, mesh.indices[3 * t]), b = at(mesh.normals, mesh.indices[3 * t + 1]),
                                 c = at(mesh.normals, mesh.indices[3 * t + 2]);
                const double ab = angle(a, b), bc = angle(b, c), ca = angle(c, a);
                largestEdge = std::max({largestEdge, ab, bc, ca});
                largestShortest = std::max(largestShortest, std::min({ab, bc, ca}));
            }
            // 1e-6: the tessellation's normals are floats.
            EXPECT_LE(largestShortest, turn + 1e-6) << "shape " << shape.index() << " level " << level;
            EXPECT_LE(turn, largestEdge + 1e-6) << "shape " << shape.index() << " level " << level;
        }
    }
    EXPECT_EQ(normalTurn(TriangleMesh{}, 5), 0.0);  // its own normals: MeshFacts.h measures them
}

// The unit bound holds every vertex tessellate() builds in the unit frame.
TEST(ShapeTraits, UnitBoundHoldsTheTessellation) {
    TriangleMesh mesh;
    mesh.positions = {3, 0, 0, 5, 1, 0, 4, 0, -2};
    mesh.indices = {0, 1, 2};
    std::vector<Shape> shapes = primitives();
    shapes.push_back(mesh);
    for (const Shape& shape : shapes) {
        const BoundingSphere bound = unitBound(shape);
        const MeshData tessellated = tessellate(shape, 6);
        double farthest = 0.0;
        for (std::uint32_t v = 0; v < tessellated.vertexCount(); ++v) {
            farthest = std::max(farthest, glm::length(at(tessellated.positions, v) - bound.center));
        }
        EXPECT_LE(farthest, bound.radius * (1.0 + 1e-6)) << "shape " << shape.index();
        EXPECT_GT(farthest, 0.95 * bound.radius) << "shape " << shape.index() << ": a loose bound";
    }
}

// A flat face's cell: the spacing of the tessellation's grid, scaled.
TEST(ShapeTraits, CellSizeIsTheGridSpacingOfAFlatFace) {
    for (const Shape& shape : {Shape{Plane{}}, Shape{Box{}}}) {
        for (int level : {1, 3, 8}) {
            const MeshData mesh = tessellate(shape, level);
            double shortest = 1e30;
            for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
                for (int k = 0; k < 3; ++k) {
                    const double length = glm::length(at(mesh.positions, mesh.indices[3 * t + k]) -
                                                      at(mesh.positions, mesh.indices[3 * t + (k + 1) % 3]));
                    shortest = std::min(shortest, length);
                }
            }
            EXPECT_NEAR(cellSize(shape, 1.0, level), shortest, 1e-6) << "shape " << shape.index() << " level " << level;
            EXPECT_NEAR(cellSize(shape, 2.5, level), 2.5 * shortest, 1e-6);
        }
    }
    for (const Shape& shape : {Shape{Sphere{}}, Shape{Cylinder{}}, Shape{Torus{}}, Shape{TriangleMesh{}}}) {
        EXPECT_EQ(cellSize(shape, 1.0, 4), 0.0) << "shape " << shape.index() << " has no flat cells";
    }
}

TEST(ShapeTraits, RayTestsGrowWithAMeshsTreeOnly) {
    for (const Shape& shape : primitives()) EXPECT_EQ(rayTests(shape, 100000), 1.0);
    EXPECT_DOUBLE_EQ(rayTests(TriangleMesh{}, 1024), 20.0);  // two per level of a tree over 2^10 triangles
    EXPECT_DOUBLE_EQ(rayTests(TriangleMesh{}, 1), 2.0);
}

}  // namespace
}  // namespace phongd
