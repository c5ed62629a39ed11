#include "Tessellation.h"

#include "CreasedNormals.h"
#include "Overloaded.h"
#include "ShapeTraits.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace phongd {

namespace {

constexpr double kPi = glm::pi<double>();

struct MeshBuilder {
    MeshData mesh;

    std::uint32_t vertex(glm::dvec3 p, glm::dvec3 n) {
        const auto index = static_cast<std::uint32_t>(mesh.vertexCount());
        for (int i = 0; i < 3; ++i) mesh.positions.push_back(static_cast<float>(p[i]));
        for (int i = 0; i < 3; ++i) mesh.normals.push_back(static_cast<float>(n[i]));
        return index;
    }
    // Counter-clockwise seen from the side the normals face.
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    }
    void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        triangle(a, b, c);
        triangle(a, c, d);
    }
    // A grid of (columns+1) × (rows+1) vertices over corner + s·u + t·v, facing u × v.
    void grid(glm::dvec3 corner, glm::dvec3 u, glm::dvec3 v, int columns, int rows) {
        const glm::dvec3 normal = glm::normalize(glm::cross(u, v));
        const auto first = static_cast<std::uint32_t>(mesh.vertexCount());
        for (int j = 0; j <= rows; ++j) {
            for (int i = 0; i <= columns; ++i) {
                vertex(corner + u * (double(i) / columns) + v * (double(j) / rows), normal);
            }
        }
        const auto stride = static_cast<std::uint32_t>(columns + 1);
        for (int j = 0; j < rows; ++j) {
            for (int i = 0; i < columns; ++i) {
                const std::uint32_t a = first + static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
                quad(a, a + 1, a + 1 + stride, a + stride);
            }
        }
    }
};

// Unit sphere: latitude stacks × longitude slices, one triangle per cell at the poles.
MeshData unitSphere(int level) {
    const int stacks = sphereStacks(level);
    const int slices = aroundSegments(level);
    MeshBuilder b;
    for (int j = 0; j <= stacks; ++j) {
        const double theta = kPi * j / stacks;  // from +y down
        for (int i = 0; i <= slices; ++i) {
            const double phi = 2.0 * kPi * i / slices;
            const glm::dvec3 p(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            b.vertex(p, p);
        }
    }
    const auto stride = static_cast<std::uint32_t>(slices + 1);
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const std::uint32_t a = static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
            const std::uint32_t below = a + stride;
            if (j != 0) b.triangle(a, below, a + 1);
            if (j != stacks - 1) b.triangle(a + 1, below, below + 1);
        }
    }
    return std::move(b.mesh);
}

// Unit square in the xz plane, [-½, ½]², facing +y.
MeshData unitPlane(int level) {
    MeshBuilder b;
    b.grid({-0.5, 0.0, 0.5}, {1.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, level, level);
    return std::move(b.mesh);
}

// Unit cube [-½, ½]³, each face a level × level grid facing outward.
MeshData unitBox(int level) {
    MeshBuilder b;
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    b.grid({-0.5, -0.5, 0.5}, x, y, level, level);    // +z
    b.grid({0.5, -0.5, -0.5}, -x, y, level, level);   // −z
    b.grid({0.5, -0.5, 0.5}, -z, y, level, level);    // +x
    b.grid({-0.5, -0.5, -0.5}, z, y, level, level);   // −x
    b.grid({-0.5, 0.5, 0.5}, x, -z, level, level);    // +y
    b.grid({-0.5, -0.5, -0.5}, x, z, level, level);   // −y
    return std::move(b.mesh);
}

// Unit cylinder: radius 1, y in [-½, ½], capped.
MeshData unitCylinder(int level) {
    const int slices = aroundSegments(level);
    const int rows = cylinderRows(level);
    MeshBuilder b;
    const auto stride = static_cast<std::uint32_t>(slices + 1);
    for (int j = 0; j <= rows; ++j) {
        const double y = -0.5 + double(j) / rows;
        for (int i = 0; i <= slices; ++i) {
            const double phi = 2.0 * kPi * i / slices;
            const glm::dvec3 n(std::sin(phi), 0.0, std::cos(phi));
            b.vertex({n.x, y, n.z}, n);
        }
    }
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < slices; ++i) {
            const std::uint32_t a = static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
            b.quad(a, a + 1, a + 1 + stride, a + stride);
        }
    }
    // Caps: rings of quads around a centre fan, so Gouraud has vertices inside them.
    for (int cap = 0; cap < 2; ++cap) {
        const double y = cap == 0 ? 0.5 : -0.5;
        const glm::dvec3 n(0.0, cap == 0 ? 1.0 : -1.0, 0.0);
        const std::uint32_t centre = b.vertex({0.0, y, 0.0}, n);
        const auto firstRing = static_cast<std::uint32_t>(b.mesh.vertexCount());
        for (int r = 1; r <= rows; ++r) {
            const double radius = double(r) / rows;
            for (int i = 0; i <= slices; ++i) {
                const double phi = 2.0 * kPi * i / slices;
                b.vertex({radius * std::sin(phi), y, radius * std::cos(phi)}, n);
            }
        }
        for (int i = 0; i < slices; ++i) {
            const std::uint32_t a = firstRing + static_cast<std::uint32_t>(i);
            if (cap == 0) b.triangle(centre, a, a + 1);
            else b.triangle(centre, a + 1, a);
        }
        for (int r = 1; r < rows; ++r) {
            for (int i = 0; i < slices; ++i) {
                const std::uint32_t a = firstRing + static_cast<std::uint32_t>(r - 1) * stride + static_cast<std::uint32_t>(i);
                if (cap == 0) b.quad(a, a + stride, a + stride + 1, a + 1);
                else b.quad(a, a + 1, a + stride + 1, a + stride);
            }
        }
    }
    return std::move(b.mesh);
}

// Torus about +y with major radius 1 and minor radius `ratio`.
MeshData unitTorus(int level, double ratio) {
    const int major = aroundSegments(level);
    const int minor = torusMinorSegments(level);
    MeshBuilder b;
    for (int j = 0; j <= major; ++j) {
        const double phi = 2.0 * kPi * j / major;
        const glm::dvec3 radial(std::sin(phi), 0.0, std::cos(phi));
        for (int i = 0; i <= minor; ++i) {
            const double theta = 2.0 * kPi * i / minor;
            const glm::dvec3 n = radial * std::cos(theta) + glm::dvec3(0.0, std::sin(theta), 0.0);
            b.vertex(radial + ratio * n, n);
        }
    }
    const auto stride = static_cast<std::uint32_t>(minor + 1);
    for (int j = 0; j < major; ++j) {
        for (int i = 0; i < minor; ++i) {
            const std::uint32_t a = static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
            b.quad(a, a + stride, a + stride + 1, a + 1);
        }
    }
    return std::move(b.mesh);
}

MeshData inlineMesh(const TriangleMesh& source) {
    MeshData mesh;
    mesh.positions = source.positions;
    mesh.indices = source.indices;
    mesh.texcoords = source.texcoords;
    if (source.normals.empty()) {
        mesh.normals = computedVertexNormals(mesh.positions, mesh.indices);
    } else {
        mesh.normals = source.normals;
    }
    return mesh;
}

}  // namespace

glm::dvec3 perpendicular(const glm::dvec3& n) {
    // Cross with whichever axis is far from parallel to n.
    const glm::dvec3 axis = std::fabs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

MeshData tessellate(const Shape& shape, int level) {
    level = std::max(level, 1);
    return std::visit(Overloaded{[&](const Sphere&) { return unitSphere(level); },
                                 [&](const Plane&) { return unitPlane(level); },
                                 [&](const Box&) { return unitBox(level); },
                                 [&](const Cylinder&) { return unitCylinder(level); },
                                 [&](const Torus& torus) { return unitTorus(level, torus.minorRadius / torus.majorRadius); },
                                 [&](const TriangleMesh& mesh) { return inlineMesh(mesh); }},
                      shape);
}

glm::dmat4 shapeFromUnit(const Shape& shape) {
    const glm::dmat4 identity(1.0);
    return std::visit(
        Overloaded{
            [&](const Sphere& sphere) -> glm::dmat4 {
                return glm::scale(glm::translate(identity, sphere.center), glm::dvec3(sphere.radius));
            },
            [&](const Plane& plane) -> glm::dmat4 {
                // The unit square's +y becomes the plane's normal; its x and z the two edges.
                const glm::dvec3 normal = glm::normalize(plane.normal);
                const glm::dvec3 u = perpendicular(normal);
                const glm::dvec3 v = glm::cross(u, normal);
                return glm::dmat4(glm::dvec4(u * plane.size.x, 0.0), glm::dvec4(normal, 0.0),
                                  glm::dvec4(v * plane.size.y, 0.0), glm::dvec4(plane.center, 1.0));
            },
            [&](const Box& box) -> glm::dmat4 { return glm::scale(glm::translate(identity, box.center), box.size); },
            [&](const Cylinder& cylinder) -> glm::dmat4 {
                return glm::scale(glm::translate(identity, cylinder.center),
                                  glm::dvec3(cylinder.radius, cylinder.height, cylinder.radius));
            },
            [&](const Torus& torus) -> glm::dmat4 {
                return glm::scale(glm::translate(identity, torus.center), glm::dvec3(torus.majorRadius));
            },
            [&](const TriangleMesh&) -> glm::dmat4 { return identity; }},
        shape);
}

BoundingSphere worldBoundingSphere(const Object& object) {
    // In the unit frame of tessellate(): each primitive's own bound (ShapeTraits.h).
    const BoundingSphere unit = unitBound(object.shape);
    const glm::dmat4 worldFromUnit = object.worldFromObject * shapeFromUnit(object.shape);
    const glm::dmat3 linear(worldFromUnit);
    // No vector is stretched by more than the largest singular value of the
    // linear part, the square root of the largest eigenvalue of AᵀA; by
    // Gershgorin's theorem that eigenvalue is at most AᵀA's largest absolute
    // row sum. Safe under any shear, and exact for a rotation times a scale
    // (AᵀA is then diagonal), so a sphere's bound is the sphere itself.
    const glm::dmat3 gram = glm::transpose(linear) * linear;
    double largestRowSum = 0.0;
    for (int row = 0; row < 3; ++row) {
        largestRowSum = std::max(largestRowSum, std::abs(gram[0][row]) + std::abs(gram[1][row]) + std::abs(gram[2][row]));
    }
    const double bound = std::sqrt(largestRowSum);
    return {glm::dvec3(worldFromUnit * glm::dvec4(unit.center, 1.0)), unit.radius * bound};
}

MeshData flatten(const MeshData& mesh) { return flatten(mesh, 0, mesh.triangleCount()); }

MeshData flatten(const MeshData& mesh, std::size_t firstTriangle, std::size_t count) {
    MeshData flat;
    const std::size_t triangles = count;
    flat.positions.reserve(triangles * 9);
    flat.normals.reserve(triangles * 9);
    flat.faceCenters.reserve(triangles * 9);
    flat.indices.reserve(triangles * 3);
    if (!mesh.texcoords.empty()) flat.texcoords.reserve(triangles * 6);
    auto position = [&](std::uint32_t index) {
        return glm::vec3(mesh.positions[3 * index], mesh.positions[3 * index + 1], mesh.positions[3 * index + 2]);
    };
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::size_t first = 3 * (firstTriangle + t);
        const glm::vec3 p[3] = {position(mesh.indices[first]), position(mesh.indices[first + 1]),
                                position(mesh.indices[first + 2])};
        const glm::vec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
        const float length = glm::length(cross);
        const glm::vec3 normal = length > 0.0f ? cross / length : glm::vec3(0.0f);  // degenerate: zero
        const glm::vec3 centre = (p[0] + p[1] + p[2]) / 3.0f;
        for (const glm::vec3& corner : p) {
            flat.indices.push_back(static_cast<std::uint32_t>(flat.positions.size() / 3));
            flat.positions.insert(flat.positions.end(), {corner.x, corner.y, corner.z});
            flat.normals.insert(flat.normals.end(), {normal.x, normal.y, normal.z});
            flat.faceCenters.insert(flat.faceCenters.end(), {centre.x, centre.y, centre.z});
        }
        // Texture coordinates stay per corner: only the lighting is per face.
        for (int k = 0; k < 3 && !mesh.texcoords.empty(); ++k) {
            const std::uint32_t corner = mesh.indices[3 * (firstTriangle + t) + std::size_t(k)];
            flat.texcoords.insert(flat.texcoords.end(), {mesh.texcoords[2 * corner], mesh.texcoords[2 * corner + 1]});
        }
    }
    return flat;
}

std::size_t heapBytes(const MeshData& mesh) {
    return (mesh.positions.capacity() + mesh.normals.capacity() + mesh.faceCenters.capacity() +
            mesh.texcoords.capacity()) * sizeof(float) +
           mesh.indices.capacity() * sizeof(std::uint32_t);
}

int autoTessellationLevel(const Object& object, const Camera& camera, int imageHeight, int maxLevel) {
    // Bounding radius of the unit form (√3/2 for the unit cube, √2/2 for the
    // square, …: 1 is close enough for every primitive but the torus tube).
    const glm::dmat4 worldFromUnit = object.worldFromObject * shapeFromUnit(object.shape);
    const glm::dmat3 linear(worldFromUnit);
    const double scale = std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
    const glm::dvec3 centre(worldFromUnit[3]);

    // Pixels per world unit at the object's nearest point.
    double pixelsPerUnit;
    if (camera.projection == Projection::Orthographic) {
        pixelsPerUnit = imageHeight / camera.height;
    } else {
        const glm::dvec3 view = glm::normalize(camera.target - camera.position);
        const double depth = std::max(glm::dot(centre - camera.position, view) - scale, camera.nearPlane);
        pixelsPerUnit = imageHeight / (2.0 * depth * std::tan(glm::radians(camera.fovY) / 2.0));
    }

    // An object around the camera, or right in front of it, can look almost
    // arbitrarily large from its nearest point; none needs finer steps than a
    // curve several times the image's height would.
    const double maxPixels = 4.0 * imageHeight;

    // The curve that must stay within half a pixel: the tube for a torus.
    double curveRadius = scale;
    if (auto torus = std::get_if<Torus>(&object.shape)) curveRadius = scale * torus->minorRadius / torus->majorRadius;
    const double radiusPixels = std::clamp(curveRadius * pixelsPerUnit, 1.0, maxPixels);

    double level;
    if (shapeForm(object.shape) == ShapeForm::Planar) {
        // Flat faces are exact at any level; cells of about 32 pixels give
        // per-vertex (Gouraud) lighting somewhere to vary.
        level = std::ceil(std::min(2.0 * scale * pixelsPerUnit, maxPixels) / 32.0);
    } else {
        // A chord of k segments on a circle of r pixels strays r·(1 − cos(π/k))
        // from it; k = π / acos(1 − ½/r) keeps that at half a pixel.
        const double segments = kPi / std::acos(std::max(1.0 - 0.5 / radiusPixels, -1.0));
        level = std::holds_alternative<Torus>(object.shape) ? std::ceil(segments) : std::ceil(segments / 2.0);
        if (auto torus = std::get_if<Torus>(&object.shape)) {
            // A torus's outline is its tube's chord (L segments, r pixels) and
            // the outer circle's (2L segments, R + r pixels) at once, each
            // straying at most r·(π/L)²/2 and (R + r)·(π/2L)²/2: the sum stays
            // within half a pixel from L = π·√(r + (R + r)/4).
            const double outerPixels = std::min(scale * (1.0 + torus->minorRadius / torus->majorRadius) * pixelsPerUnit, maxPixels);
            level = std::max(level, std::ceil(kPi * std::sqrt(radiusPixels + outerPixels / 4.0)));
        }
    }
    // Clamped as a double: converting a NaN or an out-of-range double to int
    // is undefined (a NaN gets the coarsest level).
    if (!(level >= 1.0)) return 1;
    if (level >= double(maxLevel)) return maxLevel;
    return static_cast<int>(level);
}

}  // namespace phongd
