#pragma once
// A Wavefront OBJ document (and the MTL its "mtllib" names, given as text or
// as a file of the scene's file set) → one triangle mesh, through tinyobjloader (Debian's libtinyobjloader-dev).
// The vertex and triangle counts are read from the text, and checked against
// the limits, before the library reads it.
#include "FileSet.h"
#include "Limits.h"
#include "MeshFile.h"

#include <cstddef>
#include <optional>
#include <string_view>

namespace phongd {

// tinyobjloader cuts a face of k corners into triangles by ear clipping, in
// time proportional to k² (a few ns each: 8,192 corners take about 0.2 s, and
// 256,000 corners minutes). So the squares of the corner counts of the faces
// with more than three corners, summed over the document, are bounded. The
// bound allows any mesh of quads to hexadecagons at the triangle limit, and
// one face of up to 11,585 corners: about half a second of clipping at most.
constexpr long long kMaxObjClippingWork = 1LL << 27;

// mtl: the material library the OBJ's "mtllib" line names, whatever the name;
// nullopt: none (the object keeps phongd's default material).
LoadedMesh loadObj(std::string_view obj, std::optional<std::string_view> mtl, const Limits& limits);

// An OBJ that is the file `name` of a file set (FileSet.h): each "mtllib" and
// each material's "map_Kd" names a file of the set, relative to the OBJ's
// folder; one that is not there, or that climbs out of the set, refuses the OBJ.
LoadedMesh loadObj(std::string_view obj, const FileSet& files, std::string_view name, const Limits& limits);

}  // namespace phongd
