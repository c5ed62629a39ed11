#include "FaceCulling.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace phongd {

namespace {

std::uint64_t edgeKey(std::uint32_t from, std::uint32_t to) { return (std::uint64_t(from) << 32) | to; }

// Six times the signed volume the triangles enclose (the divergence theorem):
// positive where they wind counter-clockwise seen from outside.
double signedVolumeTimesSix(const MeshData& mesh) {
    auto vertex = [&](std::uint32_t i) {
        return glm::dvec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
    };
    double sum = 0.0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        sum += glm::dot(vertex(mesh.indices[t]), glm::cross(vertex(mesh.indices[t + 1]), vertex(mesh.indices[t + 2])));
    }
    return sum;
}

struct ClosedShape {
    bool operator()(const Sphere&) const { return true; }
    bool operator()(const Plane&) const { return false; }
    bool operator()(const Box&) const { return true; }
    bool operator()(const Cylinder&) const { return true; }  // capped at both ends
    bool operator()(const Torus&) const { return true; }
    bool operator()(const TriangleMesh&) const { return false; }  // decided by meshClosure
};

}  // namespace

MeshClosure meshClosure(const MeshData& mesh) {
    if (mesh.indices.empty()) return MeshClosure::Open;
    // Every directed edge, and every edge reversed: the mesh is closed and
    // consistently wound exactly when the two sorted lists are equal and hold
    // no edge twice.
    std::vector<std::uint64_t> edges, reversed;
    edges.reserve(mesh.indices.size());
    reversed.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        for (int corner = 0; corner < 3; ++corner) {
            const std::uint32_t a = mesh.indices[t + corner], b = mesh.indices[t + (corner + 1) % 3];
            if (a == b) return MeshClosure::Open;  // a degenerate triangle: no orientation to trust
            edges.push_back(edgeKey(a, b));
            reversed.push_back(edgeKey(b, a));
        }
    }
    std::sort(edges.begin(), edges.end());
    if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return MeshClosure::Open;
    std::sort(reversed.begin(), reversed.end());
    if (edges != reversed) return MeshClosure::Open;
    const double volume = signedVolumeTimesSix(mesh);
    if (volume == 0.0) return MeshClosure::Open;  // flat: both sides can be seen
    return volume > 0.0 ? MeshClosure::ClosedOutward : MeshClosure::ClosedInward;
}

HiddenFaces hiddenFaces(const Object& object, MeshClosure closure, const BoundingSphere& worldBound,
                        const ViewTransform& view, const Camera& camera) {
    const bool isMesh = std::holds_alternative<TriangleMesh>(object.shape);
    const bool closed = isMesh ? closure != MeshClosure::Open : std::visit(ClosedShape{}, object.shape);
    if (!closed) return HiddenFaces::None;
    // The nearest point of the bounding sphere along the view axis must lie
    // beyond the near plane: nothing clipped there, and the camera outside.
    const double nearestDepth = glm::dot(worldBound.center - view.eye, view.viewDirection) - worldBound.radius;
    if (!(nearestDepth > camera.nearPlane)) return HiddenFaces::None;
    return isMesh && closure == MeshClosure::ClosedInward ? HiddenFaces::Front : HiddenFaces::Back;
}

}  // namespace phongd
