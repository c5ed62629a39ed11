#include "ViewTransform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace phongd {

ViewTransform makeViewTransform(const Camera& camera, int width, int height) {
    ViewTransform view;
    view.eye = camera.position;
    view.viewDirection = glm::normalize(camera.target - camera.position);
    view.orthographic = camera.projection == Projection::Orthographic;
    view.viewFromWorld = glm::lookAt(camera.position, camera.target, camera.up);
    const double aspect = double(width) / double(height);
    if (view.orthographic) {
        const double halfHeight = camera.height / 2.0;
        const double halfWidth = halfHeight * aspect;
        view.clipFromView = glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, camera.nearPlane,
                                       camera.farPlane);
    } else {
        view.clipFromView = glm::perspective(glm::radians(camera.fovY), aspect, camera.nearPlane, camera.farPlane);
    }
    return view;
}

}  // namespace phongd
