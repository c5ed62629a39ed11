#pragma once
// "camera": {"fit": true | margin}: the camera moved to frame the bounds of
// every object. Without a position in the scene it looks along
// kFitDirection; with one, it keeps its direction (target − position), its
// up and its field of view. Either way it aims at the centre of the bounds,
// backs off until their bounding sphere, grown by the margin, fits the
// narrower of the two fields of view (orthographic: sets the view height), and
// sets near and far just around that sphere, so that depth precision is spent
// on the scene and not on empty space.
#include "Scene.h"

#include <vector>

namespace phongd {

// The direction a fitted camera looks along when the scene gives no
// position: from the front (+z), a little to the right and above, so that a
// box shows three faces.
inline const glm::dvec3 kFitDirection = glm::normalize(glm::dvec3(-1.0, -1.0, -2.0));

// The margin "fit": true stands for: the bounding sphere's radius grown by 10 %.
constexpr double kFitMargin = 0.1;

// The world-space bounding sphere of the objects: the sphere about the box
// that holds every object's transformed bounds. Radius 0 for no objects.
struct FitBounds {
    glm::dvec3 center{0.0};
    double radius = 0.0;
};
FitBounds sceneBounds(const std::vector<Object>& objects);

// Moves `camera` to frame `bounds` on an image of aspect width / height;
// keepDirection: keep target − position (else look along kFitDirection).
void fitCamera(Camera& camera, const FitBounds& bounds, double margin, bool keepDirection, double aspect);

}  // namespace phongd
