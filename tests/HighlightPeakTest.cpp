// The highlight's peak on a flat face or a cylinder (plan/HighlightPeak.h)
// against the highlight itself: random boxes, planes, flat meshes and
// cylinders, placed, turned and stretched,
// under random rect and disk lights, seen by random perspective and
// orthographic cameras, Phong and Blinn: the highlight S of DESIGN.md §1 at
// many points of each face lit from many points of the light is never above
// the bound; and the bound is not vacuous (it is below its height on most
// faces, within 2× of the largest S found on some).
#include "HighlightPeak.h"
#include "FlatFaces.h"
#include "AreaLightSampling.h"
#include "Tessellation.h"

#include "RandomDraw.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace phongd {
namespace {

using Draw = test::RandomDraw;

// S at the point x of a face with unit normal n (flipped toward the eye, as
// two-sided lighting does) lit from the light point p: 0 where N·L ≤ 0.
double highlightAt(const glm::dvec3& x, glm::dvec3 n, const glm::dvec3& p, const Camera& camera, bool blinn,
                   double shininess) {
    const glm::dvec3 v = camera.projection == Projection::Orthographic ? glm::normalize(camera.position - camera.target)
                                                                        : glm::normalize(camera.position - x);
    if (glm::dot(n, v) < 0.0) n = -n;
    const glm::dvec3 l = glm::normalize(p - x);
    if (glm::dot(n, l) <= 0.0) return 0.0;
    const double c = blinn ? glm::dot(n, glm::normalize(l + v)) : glm::dot(2.0 * glm::dot(n, l) * n - l, v);
    return std::pow(std::max(c, 0.0), shininess);
}

// A square of side `side` in the xz-plane as two triangles, with its normals or without.
TriangleMesh meshQuad(double side, bool withNormals) {
    const float h = float(side / 2.0);
    TriangleMesh mesh;
    mesh.positions = {-h, 0.0f, -h, h, 0.0f, -h, h, 0.0f, h, -h, 0.0f, h};
    if (withNormals) mesh.normals = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
    mesh.indices = {0, 2, 1, 0, 3, 2};
    return mesh;
}

// The tessellation's mesh as a triangle mesh, each triangle with its own
// vertices and its plane's normal: a faceted solid.
TriangleMesh faceted(const MeshData& data) {
    TriangleMesh mesh;
    for (std::size_t t = 0; t < data.indices.size() / 3; ++t) {
        glm::dvec3 corner[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = data.indices[3 * t + k];
            corner[k] = glm::dvec3(data.positions[3 * i], data.positions[3 * i + 1], data.positions[3 * i + 2]);
        }
        const glm::dvec3 n = glm::normalize(glm::cross(corner[1] - corner[0], corner[2] - corner[0]));
        for (int k = 0; k < 3; ++k) {
            for (int axis = 0; axis < 3; ++axis) {
                mesh.positions.push_back(float(corner[k][axis]));
                mesh.normals.push_back(float(n[axis]));
            }
            mesh.indices.push_back(std::uint32_t(mesh.indices.size()));
        }
    }
    return mesh;
}

struct SurfacePoint {
    glm::dvec3 x, normal;
};

// Points over the object's surface in the world with the normals they are
// shaded with: a cylinder's exact ones (the side's across its axis, the
// caps'), else those of its triangles as drawn at level 1 (flat surfaces:
// each triangle's plane's), on a grid over each.
std::vector<SurfacePoint> surfacePoints(const Object& object) {
    const bool mesh = std::holds_alternative<TriangleMesh>(object.shape);
    const glm::dmat4 worldFromUnit = object.worldFromObject * (mesh ? glm::dmat4(1.0) : shapeFromUnit(object.shape));
    const glm::dmat3 normalFromUnit = glm::transpose(glm::inverse(glm::dmat3(worldFromUnit)));
    auto world = [&](const glm::dvec3& q, const glm::dvec3& n) {
        return SurfacePoint{glm::dvec3(worldFromUnit * glm::dvec4(q, 1.0)), glm::normalize(normalFromUnit * n)};
    };
    std::vector<SurfacePoint> points;
    if (std::holds_alternative<Cylinder>(object.shape)) {
        for (int i = 0; i < 72; ++i) {
            const double phi = 2.0 * M_PI * i / 72.0;
            const glm::dvec3 radial(std::sin(phi), 0.0, std::cos(phi));
            for (int j = 0; j <= 16; ++j) points.push_back(world(radial + glm::dvec3(0.0, j / 16.0 - 0.5, 0.0), radial));
            for (int j = 0; j <= 8; ++j) {
                for (double y : {-0.5, 0.5}) points.push_back(world(radial * (j / 8.0) + glm::dvec3(0.0, y, 0.0), {0.0, y, 0.0}));
            }
        }
        return points;
    }
    const MeshData data = tessellate(object.shape, 1);
    for (std::size_t t = 0; t < data.indices.size() / 3; ++t) {
        glm::dvec3 corner[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = data.indices[3 * t + k];
            corner[k] = glm::dvec3(data.positions[3 * i], data.positions[3 * i + 1], data.positions[3 * i + 2]);
        }
        const glm::dvec3 n = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
        for (int i = 0; i <= 16; ++i) {
            for (int j = 0; i + j <= 16; ++j) {
                points.push_back(world(corner[0] + (i / 16.0) * (corner[1] - corner[0]) + (j / 16.0) * (corner[2] - corner[0]), n));
            }
        }
    }
    return points;
}

TEST(HighlightPeakTest, BoundsTheHighlightEverywhereOnRandomFacesAndCylinders) {
    Draw draw{std::mt19937_64(20261221)};
    int faces = 0, belowHeight = 0, tight = 0;
    for (int trial = 0; trial < 500; ++trial) {
        Scene scene;
        scene.camera = draw.camera(trial % 4 == 3 ? Projection::Orthographic : Projection::Perspective, 2.0, 6.0);
        scene.render.specular = trial % 2 ? SpecularModel::Blinn : SpecularModel::Phong;
        const bool blinn = scene.render.specular == SpecularModel::Blinn;
        Object object;
        // A plane, a box, a mesh quad, a cube mesh with its faces' normals, a cylinder.
        const int kind = trial % 5;
        if (kind == 4) object.shape = Cylinder{glm::dvec3(0.0), draw.uniform(0.2, 0.8), draw.uniform(0.5, 2.0)};
        else if (kind == 0) object.shape = Plane{draw.inBox(-0.5, 0.5), draw.direction(), {draw.uniform(1.0, 4.0), draw.uniform(1.0, 4.0)}};
        else if (kind == 1) object.shape = Box{glm::dvec3(0.0), draw.inBox(0.3, 1.5)};
        else object.shape = kind == 2 ? meshQuad(draw.uniform(1.0, 3.0), trial % 8 < 4) : faceted(tessellate(Box{}, 1));
        glm::dmat4 placed = glm::translate(glm::dmat4(1.0), draw.inBox(-0.5, 0.5));
        placed = glm::rotate(placed, draw.uniform(0.0, 6.28), draw.direction());
        placed = glm::scale(placed, draw.inBox(0.5, 1.5));  // unequal: the normals go by the inverse transpose
        object.worldFromObject = placed;
        object.material.shininess = std::pow(10.0, draw.uniform(0.0, 2.5));
        AreaLight light;
        light.shape = trial % 5 < 3 ? AreaLight::Shape::Rect : AreaLight::Shape::Disk;
        light.center = draw.direction() * draw.uniform(1.5, 4.0);
        light.normal = -glm::normalize(light.center + draw.inBox(-0.5, 0.5));
        light.u = draw.inBox(-1.0, 1.0);
        light.v = glm::cross(light.normal, light.u);
        light.radius = draw.uniform(0.1, 1.0);
        light.samples = 64;
        const double peak = highlightPeak(scene, light, object);
        ASSERT_GE(peak, 0.0);
        ASSERT_LE(peak, 1.0);
        belowHeight += peak < 0.5;
        ++faces;

        // Points over every face, carried to the world as the tessellation
        // carries them: the primitive's unit form, or the mesh's triangles.
        const std::vector<glm::dvec3> lightPoints = areaLightSamples(light);
        double largest = 0.0;
        for (const SurfacePoint& point : surfacePoints(object)) {
            for (const glm::dvec3& p : lightPoints) {
                const double s = highlightAt(point.x, point.normal, p, scene.camera, blinn, object.material.shininess);
                largest = std::max(largest, s);
                ASSERT_LE(s, peak * (1.0 + 1e-9) + 1e-12)
                    << "trial " << trial << " kind " << kind << (blinn ? " blinn" : " phong")
                    << " n=" << object.material.shininess << ": S " << s << " over the bound " << peak;
            }
        }
        tight += largest > 0.01 && largest > 0.5 * peak;
    }
    // Not vacuous: the bound is under half the highlight's height on some
    // objects (a box has six faces, one of which mostly can mirror the
    // light: 138 of these 500), and within 2× of what the points find on
    // some (250).
    EXPECT_GT(belowHeight, faces / 10);
    EXPECT_GT(tight, faces / 10);
}

// A floor seen by an eye whose mirror image lines up with the light has its
// whole highlight; moved so that the light is far off that line, nothing.
TEST(HighlightPeakTest, AFloorMirrorsTheLightOrNot) {
    Scene scene;
    scene.camera.position = {0.0, 2.0, 2.0};
    scene.camera.target = {0.0, 0.0, 0.0};
    Object floor;
    floor.shape = Plane{glm::dvec3(0.0), {0.0, 1.0, 0.0}, {2.0, 2.0}};
    floor.material.shininess = 50.0;
    AreaLight light;
    light.center = {0.0, 2.0, -2.0};  // the eye's mirror (0, −2, 2) through the floor's centre reaches it
    light.u = {0.2, 0.0, 0.0};
    light.v = {0.0, 0.0, 0.2};
    EXPECT_DOUBLE_EQ(highlightPeak(scene, light, floor), 1.0);
    light.center = {0.0, 2.0, 6.0};  // behind the eye: the mirrored rays leave the floor toward −z
    EXPECT_LT(highlightPeak(scene, light, floor), 1e-3);
    // A small box's top under a light whose mirror image, seen from the
    // eye, covers it whole: the top's highlight is whole, though no corner
    // of the light lies over the top nor any edges cross.
    Object cube;
    cube.shape = Box{glm::dvec3(0.0), glm::dvec3(0.1)};
    cube.material.shininess = 50.0;
    light.center = {0.0, 2.0, -2.0};
    light.u = {6.0, 0.0, 0.0};
    light.v = {0.0, 0.0, 6.0};
    EXPECT_DOUBLE_EQ(highlightPeak(scene, light, cube), 1.0);
    // A sphere's normals point everywhere: nothing tighter is known.
    Object ball;
    ball.shape = Sphere{};
    EXPECT_DOUBLE_EQ(highlightPeak(scene, light, ball), 1.0);
}

// Which meshes are flat faces: a quad with or without its normals, a
// faceted cube; not a tetrahedron whose normals are computed (averaged
// across its edges, so they turn within each triangle), nor one whose given
// normals turn.
TEST(HighlightPeakTest, FlatMeshesAreThoseShadedWithTheirPlanes) {
    Object quad;
    quad.shape = meshQuad(2.0, true);
    EXPECT_EQ(flatFaces(quad).size(), 2u);
    quad.shape = meshQuad(2.0, false);
    EXPECT_EQ(flatFaces(quad).size(), 2u);
    Object cube;
    cube.shape = faceted(tessellate(Box{}, 1));
    EXPECT_EQ(flatFaces(cube).size(), 12u);
    TriangleMesh tetrahedron;
    tetrahedron.positions = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
    tetrahedron.indices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    Object smooth;
    smooth.shape = tetrahedron;
    EXPECT_TRUE(flatFaces(smooth).empty());
    tetrahedron.normals = tetrahedron.positions;  // each vertex's normal along it: they turn across every face
    smooth.shape = tetrahedron;
    EXPECT_TRUE(flatFaces(smooth).empty());
    Scene scene;
    AreaLight light;
    EXPECT_DOUBLE_EQ(highlightPeak(scene, light, smooth), 1.0);
    // Twice as many triangles as are looked at one by one: taken as curved.
    TriangleMesh large;
    for (std::size_t i = 0; i < 2 * kMostFlatTriangles; ++i) {
        const float x = float(i);
        const std::uint32_t first = std::uint32_t(large.positions.size() / 3);
        large.positions.insert(large.positions.end(), {x, 0, 0, x + 1, 0, 0, x, 0, 1});
        large.indices.insert(large.indices.end(), {first, first + 2, first + 1});
    }
    Object strip;
    strip.shape = large;
    EXPECT_TRUE(flatFaces(strip).empty());
}

}  // namespace
}  // namespace phongd
