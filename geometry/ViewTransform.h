#pragma once
// The camera of docs/design.md §3 as matrices and viewer vectors, shared by every
// renderer so that all of them sample the same rays through pixel centres.
#include "Scene.h"

namespace phongd {

struct ViewTransform {
    glm::dmat4 viewFromWorld{1.0};
    glm::dmat4 clipFromView{1.0};
    glm::dvec3 eye{0.0};
    glm::dvec3 viewDirection{0.0, 0.0, -1.0};  // unit, from the camera toward the target
    bool orthographic = false;

    glm::dmat4 clipFromWorld() const { return clipFromView * viewFromWorld; }

    // False when the sphere lies wholly outside one of the six planes of the
    // view volume: nothing of it can reach the image.
    bool mayBeVisible(const glm::dvec3& center, double radius) const;
};

// The scene's camera must be valid (SceneParser checks it has a basis).
ViewTransform makeViewTransform(const Camera& camera, int width, int height);

}  // namespace phongd
