#include "SurfaceCrossings.h"

#include "ChordError.h"
#include "FlatFaces.h"
#include "Overloaded.h"
#include "ShapeTraits.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace phongd {

namespace {

constexpr double kPi = glm::pi<double>();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// What a placement's linear part can do to lengths and normals: no world
// length is more than `stretch` times its object length, no object length
// more than `shrink` times its world one, and the angle between two normals
// grows by at most `turn` (the derivative of normalize(N·n) is at most the
// condition number; 1 where the map keeps angles). Frobenius norms bound the
// singular values where it does not.
struct LinearBounds {
    glm::dmat3 linear{1.0};
    glm::dmat3 inverse{1.0};
    glm::dmat3 normal{1.0};  // the inverse transpose, which carries normals
    double stretch = 1.0, shrink = 1.0, turn = 1.0;
};

double frobenius(const glm::dmat3& m) {
    return std::sqrt(glm::dot(m[0], m[0]) + glm::dot(m[1], m[1]) + glm::dot(m[2], m[2]));
}

LinearBounds linearBounds(const glm::dmat4& worldFromObject) {
    LinearBounds b;
    b.linear = glm::dmat3(worldFromObject);
    b.inverse = glm::inverse(b.linear);
    b.normal = glm::transpose(b.inverse);
    if (conformal(b.linear)) {
        b.stretch = glm::length(b.linear[0]);
        b.shrink = 1.0 / b.stretch;
    } else {
        b.stretch = frobenius(b.linear);
        b.shrink = frobenius(b.inverse);
        b.turn = b.stretch * b.shrink;
    }
    return b;
}

// One cell of the curved surface in its parameters u, v ∈ [0, 1], in the
// world: its centre's point and unit normal, a radius about the point that
// holds every point of the cell, and the most its normals turn from the
// centre's.
struct CellGeometry {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0};
    double radius = 0.0;
    double turn = 0.0;
    // Half its extent along u and along v (object units; for a sphere,
    // radians): a cell is split across the longer, or both where they are
    // within a factor of 2, so that a cell at a sphere's pole, narrow around
    // it, is not split around it for nothing.
    double acrossU = 0.0, acrossV = 0.0;
};

struct Cell {
    double u, v, du, dv;
    // The other surface's flat faces that may come within its reach: a range
    // of the depth's list, those its parent found within twice its own
    // radius (a child's points lie within the parent's), so that a split
    // cell tests only the faces near it, not all of a mesh's again.
    std::uint32_t firstFace = 0, faceCount = 0;
};

// The largest of f over [low, high], f rising up to `peak` and falling after
// it within the range (sin about π/2, cos about 0 or 2π).
template <class F>
double largestOver(F f, double low, double high, double peak) {
    if (low <= peak && peak <= high) return f(peak);
    return std::max(f(low), f(high));
}

// The curved part of a sphere, a cylinder (its side: the caps are flat, their
// triangles their own surface) or a torus, in its own frame.
CellGeometry unitCell(const Shape& shape, const Cell& cell) {
    const double u = cell.u + cell.du / 2.0, v = cell.v + cell.dv / 2.0;
    const double around = 2.0 * kPi * u, halfAround = kPi * cell.du;
    CellGeometry g;
    std::visit(Overloaded{
                   [&](const Sphere& s) {
                       // v runs from pole to pole; an arc of the azimuth is its
                       // angle times the sine of the polar angle, at most its
                       // largest over the cell's polar range.
                       const double polar = kPi * v;
                       g.normal = {std::sin(polar) * std::cos(around), std::cos(polar), std::sin(polar) * std::sin(around)};
                       g.point = s.center + s.radius * g.normal;
                       g.acrossU = halfAround * largestOver([](double x) { return std::sin(x); }, kPi * cell.v, kPi * (cell.v + cell.dv), kPi / 2.0);
                       g.acrossV = kPi * cell.dv / 2.0;
                       g.turn = std::hypot(g.acrossU, g.acrossV);
                       g.radius = s.radius * g.turn;
                   },
                   [&](const Cylinder& c) {
                       g.normal = {std::cos(around), 0.0, std::sin(around)};
                       g.point = c.center + glm::dvec3(c.radius * g.normal.x, c.height * (v - 0.5), c.radius * g.normal.z);
                       g.acrossU = c.radius * halfAround;
                       g.acrossV = c.height * cell.dv / 2.0;
                       g.turn = halfAround;
                       g.radius = std::hypot(g.acrossU, g.acrossV);
                   },
                   [&](const Torus& t) {
                       const double tube = 2.0 * kPi * v, halfTube = kPi * cell.dv;
                       g.normal = {std::cos(tube) * std::cos(around), std::sin(tube), std::cos(tube) * std::sin(around)};
                       const double ring = t.majorRadius + t.minorRadius * std::cos(tube);
                       g.point = t.center + glm::dvec3(ring * std::cos(around), t.minorRadius * std::sin(tube), ring * std::sin(around));
                       // Turning about the axis by the azimuth turns the normal
                       // by that times |cos| of the tube's angle, and moves the
                       // point along a circle of R + r·cos of it.
                       auto cosine = [](double x) { return std::cos(x); };
                       const double t0 = 2.0 * kPi * cell.v, t1 = 2.0 * kPi * (cell.v + cell.dv);
                       const double widest = std::max(largestOver(cosine, t0, t1, 0.0), largestOver(cosine, t0, t1, 2.0 * kPi));
                       const double steepest = std::max({widest, -std::min({std::cos(t0), std::cos(t1), t0 <= kPi && kPi <= t1 ? -1.0 : 1.0})});
                       g.turn = halfAround * steepest + halfTube;
                       g.acrossU = (t.majorRadius + t.minorRadius * widest) * halfAround;
                       g.acrossV = t.minorRadius * halfTube;
                       g.radius = std::hypot(g.acrossU, g.acrossV);
                   },
                   [](const auto&) {},
               },
               shape);
    return g;
}

double leastCurvatureRadius(const Shape& shape) {
    return std::visit(Overloaded{
                          [](const Sphere& s) { return s.radius; },
                          [](const Cylinder& c) { return c.radius; },
                          [](const Torus& t) { return std::max(std::min(t.minorRadius, t.majorRadius - t.minorRadius), 0.0); },
                          [](const auto&) { return 0.0; },
                      },
                      shape);
}

// The cells the sampling starts from: a grid in the parameters, finer
// around the axis than along it.
std::vector<Cell> startingCells(const Shape& shape) {
    const int around = 16;
    const int along = std::holds_alternative<Cylinder>(shape) ? 4 : 8;
    std::vector<Cell> cells;
    for (int i = 0; i < around; ++i) {
        for (int j = 0; j < along; ++j) cells.push_back({double(i) / around, double(j) / along, 1.0 / around, 1.0 / along});
    }
    return cells;
}

// A piece of the other object's surface near a point: its unit normal where
// it is nearest the point, and how far its normals may turn from that one
// over the piece's points near the cell.
struct NearPiece {
    glm::dvec3 normal;
    double spread;
    // A flat face's: the point's signed height over the face's plane (else 0).
    double height = 0.0;
    bool flat = false;
};

// A flat face (a plane, a box's side, a cylinder's cap, a mesh's triangle) in
// the world: convex, its corners in order.
struct WorldFace {
    std::vector<glm::dvec3> corners;
    glm::dvec3 normal;
    // A sphere holding it, for a cheap rejection before the polygon's distance.
    glm::dvec3 centre{0.0};
    double reach = 0.0;
};

// Fills in the face's holding sphere, about its corners' mean.
WorldFace held(WorldFace face) {
    glm::dvec3 sum(0.0);
    for (const glm::dvec3& corner : face.corners) sum += corner;
    face.centre = sum / double(face.corners.size());
    for (const glm::dvec3& corner : face.corners) face.reach = std::max(face.reach, glm::length(corner - face.centre));
    return face;
}

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double length2 = glm::dot(ab, ab);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

double distanceToFace(const glm::dvec3& p, const WorldFace& face) {
    const double height = glm::dot(p - face.corners[0], face.normal);
    const glm::dvec3 onPlane = p - height * face.normal;
    bool inside = true;
    int side = 0;
    for (std::size_t k = 0; k < face.corners.size() && inside; ++k) {
        const glm::dvec3& a = face.corners[k];
        const glm::dvec3& b = face.corners[(k + 1) % face.corners.size()];
        const double turn = glm::dot(glm::cross(b - a, onPlane - a), face.normal);
        const int sign = turn > 0.0 ? 1 : turn < 0.0 ? -1 : 0;
        if (sign != 0 && side != 0 && sign != side) inside = false;
        if (sign != 0) side = sign;
    }
    if (inside) return std::abs(height);
    double nearest = kInfinity;
    for (std::size_t k = 0; k < face.corners.size(); ++k) {
        nearest = std::min(nearest, distanceToSegment(p, face.corners[k], face.corners[(k + 1) % face.corners.size()]));
    }
    return nearest;
}

// The other object's surface, ready for many points: its flat faces in the
// world, or its curved primitive in its own frame with its placement.
struct OtherSurface {
    std::vector<WorldFace> faces;
    std::optional<Shape> primitive;  // a sphere, cylinder or torus
    glm::dmat4 objectFromWorld{1.0};
    LinearBounds placement;
    bool examined = true;  // false: a mesh too large near the curved object, not sampled
};

OtherSurface otherSurface(const Object& other, const BoundingSphere& near) {
    OtherSurface surface;
    if (shapeForm(other.shape) == ShapeForm::Curved) {
        surface.primitive = other.shape;
        surface.objectFromWorld = glm::inverse(other.worldFromObject);
        surface.placement = linearBounds(other.worldFromObject);
        // A cylinder's caps are flat discs: as faces, below, in the world.
        if (const auto* c = std::get_if<Cylinder>(&other.shape)) {
            constexpr int kCapCorners = 32;  // a polygon about the disc: its outer circle, within 0.5 % of the radius
            const double outer = c->radius / std::cos(kPi / kCapCorners);
            for (double end : {-0.5, 0.5}) {
                WorldFace face;
                for (int k = 0; k < kCapCorners; ++k) {
                    const double a = 2.0 * kPi * k / kCapCorners;
                    const glm::dvec3 corner = c->center + glm::dvec3(outer * std::cos(a), end * c->height, outer * std::sin(a));
                    face.corners.emplace_back(other.worldFromObject * glm::dvec4(corner, 1.0));
                }
                face.normal = glm::normalize(surface.placement.normal * glm::dvec3(0.0, end, 0.0));
                surface.faces.push_back(held(std::move(face)));
            }
        }
        return surface;
    }
    if (const auto* mesh = std::get_if<TriangleMesh>(&other.shape)) {
        // Only the triangles that can reach the curved object's bound, found
        // in the mesh's own frame (the bound carried there, its radius
        // stretched by the most the inverse placement stretches), so that a
        // large mesh costs a pass over its points, not a transform each.
        const LinearBounds placement = linearBounds(other.worldFromObject);
        const glm::dvec3 nearCentre(glm::inverse(other.worldFromObject) * glm::dvec4(near.center, 1.0));
        const double nearRadius = near.radius * placement.shrink;
        auto local = [&](std::uint32_t i) {
            return glm::dvec3(mesh->positions[3 * i], mesh->positions[3 * i + 1], mesh->positions[3 * i + 2]);
        };
        for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
            const glm::dvec3 a = local(mesh->indices[t]), b = local(mesh->indices[t + 1]), c = local(mesh->indices[t + 2]);
            const glm::dvec3 centre = (a + b + c) / 3.0;
            const double reach = std::max({glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)});
            if (glm::length(centre - nearCentre) > reach + nearRadius) continue;
            WorldFace face;
            for (const glm::dvec3& corner : {a, b, c}) face.corners.emplace_back(other.worldFromObject * glm::dvec4(corner, 1.0));
            const glm::dvec3 across = glm::cross(face.corners[1] - face.corners[0], face.corners[2] - face.corners[0]);
            if (glm::length(across) <= 0.0) continue;  // no area: nothing of it is drawn
            face.normal = glm::normalize(across);
            surface.faces.push_back(held(std::move(face)));
            if (surface.faces.size() > kMostCrossingTriangles) {
                surface.examined = false;
                return surface;
            }
        }
        return surface;
    }
    for (FlatFace& face : flatFaces(other)) surface.faces.push_back(held({std::move(face.corners), face.normal}));
    return surface;
}

// The other surface's curved primitive, where it comes within `radius` of
// the world point p (its flat faces are the sampling's own loop).
template <class Each>
void primitiveNear(const OtherSurface& surface, const glm::dvec3& p, double radius, Each&& each) {
    if (!surface.primitive) return;
    const LinearBounds& placement = surface.placement;
    const glm::dvec3 q(surface.objectFromWorld * glm::dvec4(p, 1.0));
    const double reach = radius * placement.shrink;  // the radius in the primitive's frame
    // The crossing's points lie within `reach` of q, and so does the nearest
    // point s of the surface; two points within 2·reach of each other on a
    // surface whose radii of curvature are at least ρ have normals at most
    // 2·asin(reach/ρ) apart.
    auto spreadOver = [&](double curvatureRadius) {
        return placement.turn * 2.0 * std::asin(std::min(1.0, reach / curvatureRadius));
    };
    auto emit = [&](const glm::dvec3& objectNormal, double spread) {
        each(NearPiece{glm::normalize(placement.normal * objectNormal), std::min(kPi, spread)});
    };
    std::visit(Overloaded{
                   [&](const Sphere& s) {
                       const glm::dvec3 out = q - s.center;
                       const double distance = glm::length(out);
                       if (std::abs(distance - s.radius) > reach) return;
                       if (distance <= 0.0) return emit({0.0, 1.0, 0.0}, kPi);
                       emit(out / distance, spreadOver(s.radius));
                   },
                   [&](const Cylinder& c) {
                       const glm::dvec3 out = q - c.center;
                       const double ring = std::hypot(out.x, out.z);
                       const double beyond = std::max(0.0, std::abs(out.y) - c.height / 2.0);
                       if (std::hypot(ring - c.radius, beyond) > reach) return;
                       if (ring <= 0.0) return emit({1.0, 0.0, 0.0}, kPi);
                       emit({out.x / ring, 0.0, out.z / ring}, spreadOver(c.radius));
                   },
                   [&](const Torus& t) {
                       const glm::dvec3 out = q - t.center;
                       const double ring = std::hypot(out.x, out.z);
                       if (ring <= 0.0) {  // on the axis: the tube is as near in every direction
                           if (std::hypot(t.majorRadius, out.y) - t.minorRadius <= reach) emit({1.0, 0.0, 0.0}, kPi);
                           return;
                       }
                       const glm::dvec3 tubeCentre(out.x / ring * t.majorRadius, 0.0, out.z / ring * t.majorRadius);
                       const glm::dvec3 fromTube = out - tubeCentre;
                       const double distance = glm::length(fromTube);
                       if (std::abs(distance - t.minorRadius) > reach) return;
                       if (distance <= 0.0) return emit({0.0, 1.0, 0.0}, kPi);
                       // Its principal radii: the tube's, and at least R − r around the axis.
                       emit(fromTube / distance, spreadOver(std::max(leastCurvatureRadius(*surface.primitive), 1e-9)));
                   },
                   [](const auto&) {},
               },
               *surface.primitive);
}

// sin θ's least over normals that turn up to `widening` from an angle of
// `angle` apart (folded into 0 … π/2: a surface's two sides cross alike).
double leastSine(double angle, double widening) {
    const double low = std::max(0.0, angle - widening), high = angle + widening;
    return high >= kPi ? 0.0 : std::min(std::sin(low), std::sin(high));
}

// Pixels per world unit at most at a point at least `depth` in front of the
// eye (along the view direction): the perspective projection's largest
// singular value at its widest pixel, a corner, √(f² + (W/2)² + (H/2)²)/depth
// for a focal length of f pixels; an orthographic projection only shortens.
struct Footprint {
    bool orthographic = false;
    double pixels = 0.0;  // orthographic: per unit; perspective: per unit at depth 1
    double nearPlane = 0.0;
    glm::dvec3 eye{0.0}, viewDirection{0.0};
    double at(const glm::dvec3& point, double radius) const {
        if (orthographic) return pixels;
        return pixels / std::max(glm::dot(point - eye, viewDirection) - radius, nearPlane);
    }
};

Footprint footprintOf(const Scene& scene, const ViewTransform& view) {
    Footprint f;
    f.orthographic = scene.camera.projection == Projection::Orthographic;
    const double width = scene.image.width, height = scene.image.height;
    if (f.orthographic) {
        f.pixels = height / scene.camera.height;
        return f;
    }
    const double focal = height / (2.0 * std::tan(glm::radians(scene.camera.fovY) / 2.0));
    f.pixels = std::sqrt(focal * focal + width * width / 4.0 + height * height / 4.0);
    f.nearPlane = scene.camera.nearPlane;
    f.eye = view.eye;
    f.viewDirection = view.viewDirection;
    return f;
}

// A sphere that reaches through a face's plane by e has a cap of radius
// √(2Re − e²) beyond it, and every pixel on which the two renderers can
// disagree there lies within the cap (the triangles lie inside the sphere).
// Where the cap is under a quarter of a pixel at the sphere's nearest depth,
// those pixels are all beside the reference's curve, which the interior
// leaves out: a sphere resting on a floor, touching it, is no crossing.
bool capUnderAPixel(const Object& curved, const LinearBounds& placement, const Footprint& footprint, const WorldFace& face) {
    const auto* sphere = std::get_if<Sphere>(&curved.shape);
    if (!sphere || !conformal(placement.linear)) return false;
    const glm::dvec3 centre(curved.worldFromObject * glm::dvec4(sphere->center, 1.0));
    const double radius = sphere->radius * placement.stretch;
    const double through = radius - std::abs(glm::dot(centre - face.corners[0], face.normal));
    if (through <= 0.0) return true;  // wholly on one side of the plane
    constexpr double kQuarterPixel = 0.25;
    return std::sqrt(std::max(0.0, 2.0 * radius * through - through * through)) * footprint.at(centre, radius) < kQuarterPixel;
}

// A cell is split until the least sine over it is within a quarter of its
// centre's (splitting further would tighten the bound by less), or at most
// this many times.
constexpr double kResolvedSine = 0.75;
constexpr int kDeepestSplit = 12;

}  // namespace

CrossingSample sampleCrossing(const Scene& scene, const ViewTransform& view, const Object& curved, const Object& other) {
    CrossingSample sample;
    const OtherSurface surface = otherSurface(other, worldBoundingSphere(curved));
    if (!surface.examined) return sample;
    const LinearBounds placement = linearBounds(curved.worldFromObject);
    const Footprint footprint = footprintOf(scene, view);
    // Its least radius of curvature in the world where its placement keeps
    // angles; 0 (no flat face's plane test below) where it does not.
    const double curvatureRadius = conformal(placement.linear) ? leastCurvatureRadius(curved.shape) * placement.stretch : 0.0;
    std::vector<Cell> cells = startingCells(curved.shape), split;
    std::vector<std::uint32_t> faces, nearFaces;
    for (std::uint32_t f = 0; f < surface.faces.size(); ++f) {
        if (!capUnderAPixel(curved, placement, footprint, surface.faces[f])) faces.push_back(f);
    }
    for (Cell& cell : cells) cell.faceCount = std::uint32_t(faces.size());
    for (int depth = 0; !cells.empty(); ++depth) {
        split.clear();
        nearFaces.clear();
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const Cell& cell = cells[c];
            const CellGeometry unit = unitCell(curved.shape, cell);
            const glm::dvec3 point(curved.worldFromObject * glm::dvec4(unit.point, 1.0));
            const glm::dvec3 normal = glm::normalize(placement.normal * unit.normal);
            const double radius = unit.radius * placement.stretch;
            const double turn = unit.turn * placement.turn;
            ++sample.cells;
            double least = kInfinity;
            bool unresolved = false, near = false;
            auto consider = [&](const NearPiece& piece) {
                const double angle = std::acos(std::min(1.0, std::abs(glm::dot(normal, piece.normal))));
                // Against a flat face the cell can hold the crossing only if
                // it reaches the face's plane: a point x of the cell is p + t
                // + w, t in p's tangent plane (|t| ≤ radius) and w along its
                // normal (|w| ≤ radius²/(2ρ), ρ the least radius of
                // curvature; taken twice over), so its height over the plane
                // is p's within radius·sin(angle) + radius²/ρ. A cell inside a
                // shallow cap, near the floor but parallel to it, is no crossing.
                if (piece.flat && curvatureRadius > 0.0 &&
                    std::abs(piece.height) > radius * std::sin(angle) + radius * radius / curvatureRadius) {
                    return;
                }
                near = true;
                const double sine = leastSine(angle, turn + piece.spread);
                least = std::min(least, sine);
                if (sine <= 0.0 || sine < kResolvedSine * std::sin(angle)) unresolved = true;
            };
            const std::uint32_t keptFrom = std::uint32_t(nearFaces.size());
            for (std::uint32_t k = cell.firstFace; k < cell.firstFace + cell.faceCount; ++k) {
                const WorldFace& face = surface.faces[faces[k]];
                if (glm::length(point - face.centre) - face.reach > 2.0 * radius) continue;
                const double distance = distanceToFace(point, face);
                if (distance > 2.0 * radius) continue;
                nearFaces.push_back(faces[k]);
                if (distance <= radius) consider(NearPiece{face.normal, 0.0, glm::dot(point - face.corners[0], face.normal), true});
            }
            const std::uint32_t kept = std::uint32_t(nearFaces.size()) - keptFrom;
            primitiveNear(surface, point, radius, consider);
            if (!near) {  // no point of the other surface within the cell's reach
                nearFaces.resize(keptFrom);
                continue;
            }
            // Split while it helps and the cells allow: every cell still to
            // test, the children already made and this one's (up to four) must fit.
            const std::size_t pending = (cells.size() - c - 1) + split.size() + 4;
            if (unresolved && depth < kDeepestSplit && sample.cells + pending <= kMostCrossingCells) {
                const bool alongU = unit.acrossU >= 0.5 * unit.acrossV, alongV = unit.acrossV >= 0.5 * unit.acrossU;
                const int partsU = alongU ? 2 : 1, partsV = alongV ? 2 : 1;
                const double du = cell.du / partsU, dv = cell.dv / partsV;
                for (int i = 0; i < partsU; ++i) {
                    for (int j = 0; j < partsV; ++j) split.push_back({cell.u + i * du, cell.v + j * dv, du, dv, keptFrom, kept});
                }
                continue;
            }
            nearFaces.resize(keptFrom);
            const double pixels = footprint.at(point, radius);
            sample.pixelsPerDepth = std::max(sample.pixelsPerDepth, least > 0.0 ? pixels / least : kInfinity);
        }
        std::swap(cells, split);
        std::swap(faces, nearFaces);
    }
    return sample;
}

std::vector<std::vector<SurfaceCrossing>> surfaceCrossings(const Scene& scene, const ViewTransform& view,
                                                           const std::vector<CrossingObject>& objects) {
    std::vector<std::vector<SurfaceCrossing>> crossings(objects.size());
    auto curved = [&](std::size_t o) { return shapeForm(scene.objects[o].shape) == ShapeForm::Curved; };
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < objects.size(); ++a) {
        if (!objects[a].visible) continue;
        for (std::size_t b = a + 1; b < objects.size(); ++b) {
            if (!objects[b].visible || (!curved(a) && !curved(b))) continue;
            // Cheap rejection first: two bounds apart hold no common point.
            const BoundingSphere &boundA = objects[a].bound, &boundB = objects[b].bound;
            if (glm::length(boundA.center - boundB.center) > boundA.radius + boundB.radius) continue;
            if (++pairs > kMostCrossingPairs) return crossings;
            // Each curved side against the other's whole surface: a
            // cylinder's flat cap crossing a sphere is found from the sphere.
            double pixelsPerDepth = 0.0;
            if (curved(a)) pixelsPerDepth = sampleCrossing(scene, view, scene.objects[a], scene.objects[b]).pixelsPerDepth;
            if (curved(b)) {
                pixelsPerDepth =
                    std::max(pixelsPerDepth, sampleCrossing(scene, view, scene.objects[b], scene.objects[a]).pixelsPerDepth);
            }
            if (pixelsPerDepth <= 0.0) continue;
            const double contrast = std::max(objects[a].brightest, objects[b].brightest);
            for (auto [self, other] : {std::pair{a, b}, std::pair{b, a}}) {
                if (!curved(self)) continue;
                SurfaceCrossing crossing;
                crossing.other = int(other);
                crossing.pixelsPerDepth = pixelsPerDepth;
                crossing.contrast = contrast;
                if (curved(other)) {
                    const Object& partner = scene.objects[other];
                    const TessellationLevel forced = partner.tessellation.value_or(scene.render.tessellation);
                    crossing.otherShares = !forced;
                    if (forced) crossing.otherDepth = chordDepthWorld(partner, *forced);
                }
                crossings[self].push_back(crossing);
            }
        }
    }
    return crossings;
}

}  // namespace phongd
