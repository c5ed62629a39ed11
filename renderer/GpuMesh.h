#pragma once
// A MeshData uploaded to GL: vertex array, attribute buffers, index buffer.
#include "GLObjects.h"
#include "Tessellation.h"

namespace phongd {

class GpuMesh {
public:
    // Uploads on the current context. Attribute locations follow surface.vert:
    // 0 position, 1 normal, 2 face centre (flat meshes only).
    GpuMesh(const GLFunctions& gl, const MeshData& mesh);

    void draw() const;

private:
    const GLFunctions& m_gl;
    GLVertexArray m_vertexArray;
    GLBuffer m_positions;
    GLBuffer m_normals;
    GLBuffer m_faceCenters;
    GLBuffer m_indices;
    std::size_t m_indexCount = 0;
};

}  // namespace phongd
