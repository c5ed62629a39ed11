#pragma once
// A Wavefront OBJ document (and the MTL its "mtllib" names, given as text or
// as a file of the scene's file set) → one triangle mesh, through tinyobjloader (Debian's libtinyobjloader-dev).
// The vertex and triangle counts are read from the text, and checked against
// the limits, before the library reads it.
#include "FileSet.h"
#include "Limits.h"
#include "MeshFile.h"

#include <optional>
#include <string_view>

namespace phongd {

// mtl: the material library the OBJ's "mtllib" line names, whatever the name;
// nullopt: none (the object keeps phongd's default material).
LoadedMesh loadObj(std::string_view obj, std::optional<std::string_view> mtl, const Limits& limits);

// An OBJ that is the file `name` of a file set (FileSet.h): each "mtllib" and
// each material's "map_Kd" names a file of the set, relative to the OBJ's
// folder; one that is not there, or that climbs out of the set, refuses the OBJ.
LoadedMesh loadObj(std::string_view obj, const FileSet& files, std::string_view name, const Limits& limits);

}  // namespace phongd
