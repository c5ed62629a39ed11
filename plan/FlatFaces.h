#pragma once
// An object made of flat faces, each shaded with one normal everywhere: a
// plane, a box, or a small mesh whose every triangle's vertex normals (given
// or computed) lie along its own plane's — a floor, a quad, a faceted cube.
// For the area-light term, which bounds a flat face's highlight by where it
// can mirror the light (HighlightPeak.h) and knows that a light wholly on
// one side of every face's plane never crosses a point's horizon.
#include "Scene.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace phongd {

// A mesh is looked at triangle by triangle up to this many; a larger one is
// taken as curved.
constexpr std::size_t kMostFlatTriangles = 64;

// A face in the world: its corners in order around it (a convex polygon)
// and its unit normal.
struct FlatFace {
    std::vector<glm::dvec3> corners;
    glm::dvec3 normal;
};

// Every face of an object made of flat faces; none for any other.
std::vector<FlatFace> flatFaces(const Object& object);

}  // namespace phongd
