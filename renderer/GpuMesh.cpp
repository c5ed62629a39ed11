#include "GpuMesh.h"

#include <cstdint>

namespace phongd {

namespace {

void uploadAttribute(const GLFunctions& gl, const GLBuffer& buffer, GLuint location,
                     const std::vector<float>& data, GLint components = 3) {
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer.id());
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                  GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(location);
    gl.VertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
}

}  // namespace

GpuMesh::GpuMesh(const GLFunctions& gl, const MeshData& mesh)
    : m_gl(gl), m_vertexArray(gl), m_positions(gl), m_normals(gl), m_indices(gl), m_indexCount(mesh.indices.size()) {
    gl.BindVertexArray(m_vertexArray.id());
    uploadAttribute(gl, m_positions, 0, mesh.positions);
    uploadAttribute(gl, m_normals, 1, mesh.normals);
    if (!mesh.faceCenters.empty()) {
        m_faceCenters = GLBuffer(gl);
        uploadAttribute(gl, m_faceCenters, 2, mesh.faceCenters);
    }
    if (!mesh.texcoords.empty()) {
        m_texcoords = GLBuffer(gl);
        uploadAttribute(gl, m_texcoords, 3, mesh.texcoords, 2);
    }
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_indices.id());
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                  mesh.indices.data(), GL_STATIC_DRAW);
    gl.BindVertexArray(0);
    m_bytes = (mesh.positions.size() + mesh.normals.size() + mesh.faceCenters.size() + mesh.texcoords.size()) * sizeof(float) +
              mesh.indices.size() * sizeof(std::uint32_t);
    checkGLError(gl, "uploading a mesh");  // a large inline mesh can exhaust memory
}

void GpuMesh::draw() const {
    m_gl.BindVertexArray(m_vertexArray.id());
    m_gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(m_indexCount), GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::draw(std::size_t firstTriangle, std::size_t count) const {
    m_gl.BindVertexArray(m_vertexArray.id());
    const std::uintptr_t offset = firstTriangle * 3 * sizeof(std::uint32_t);
    m_gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(count * 3), GL_UNSIGNED_INT,
                      reinterpret_cast<const void*>(offset));
}

}  // namespace phongd
