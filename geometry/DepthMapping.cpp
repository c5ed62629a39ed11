#include "DepthMapping.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <limits>

namespace phongd {

DepthInterval fittedDepthRange(const Camera& camera, const ViewTransform& view,
                               const std::vector<BoundingSphere>& visible) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const BoundingSphere& bound : visible) {
        const double depth = glm::dot(bound.center - view.eye, view.viewDirection);  // along the view axis
        low = std::min(low, depth - bound.radius);
        high = std::max(high, depth + bound.radius);
    }
    if (!(low <= high)) return {camera.nearPlane, camera.farPlane};  // nothing visible
    const double nearPlane = std::clamp(low, camera.nearPlane, camera.farPlane);
    const double farPlane = std::clamp(high, camera.nearPlane, camera.farPlane);
    if (!(farPlane > nearPlane)) return {camera.nearPlane, camera.farPlane};
    return {nearPlane, farPlane};
}

glm::dmat4 drawingClipFromView(const Camera& camera, double aspect, DepthConvention convention, double nearPlane,
                               double farPlane) {
    const bool orthographic = camera.projection == Projection::Orthographic;
    const double halfHeight = camera.height / 2.0, halfWidth = halfHeight * aspect;
    if (convention == DepthConvention::Standard) {
        return orthographic ? glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, nearPlane, farPlane)
                            : glm::perspective(glm::radians(camera.fovY), aspect, nearPlane, farPlane);
    }
    // The [0, 1] projections with near and far exchanged: depth 1 at near, 0 at far.
    // Composed in double; the float matrix keeps z_clip ≈ near·(1 − z/far) to
    // a float's relative precision, so near/z does too.
    return orthographic ? glm::orthoRH_ZO(-halfWidth, halfWidth, -halfHeight, halfHeight, farPlane, nearPlane)
                        : glm::perspectiveRH_ZO(glm::radians(camera.fovY), aspect, farPlane, nearPlane);
}

}  // namespace phongd
