#pragma once
// Every material an object's surface shows: its mesh's parts', or its own.
// For the stages that reason about a whole object (the planner, the cost and
// error models, the program variant): the worst of its parts decides.
#include "Scene.h"

#include <vector>

namespace phongd {

std::vector<const Material*> surfaceMaterials(const Object& object);

// Whether some part of the object is drawn with a base-colour texture.
bool hasColorTexture(const Object& object);

}  // namespace phongd
