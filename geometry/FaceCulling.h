#pragma once
// Which faces of an object the camera can see, so that the renderer culls the
// faces it cannot and lights the rest one-sided.
//
// A closed surface seen from outside shows only its front faces: every ray
// from outside enters it through a front face before it meets a back face, so
// culling the back faces changes no pixel. That holds while no part of the
// object lies before the near plane (the clipping would open a hole to look
// through) and the camera is outside it; both follow from the object's
// bounding sphere lying wholly beyond the near plane.
#include "Scene.h"
#include "Tessellation.h"
#include "ViewTransform.h"

namespace phongd {

// How an inline mesh's triangles enclose space.
enum class MeshClosure {
    Open,           // an edge without its twin, or one used twice in one direction
    ClosedOutward,  // every edge has its reversed twin, counter-clockwise seen from outside
    ClosedInward,   // the same, wound the other way (front faces point inside)
};

// Closed means: each directed edge (a, b) appears once, and (b, a) once too.
// Vertices are matched by index, so a mesh with split (unwelded) vertices is open.
MeshClosure meshClosure(const MeshData& mesh);

// Which faces to cull: none, the back ones, or the front ones (a closed mesh
// wound inward, whose outside is its back).
enum class HiddenFaces { None, Back, Front };

// `closure` is the object's mesh closure when it is an inline mesh (ignored otherwise).
HiddenFaces hiddenFaces(const Object& object, MeshClosure closure, const BoundingSphere& worldBound,
                        const ViewTransform& view, const Camera& camera);

}  // namespace phongd
