#pragma once
// Exact ray intersection with the scene's true surfaces: analytic sphere,
// plane, box, cylinder and torus (not their tessellations), and triangle
// meshes through a bounding volume hierarchy.
#include "Scene.h"

#include <memory>
#include <optional>
#include <vector>

namespace phongd::reference {

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction;  // unit
};

struct Hit {
    double t = 0.0;
    int object = -1;
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0};           // shading normal, world, unit (zero: degenerate mesh normals)
    glm::dvec3 geometricNormal{0.0};  // the surface's own orientation, world, unit: decides facing
    // Meshes: the triangle hit (its index in the mesh's triangle order, which
    // decides its part) and its texture coordinates, barycentric (zero without any).
    std::size_t triangle = 0;
    glm::dvec2 texcoord{0.0};
};

class MeshBvh;

// A plane's in-plane directions, unit, from its normal as docs/scene-format.md
// defines them: size.x along `width`, size.y along `height`.
struct PlaneEdges {
    glm::dvec3 width;
    glm::dvec3 height;
};
PlaneEdges planeEdges(const glm::dvec3& normal);

class RayGeometry {
public:
    explicit RayGeometry(const Scene& scene);
    ~RayGeometry();
    RayGeometry(const RayGeometry&) = delete;
    RayGeometry& operator=(const RayGeometry&) = delete;

    // The nearest hit with t in (tMin, tMax). Safe to call from many threads.
    std::optional<Hit> intersect(const Ray& ray, double tMin, double tMax) const;

private:
    struct Placed {
        const Object* object;
        glm::dmat4 objectFromWorld;
        glm::dmat3 worldNormalFromObject;
        std::unique_ptr<MeshBvh> mesh;  // meshes only
    };
    std::vector<Placed> m_objects;
};

}  // namespace phongd::reference
