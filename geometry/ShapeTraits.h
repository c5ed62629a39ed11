#pragma once
// One traits struct per shape of the scene (Scene.h's Shape): what the
// tessellation, the bounds and the planner know of a shape, each fact in one
// place — its planner form, its bound, the triangles and the normal's turn at
// a tessellation level, a flat face's cell, how its surface curves.
//
// ShapeTraits<S> is declared and never defined: only its specialisations
// below exist. The functions at the end reach the traits through std::visit
// over Shape, which instantiates ShapeTraits<S>::member for every alternative
// S, so a shape added to Shape without a specialisation ("implicit
// instantiation of undefined template"), or with one that lacks a member
// ("no member named …"), does not compile. tests/ShapeTraitsTest.cpp pins it
// with a static_assert over every alternative.
#include "Scene.h"
#include "Tessellation.h"

namespace phongd {

// How the planner treats a shape (ErrorModel.h's ObjectAtView::Form).
enum class ShapeForm {
    Curved,  // sphere, cylinder, torus: the normal turns across every triangle
    Planar,  // plane, box: a constant normal per face, exact at any level
    Mesh,    // inline: as given, its level ignored
};

// The tessellation's segments at a level (level ≥ 1): the meshes tessellate()
// builds, the triangle counts and the normal turns below all read them.
int sphereStacks(int level);
int aroundSegments(int level);  // around a sphere's, a cylinder's or a torus's axis
int cylinderRows(int level);
int torusMinorSegments(int level);

template <class S>
struct ShapeTraits;  // no primary definition: see above

// Every specialisation has these members:
//   form                the planner's class of the shape
//   curvesOneWay        the surface bends around one axis only (a cylinder):
//                       its chord errs less than a doubly curved one's
//   unitBound(s)        a sphere holding the canonical unit form tessellate() builds
//   triangles(s, L)     what tessellate(s, L) produces, without producing it
//   normalTurn(s, L)    the largest angle (radians) the normal turns across one
//                       triangle at level L: 0 for flat faces, and for a mesh,
//                       whose own normals MeshFacts.h measures
//   cellSize(s, w, L)   a flat face's cell at level L in world units, for a unit
//                       form scaled by w at most: 0 where faces are not flat
//                       cells (a curved shape's triangle is its normal turn, a
//                       mesh's its longest edge, MeshFacts.h)
//   rayTests(s, T)      primitive tests a reference ray makes against it, drawn
//                       with T triangles: 1 for a closed-form primitive, a
//                       BVH descent for a mesh
template <>
struct ShapeTraits<Sphere> {
    static constexpr ShapeForm form = ShapeForm::Curved;
    static constexpr bool curvesOneWay = false;
    static BoundingSphere unitBound(const Sphere&);
    static long long triangles(const Sphere&, int level);
    static double normalTurn(const Sphere&, int level);
    static double cellSize(const Sphere&, double worldScale, int level);
    static double rayTests(const Sphere&, long long triangles);
};

template <>
struct ShapeTraits<Plane> {
    static constexpr ShapeForm form = ShapeForm::Planar;
    static constexpr bool curvesOneWay = false;
    static BoundingSphere unitBound(const Plane&);
    static long long triangles(const Plane&, int level);
    static double normalTurn(const Plane&, int level);
    static double cellSize(const Plane&, double worldScale, int level);
    static double rayTests(const Plane&, long long triangles);
};

template <>
struct ShapeTraits<Box> {
    static constexpr ShapeForm form = ShapeForm::Planar;
    static constexpr bool curvesOneWay = false;
    static BoundingSphere unitBound(const Box&);
    static long long triangles(const Box&, int level);
    static double normalTurn(const Box&, int level);
    static double cellSize(const Box&, double worldScale, int level);
    static double rayTests(const Box&, long long triangles);
};

template <>
struct ShapeTraits<Cylinder> {
    static constexpr ShapeForm form = ShapeForm::Curved;
    static constexpr bool curvesOneWay = true;
    static BoundingSphere unitBound(const Cylinder&);
    static long long triangles(const Cylinder&, int level);
    static double normalTurn(const Cylinder&, int level);
    static double cellSize(const Cylinder&, double worldScale, int level);
    static double rayTests(const Cylinder&, long long triangles);
};

template <>
struct ShapeTraits<Torus> {
    static constexpr ShapeForm form = ShapeForm::Curved;
    static constexpr bool curvesOneWay = false;
    static BoundingSphere unitBound(const Torus&);
    static long long triangles(const Torus&, int level);
    static double normalTurn(const Torus&, int level);
    static double cellSize(const Torus&, double worldScale, int level);
    static double rayTests(const Torus&, long long triangles);
};

template <>
struct ShapeTraits<TriangleMesh> {
    static constexpr ShapeForm form = ShapeForm::Mesh;
    static constexpr bool curvesOneWay = false;
    static BoundingSphere unitBound(const TriangleMesh&);
    static long long triangles(const TriangleMesh&, int level);
    static double normalTurn(const TriangleMesh&, int level);
    static double cellSize(const TriangleMesh&, double worldScale, int level);
    static double rayTests(const TriangleMesh&, long long triangles);
};

// The traits of whichever alternative the shape holds.
ShapeForm shapeForm(const Shape& shape);
bool curvesOneWay(const Shape& shape);
BoundingSphere unitBound(const Shape& shape);
// triangleCount(shape, level) is Tessellation.h's.
double normalTurn(const Shape& shape, int level);
double cellSize(const Shape& shape, double worldScale, int level);
double rayTests(const Shape& shape, long long triangles);

}  // namespace phongd
