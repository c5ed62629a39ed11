#include "GpuMesh.h"

#include <algorithm>
#include <cstdint>

namespace phongd {

namespace {

// Allocates `bytes` in the buffer (filled from `data` where given) and points
// the attribute at it.
void allocateAttribute(const GLFunctions& gl, const GLBuffer& buffer, GLuint location, std::size_t bytes,
                       const void* data, GLint components = 3) {
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer.id());
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(location);
    gl.VertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
}

void uploadAttribute(const GLFunctions& gl, const GLBuffer& buffer, GLuint location,
                     const std::vector<float>& data, GLint components = 3) {
    allocateAttribute(gl, buffer, location, data.size() * sizeof(float), data.data(), components);
}

template <typename T>
void writeAt(const GLFunctions& gl, GLenum target, const GLBuffer& buffer, std::size_t offsetElements,
             const std::vector<T>& data) {
    gl.BindBuffer(target, buffer.id());
    gl.BufferSubData(target, static_cast<GLintptr>(offsetElements * sizeof(T)),
                     static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data());
}

// Floats per triangle of the flat form: position, normal and face centre of
// each of its three corners, and their texture coordinates where the mesh has them.
std::size_t flatFloatsPerTriangle(const MeshData& mesh) { return 27 + (mesh.texcoords.empty() ? 0 : 6); }

}  // namespace

std::size_t GpuMesh::bytesFor(const MeshData& mesh, MeshForm form) {
    if (form == MeshForm::Flat) {
        return mesh.triangleCount() * (flatFloatsPerTriangle(mesh) * sizeof(float) + 3 * sizeof(std::uint32_t));
    }
    return (mesh.positions.size() + mesh.normals.size() + mesh.faceCenters.size() + mesh.texcoords.size()) *
               sizeof(float) +
           mesh.indices.size() * sizeof(std::uint32_t);
}

GpuMesh::GpuMesh(const GLFunctions& gl, const MeshData& mesh, MeshForm form)
    : m_gl(gl), m_vertexArray(gl), m_positions(gl), m_normals(gl), m_indices(gl), m_indexCount(mesh.indices.size()) {
    gl.BindVertexArray(m_vertexArray.id());
    if (form == MeshForm::AsGiven) {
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
    } else {
        // The buffers at their full size first, then filled a chunk of the
        // flat form at a time; the chunk's indices are shifted to where its
        // vertices land (the flat form's indices are 0, 1, 2, …).
        const std::size_t triangles = mesh.triangleCount();
        const std::size_t cornerBytes = triangles * 9 * sizeof(float);
        const bool textured = !mesh.texcoords.empty();
        allocateAttribute(gl, m_positions, 0, cornerBytes, nullptr);
        allocateAttribute(gl, m_normals, 1, cornerBytes, nullptr);
        m_faceCenters = GLBuffer(gl);
        allocateAttribute(gl, m_faceCenters, 2, cornerBytes, nullptr);
        if (textured) {
            m_texcoords = GLBuffer(gl);
            allocateAttribute(gl, m_texcoords, 3, triangles * 6 * sizeof(float), nullptr, 2);
        }
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_indices.id());
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles * 3 * sizeof(std::uint32_t)),
                      nullptr, GL_STATIC_DRAW);
        for (std::size_t first = 0; first < triangles; first += kFlatChunkTriangles) {
            MeshData part = flatten(mesh, first, std::min(kFlatChunkTriangles, triangles - first));
            m_stagingBytes = std::max(m_stagingBytes, heapBytes(part));
            const auto base = static_cast<std::uint32_t>(3 * first);
            for (std::uint32_t& index : part.indices) index += base;
            writeAt(gl, GL_ARRAY_BUFFER, m_positions, 9 * first, part.positions);
            writeAt(gl, GL_ARRAY_BUFFER, m_normals, 9 * first, part.normals);
            writeAt(gl, GL_ARRAY_BUFFER, m_faceCenters, 9 * first, part.faceCenters);
            if (textured) writeAt(gl, GL_ARRAY_BUFFER, m_texcoords, 6 * first, part.texcoords);
            writeAt(gl, GL_ELEMENT_ARRAY_BUFFER, m_indices, 3 * first, part.indices);
        }
        m_indexCount = 3 * triangles;
    }
    gl.BindVertexArray(0);
    m_bytes = bytesFor(mesh, form);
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
