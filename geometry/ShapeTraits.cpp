#include "ShapeTraits.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace phongd {

namespace {

constexpr double kPi = glm::pi<double>();

// The traits of a visited alternative (a const reference to it).
template <class S>
using TraitsOf = ShapeTraits<std::decay_t<S>>;

}  // namespace

int sphereStacks(int level) { return std::max(level, 2); }
int aroundSegments(int level) { return std::max(2 * level, 3); }
int cylinderRows(int level) { return std::max(level / 2, 1); }
int torusMinorSegments(int level) { return std::max(level, 3); }

// --- Sphere: latitude stacks × longitude slices, one triangle per cell at the poles.
BoundingSphere ShapeTraits<Sphere>::unitBound(const Sphere&) { return {glm::dvec3(0.0), 1.0}; }
long long ShapeTraits<Sphere>::triangles(const Sphere&, int level) {
    const long long stacks = sphereStacks(level), slices = aroundSegments(level);
    return slices * (2 * stacks - 2);
}
double ShapeTraits<Sphere>::normalTurn(const Sphere&, int level) {
    const double L = std::max(level, 1);
    return std::max(kPi / std::max(L, 2.0), 2.0 * kPi / std::max(2.0 * L, 3.0));
}
double ShapeTraits<Sphere>::cellSize(const Sphere&, double, int) { return 0.0; }
double ShapeTraits<Sphere>::rayTests(const Sphere&, long long) { return 1.0; }

// --- Plane: the unit square [-½, ½]² in level × level cells.
BoundingSphere ShapeTraits<Plane>::unitBound(const Plane&) { return {glm::dvec3(0.0), std::sqrt(0.5)}; }  // a corner
long long ShapeTraits<Plane>::triangles(const Plane&, int level) {
    const long long L = std::max(level, 1);
    return 2 * L * L;
}
double ShapeTraits<Plane>::normalTurn(const Plane&, int) { return 0.0; }
double ShapeTraits<Plane>::cellSize(const Plane&, double worldScale, int level) { return worldScale / std::max(level, 1); }
double ShapeTraits<Plane>::rayTests(const Plane&, long long) { return 1.0; }

// --- Box: the unit cube [-½, ½]³, each face in level × level cells.
BoundingSphere ShapeTraits<Box>::unitBound(const Box&) { return {glm::dvec3(0.0), std::sqrt(0.75)}; }  // a corner
long long ShapeTraits<Box>::triangles(const Box&, int level) {
    const long long L = std::max(level, 1);
    return 12 * L * L;
}
double ShapeTraits<Box>::normalTurn(const Box&, int) { return 0.0; }
double ShapeTraits<Box>::cellSize(const Box&, double worldScale, int level) { return worldScale / std::max(level, 1); }
double ShapeTraits<Box>::rayTests(const Box&, long long) { return 1.0; }

// --- Cylinder: radius 1, y in [-½, ½], slices around, rows along, capped.
BoundingSphere ShapeTraits<Cylinder>::unitBound(const Cylinder&) { return {glm::dvec3(0.0), std::sqrt(1.25)}; }  // the rim
long long ShapeTraits<Cylinder>::triangles(const Cylinder&, int level) {
    const long long slices = aroundSegments(level), rows = cylinderRows(level);
    return 2 * slices * rows + 2 * (slices + 2 * slices * (rows - 1));
}
double ShapeTraits<Cylinder>::normalTurn(const Cylinder&, int level) {
    const double L = std::max(level, 1);
    return 2.0 * kPi / std::max(2.0 * L, 3.0);
}
double ShapeTraits<Cylinder>::cellSize(const Cylinder&, double, int) { return 0.0; }
double ShapeTraits<Cylinder>::rayTests(const Cylinder&, long long) { return 1.0; }

// --- Torus: major radius 1, the tube minor/major, segments around both circles.
BoundingSphere ShapeTraits<Torus>::unitBound(const Torus& torus) {
    return {glm::dvec3(0.0), 1.0 + torus.minorRadius / torus.majorRadius};
}
long long ShapeTraits<Torus>::triangles(const Torus&, int level) {
    return 2LL * aroundSegments(level) * torusMinorSegments(level);
}
double ShapeTraits<Torus>::normalTurn(const Torus&, int level) {
    const double L = std::max(level, 1);
    return std::max(2.0 * kPi / std::max(L, 3.0), 2.0 * kPi / std::max(2.0 * L, 3.0));
}
double ShapeTraits<Torus>::cellSize(const Torus&, double, int) { return 0.0; }
double ShapeTraits<Torus>::rayTests(const Torus&, long long) { return 1.0; }

// --- Inline mesh: as given, in its own frame; levels ignored.
BoundingSphere ShapeTraits<TriangleMesh>::unitBound(const TriangleMesh& mesh) {
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
        const glm::dvec3 p(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return BoundingSphere{(lo + hi) / 2.0, glm::length(hi - lo) / 2.0};
}
long long ShapeTraits<TriangleMesh>::triangles(const TriangleMesh& mesh, int) {
    return static_cast<long long>(mesh.indices.size() / 3);
}
double ShapeTraits<TriangleMesh>::normalTurn(const TriangleMesh&, int) { return 0.0; }  // its own: MeshFacts.h
double ShapeTraits<TriangleMesh>::cellSize(const TriangleMesh&, double, int) { return 0.0; }  // its edge: MeshFacts.h
// The reference's BVH: about two tests per level of a tree over its triangles.
double ShapeTraits<TriangleMesh>::rayTests(const TriangleMesh&, long long triangles) {
    return 2.0 * std::log2(double(std::max<long long>(triangles, 2)));
}

// --- Through the Shape variant: each visit instantiates the member for every alternative.
ShapeForm shapeForm(const Shape& shape) {
    return std::visit([](const auto& s) { return TraitsOf<decltype(s)>::form; }, shape);
}
bool curvesOneWay(const Shape& shape) {
    return std::visit([](const auto& s) { return TraitsOf<decltype(s)>::curvesOneWay; }, shape);
}
BoundingSphere unitBound(const Shape& shape) {
    return std::visit([](const auto& s) { return TraitsOf<decltype(s)>::unitBound(s); }, shape);
}
long long triangleCount(const Shape& shape, int level) {
    return std::visit([&](const auto& s) { return TraitsOf<decltype(s)>::triangles(s, level); }, shape);
}
double normalTurn(const Shape& shape, int level) {
    return std::visit([&](const auto& s) { return TraitsOf<decltype(s)>::normalTurn(s, level); }, shape);
}
double cellSize(const Shape& shape, double worldScale, int level) {
    return std::visit([&](const auto& s) { return TraitsOf<decltype(s)>::cellSize(s, worldScale, level); }, shape);
}
double rayTests(const Shape& shape, long long triangles) {
    return std::visit([&](const auto& s) { return TraitsOf<decltype(s)>::rayTests(s, triangles); }, shape);
}

}  // namespace phongd
