#pragma once
// A Wavefront OBJ document (and the MTL its "mtllib" names, given as text) →
// one triangle mesh, through tinyobjloader (Debian's libtinyobjloader-dev).
// The vertex and triangle counts are read from the text, and checked against
// the limits, before the library reads it.
#include "Limits.h"
#include "MeshFile.h"

#include <optional>
#include <string_view>

namespace phongd {

// mtl: the material library the OBJ's "mtllib" line names, whatever the name;
// nullopt: none (the object keeps phongd's default material).
LoadedMesh loadObj(std::string_view obj, std::optional<std::string_view> mtl, const Limits& limits);

}  // namespace phongd
