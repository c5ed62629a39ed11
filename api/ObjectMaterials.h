#pragma once
// Every material an object's surface shows: its mesh's parts', or its own.
// For the stages that reason about a whole object (the planner, the cost and
// error models, the program variant): the worst of its parts decides.
#include "Scene.h"

#include <vector>

namespace phongd {

std::vector<const Material*> surfaceMaterials(const Object& object);

// A material no part exceeds in any term: per channel the largest colour and
// specular colour, and the largest ka, kd, ks and shininess over the parts.
// For the error model, which bounds each term: a texel scales Od by at most
// 1, and both renderers read it by one rule (Texture.h), so a texture's
// contrast adds no shading error of its own; the envelope's colour bounds it.
Material envelopeMaterial(const Object& object);

// Whether some part of the object is drawn with a base-colour texture.
bool hasColorTexture(const Object& object);

}  // namespace phongd
