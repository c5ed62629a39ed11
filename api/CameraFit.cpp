#include "CameraFit.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>

namespace phongd {

namespace {

// Grows [lo, hi] to hold p.
void include(glm::dvec3& lo, glm::dvec3& hi, const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
}

// Each corner of the object-space box [lo, hi], placed in the world.
void includeBox(glm::dvec3& lo, glm::dvec3& hi, const glm::dmat4& worldFromObject, const glm::dvec3& boxLo,
                const glm::dvec3& boxHi) {
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? boxHi.x : boxLo.x, (corner & 2) ? boxHi.y : boxLo.y,
                           (corner & 4) ? boxHi.z : boxLo.z);
        include(lo, hi, glm::dvec3(worldFromObject * glm::dvec4(p, 1.0)));
    }
}

// The object-space box that holds a primitive (a mesh is placed vertex by
// vertex instead: its box would be looser once rotated).
void objectBox(const Shape& shape, glm::dvec3& lo, glm::dvec3& hi) {
    if (const auto* s = std::get_if<Sphere>(&shape)) {
        lo = s->center - glm::dvec3(s->radius), hi = s->center + glm::dvec3(s->radius);
    } else if (const auto* p = std::get_if<Plane>(&shape)) {
        // A rectangle of half-diagonal |size|/2 about its centre, whatever its normal.
        const double reach = 0.5 * glm::length(p->size);
        lo = p->center - glm::dvec3(reach), hi = p->center + glm::dvec3(reach);
    } else if (const auto* b = std::get_if<Box>(&shape)) {
        lo = b->center - 0.5 * b->size, hi = b->center + 0.5 * b->size;
    } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
        const glm::dvec3 half(c->radius, 0.5 * c->height, c->radius);
        lo = c->center - half, hi = c->center + half;
    } else if (const auto* t = std::get_if<Torus>(&shape)) {
        const double outer = t->majorRadius + t->minorRadius;
        const glm::dvec3 half(outer, t->minorRadius, outer);
        lo = t->center - half, hi = t->center + half;
    }
}

}  // namespace

FitBounds sceneBounds(const std::vector<Object>& objects) {
    const double inf = std::numeric_limits<double>::infinity();
    glm::dvec3 lo(inf), hi(-inf);
    for (const Object& object : objects) {
        if (const auto* mesh = std::get_if<TriangleMesh>(&object.shape)) {
            // The vertices the triangles use: a file may list others it never draws.
            for (std::uint32_t index : mesh->indices) {
                const std::size_t i = 3 * std::size_t(index);
                const glm::dvec3 p(mesh->positions[i], mesh->positions[i + 1], mesh->positions[i + 2]);
                include(lo, hi, glm::dvec3(object.worldFromObject * glm::dvec4(p, 1.0)));
            }
        } else {
            glm::dvec3 boxLo(0.0), boxHi(0.0);
            objectBox(object.shape, boxLo, boxHi);
            includeBox(lo, hi, object.worldFromObject, boxLo, boxHi);
        }
    }
    FitBounds bounds;
    if (!(lo.x <= hi.x)) return bounds;  // no objects
    bounds.center = 0.5 * (lo + hi);
    bounds.radius = 0.5 * glm::length(hi - lo);
    return bounds;
}

void fitCamera(Camera& camera, const FitBounds& bounds, double margin, bool keepDirection, double aspect) {
    const glm::dvec3 direction = keepDirection ? glm::normalize(camera.target - camera.position) : kFitDirection;
    // A point (or nothing) still needs a sphere to frame: a sliver of its
    // distance from the origin, so that the sphere stays representable.
    const double floor = 1e-9 * std::max(1.0, glm::length(bounds.center));
    const double radius = std::max(bounds.radius, floor) * (1.0 + margin);
    double distance;
    if (camera.projection == Projection::Perspective) {
        // The sphere fits a cone of half angle θ from distance radius / sin θ;
        // θ is the narrower half field of view, vertical or horizontal.
        const double halfY = 0.5 * glm::radians(camera.fovY);
        const double halfX = std::atan(std::tan(halfY) * aspect);
        distance = radius / std::sin(std::min(halfY, halfX));
    } else {
        // The view's height, and its width height·aspect, each hold the diameter.
        camera.height = 2.0 * radius / std::min(1.0, aspect);
        distance = 2.0 * radius;
    }
    camera.target = bounds.center;
    camera.position = bounds.center - direction * distance;
    // Near and far just outside the sphere (by 0.1 % of its radius).
    camera.nearPlane = std::max(distance - 1.001 * radius, 1e-6 * distance);
    camera.farPlane = distance + 1.001 * radius;
}

}  // namespace phongd
