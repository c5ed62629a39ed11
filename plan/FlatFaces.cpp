#include "FlatFaces.h"

#include "Tessellation.h"

#include <cmath>
#include <utility>

namespace phongd {

namespace {

// The flat faces of a plane or a box, each a square of the unit form
// (Tessellation.cpp's unitPlane and unitBox: [-½, ½] on each axis) carried to
// the world.
std::vector<FlatFace> primitiveFaces(const Object& object) {
    std::vector<glm::dvec3> unitNormals;  // outward, each the centre of its face
    if (std::holds_alternative<Plane>(object.shape)) {
        unitNormals.emplace_back(0.0, 1.0, 0.0);
    } else {
        for (int axis = 0; axis < 3; ++axis) {
            for (double sign : {-1.0, 1.0}) {
                glm::dvec3 normal(0.0);
                normal[axis] = sign;
                unitNormals.push_back(normal);
            }
        }
    }
    const bool plane = std::holds_alternative<Plane>(object.shape);
    const glm::dmat4 worldFromUnit = object.worldFromObject * shapeFromUnit(object.shape);
    const glm::dmat3 normalFromUnit = glm::transpose(glm::inverse(glm::dmat3(worldFromUnit)));
    std::vector<FlatFace> faces;
    for (const glm::dvec3& normal : unitNormals) {
        const int axis = normal.x != 0.0 ? 0 : normal.y != 0.0 ? 1 : 2;
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        FlatFace face;
        face.normal = glm::normalize(normalFromUnit * normal);
        for (const auto& [s, t] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
            glm::dvec3 corner = plane ? glm::dvec3(0.0) : 0.5 * normal;
            corner[a] = s;
            corner[b] = t;
            face.corners.emplace_back(worldFromUnit * glm::dvec4(corner, 1.0));
        }
        faces.push_back(face);
    }
    return faces;
}

// A small mesh whose every triangle is shaded with its own plane's normal
// (its vertex normals, given or computed, all along it): each triangle a
// face. None where some triangle's normals turn, or the mesh is large.
std::vector<FlatFace> meshFaces(const Object& object, const TriangleMesh& mesh) {
    const std::size_t triangles = mesh.indices.size() / 3;
    if (triangles == 0 || triangles > kMostFlatTriangles) return {};
    auto vertex = [&](std::uint32_t i) {
        return glm::dvec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
    };
    constexpr double kAlong = 1.0 - 1e-9;  // cosine: the same direction up to float rounding
    std::vector<glm::dvec3> planeNormals;
    for (std::size_t t = 0; t < triangles; ++t) {
        const glm::dvec3 a = vertex(mesh.indices[3 * t]), b = vertex(mesh.indices[3 * t + 1]), c = vertex(mesh.indices[3 * t + 2]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        if (!(glm::length(n) > 0.0)) return {};
        planeNormals.push_back(glm::normalize(n));
    }
    for (std::size_t t = 0; t < triangles; ++t) {
        if (mesh.normals.empty()) {
            // Computed normals are averages of the triangles' own: all of one
            // direction only where every triangle faces it.
            if (glm::dot(planeNormals[t], planeNormals[0]) < kAlong) return {};
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = mesh.indices[3 * t + k];
            const glm::dvec3 given(mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]);
            if (!(glm::length(given) > 0.0) || std::abs(glm::dot(glm::normalize(given), planeNormals[t])) < kAlong) return {};
        }
    }
    const glm::dmat3 normalFromObject = glm::transpose(glm::inverse(glm::dmat3(object.worldFromObject)));
    std::vector<FlatFace> faces;
    for (std::size_t t = 0; t < triangles; ++t) {
        FlatFace face;
        face.normal = glm::normalize(normalFromObject * planeNormals[t]);
        for (int k = 0; k < 3; ++k) face.corners.emplace_back(object.worldFromObject * glm::dvec4(vertex(mesh.indices[3 * t + k]), 1.0));
        faces.push_back(face);
    }
    return faces;
}

}  // namespace

std::vector<FlatFace> flatFaces(const Object& object) {
    if (std::holds_alternative<Plane>(object.shape) || std::holds_alternative<Box>(object.shape)) return primitiveFaces(object);
    if (const auto* mesh = std::get_if<TriangleMesh>(&object.shape)) return meshFaces(object, *mesh);
    return {};
}

}  // namespace phongd
