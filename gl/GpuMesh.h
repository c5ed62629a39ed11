#pragma once
// A MeshData uploaded to GL: vertex array, attribute buffers, index buffer.
#include "GLObjects.h"
#include "Tessellation.h"

namespace phongd {

// What a GpuMesh holds of the MeshData it is made from: the mesh as given, or
// its flat form (flatten()), which has three vertices of its own per triangle.
enum class MeshForm { AsGiven, Flat };

class GpuMesh {
public:
    // Uploads on the current context. Attribute locations follow surface.vert:
    // 0 position, 1 normal, 2 face centre (flat meshes only), 3 texture coordinates (where given).
    // The flat form is built and uploaded kFlatChunkTriangles at a time, so
    // the only whole copy of it is the one GL holds: for a box at level 512,
    // 377 MB that would otherwise also sit on the heap while it is uploaded.
    GpuMesh(const GLFunctions& gl, const MeshData& mesh, MeshForm form = MeshForm::AsGiven);

    void draw() const;
    // Triangles [first, first + count) of the index buffer.
    void draw(std::size_t firstTriangle, std::size_t count) const;
    std::size_t triangleCount() const { return m_indexCount / 3; }
    // What its buffers hold: for the renderer's mesh cache.
    std::size_t bytes() const { return m_bytes; }
    // What bytes() will be for a GpuMesh made from this mesh in this form,
    // known before it is made (the cache makes room first).
    static std::size_t bytesFor(const MeshData& mesh, MeshForm form);
    // The most heap its construction held besides `mesh` and GL's copy (one
    // chunk of the flat form): for the renderer's count of mesh memory.
    std::size_t stagingBytes() const { return m_stagingBytes; }

    static constexpr std::size_t kFlatChunkTriangles = 65536;

private:
    const GLFunctions& m_gl;
    GLVertexArray m_vertexArray;
    GLBuffer m_positions;
    GLBuffer m_normals;
    GLBuffer m_faceCenters;
    GLBuffer m_texcoords;
    GLBuffer m_indices;
    std::size_t m_indexCount = 0;
    std::size_t m_bytes = 0;
    std::size_t m_stagingBytes = 0;
};

}  // namespace phongd
