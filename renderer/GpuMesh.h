#pragma once
// A MeshData uploaded to GL: vertex array, attribute buffers, index buffer.
#include "GLObjects.h"
#include "Tessellation.h"

namespace phongd {

class GpuMesh {
public:
    // Uploads on the current context. Attribute locations follow surface.vert:
    // 0 position, 1 normal, 2 face centre (flat meshes only), 3 texture coordinates (where given).
    GpuMesh(const GLFunctions& gl, const MeshData& mesh);

    void draw() const;
    // Triangles [first, first + count) of the index buffer.
    void draw(std::size_t firstTriangle, std::size_t count) const;
    std::size_t triangleCount() const { return m_indexCount / 3; }
    // What its buffers hold: for the renderer's mesh cache.
    std::size_t bytes() const { return m_bytes; }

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
};

}  // namespace phongd
