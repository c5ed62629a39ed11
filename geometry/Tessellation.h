#pragma once
// Triangle meshes for every shape of the scene: the primitives tessellated at a
// level, inline meshes as given (normals computed when missing), and the
// "flat" form in which each triangle carries its own face normal.
#include "Scene.h"

#include <cstdint>
#include <vector>

namespace phongd {

struct MeshData {
    std::vector<float> positions;    // x, y, z per vertex
    std::vector<float> normals;      // x, y, z per vertex, unit (or zero where degenerate)
    std::vector<float> faceCenters;  // flat meshes only: the triangle's centroid per vertex
    std::vector<float> texcoords;    // u, v per vertex, where the mesh has them (TriangleMesh::texcoords)
    std::vector<std::uint32_t> indices;

    std::size_t vertexCount() const { return positions.size() / 3; }
    std::size_t triangleCount() const { return indices.size() / 3; }
};

// The primitive in a canonical unit form; unitToShape() places it. Level ≥ 1;
// an inline mesh ignores it.
MeshData tessellate(const Shape& shape, int level);

// Maps the canonical form of tessellate() to the shape's own frame (centre,
// radius, size, the plane's normal).
glm::dmat4 shapeFromUnit(const Shape& shape);

// A sphere in world space that holds the whole object: for culling.
struct BoundingSphere {
    glm::dvec3 center{0.0};
    double radius = 0.0;
};
BoundingSphere worldBoundingSphere(const Object& object);

// Any unit vector perpendicular to the unit vector n; the same one for the
// same n, so the frames built on it (a plane's edges, a disk light's samples)
// are the same on every renderer.
glm::dvec3 perpendicular(const glm::dvec3& n);

// What tessellate() will produce, without producing it: for limits (each
// shape's ShapeTraits<S>::triangles, ShapeTraits.h).
long long triangleCount(const Shape& shape, int level);

// Each triangle with its own three vertices, the face normal and the centroid.
MeshData flatten(const MeshData& mesh);
// The same for triangles [firstTriangle, firstTriangle + count) alone, indexed
// from 0: a part of the flat form, so it can be built and uploaded a part at a
// time (GpuMesh) instead of whole beside the mesh it comes from.
MeshData flatten(const MeshData& mesh, std::size_t firstTriangle, std::size_t count);

// Bytes a MeshData holds on the heap (its vectors' capacities).
std::size_t heapBytes(const MeshData& mesh);

// The level "auto" picks for an object: the coarsest whose curved silhouettes
// stay within half a pixel of the true surface, from the object's projected size.
int autoTessellationLevel(const Object& object, const Camera& camera, int imageHeight, int maxLevel);

}  // namespace phongd
