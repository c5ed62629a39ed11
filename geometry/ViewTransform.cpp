#include "ViewTransform.h"

#include "DepthMapping.h"

#include <glm/gtc/matrix_transform.hpp>

namespace phongd {

ViewTransform makeViewTransform(const Camera& camera, int width, int height) {
    ViewTransform view;
    view.eye = camera.position;
    view.viewDirection = glm::normalize(camera.target - camera.position);
    view.orthographic = camera.projection == Projection::Orthographic;
    view.viewFromWorld = glm::lookAt(camera.position, camera.target, camera.up);
    // The standard [-1, 1] depth with the camera's own near and far: what the
    // visibility test reads its planes from (the drawing's depth is DepthMapping's).
    view.clipFromView = drawingClipFromView(camera, double(width) / double(height), DepthConvention::Standard,
                                            camera.nearPlane, camera.farPlane);
    return view;
}

bool ViewTransform::mayBeVisible(const glm::dvec3& center, double radius) const {
    // The planes of the clip volume −w ≤ x, y, z ≤ w, read off the rows of
    // clipFromWorld (Gribb and Hartmann): row 3 ± row i.
    const glm::dmat4 m = clipFromWorld();
    const glm::dvec4 row[4] = {glm::dvec4(m[0][0], m[1][0], m[2][0], m[3][0]), glm::dvec4(m[0][1], m[1][1], m[2][1], m[3][1]),
                               glm::dvec4(m[0][2], m[1][2], m[2][2], m[3][2]), glm::dvec4(m[0][3], m[1][3], m[2][3], m[3][3])};
    for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {1.0, -1.0}) {
            const glm::dvec4 plane = row[3] + sign * row[axis];
            const double length = glm::length(glm::dvec3(plane));
            if (length == 0.0) continue;
            const double distance = (glm::dot(glm::dvec3(plane), center) + plane.w) / length;
            if (distance < -radius) return false;
        }
    }
    return true;
}

}  // namespace phongd
