#pragma once
// Normals for a mesh file's triangles that carry none (an OBJ without `vn`),
// smooth across soft edges and kept apart across hard ones: where the faces on
// either side of an edge are more than the crease angle apart, each side keeps
// its own normal, so a cube stays a cube rather than one smooth blob.
//
// The corners around a position that are joined through soft edges share one
// normal: the area-weighted average of their faces' normals (as an inline mesh
// without normals gets over every face of a vertex). An edge joins two faces
// only where both use it; an edge used by more than two faces (not a surface's
// edge) joins each to the first face that used it. A face of no area takes the
// normal of a face with area at each of its corners (or none: zero).
#include <cstdint>
#include <vector>

namespace phongd {

// Faces more than this far apart (their normals' angle) meet at a hard edge:
// past any step between the faces of a sphere or cylinder drawn with a dozen
// or more sides (30° or less), short of a box's 90°.
inline constexpr double kCreaseAngleDegrees = 60.0;

struct CreasedNormals {
    // Per corner (three per triangle, in order): which normal it takes.
    std::vector<std::uint32_t> normalOfCorner;
    // x, y, z per normal: unit length, or zero where the faces it averages
    // have no area.
    std::vector<float> normals;
};

// positions: x, y, z per position; cornerPositions: the position of each
// corner, three per triangle, each below positions.size() / 3. Positions at
// the same place (in one cell of a grid 2^-20 of the mesh's largest extent
// on a side) are one position: a point repeated in the file (a UV sphere's seam, its poles)
// joins the faces around it like any other.
CreasedNormals creasedNormals(const std::vector<float>& positions, const std::vector<std::uint32_t>& cornerPositions,
                              double creaseAngleDegrees = kCreaseAngleDegrees);

// One normal per vertex for a mesh that carries none (an inline mesh, a glTF
// primitive without NORMAL), creased as above over the corners at each
// *position*: vertices at the same place (as above) are one there.
// So the vertices a UV sphere repeats along its seam and at its poles share
// the normal of all the faces around them instead of each averaging only its
// own side's: the normals that were two, a step apart, across the seam (a
// step in the shading that both renderers draw, on either side of which a
// pixel falls by a rounding) are one. A vertex whose corners fall on both
// sides of a hard edge (one vertex of a box shared by three faces) takes the
// area-weighted average of all its faces. x, y, z per vertex; zero for a
// vertex no face with area uses.
std::vector<float> computedVertexNormals(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices);

}  // namespace phongd
