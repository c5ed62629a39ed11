#include "RayGeometry.h"

#include "CreasedNormals.h"
#include "Overloaded.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace phongd::reference {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A hit in the object's frame: ray parameter and the normal there (any length).
struct UnitHit {
    double t;
    glm::dvec3 normal;
};

// Roots of a·t² + b·t + c in increasing order, in a numerically stable form.
bool solveQuadratic(double a, double b, double c, double& t0, double& t1) {
    if (a == 0.0) return false;
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0) return false;
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    t0 = q / a;
    t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

// Each primitive is intersected in its object frame (the frame
// worldFromObject places), from the shape's own fields as docs/scene-format.md
// defines them: nothing here comes from the GL path's tessellation or
// placement, so a mistake there shows up as a difference, not as agreement.

std::optional<UnitHit> sphereHit(const Sphere& sphere, const glm::dvec3& o, const glm::dvec3& d, double tMin,
                                 double tMax) {
    const glm::dvec3 oc = o - sphere.center;
    double t0, t1;
    if (!solveQuadratic(glm::dot(d, d), 2.0 * glm::dot(oc, d), glm::dot(oc, oc) - sphere.radius * sphere.radius, t0,
                        t1)) {
        return std::nullopt;
    }
    for (double t : {t0, t1}) {
        if (t > tMin && t < tMax) return UnitHit{t, oc + t * d};
    }
    return std::nullopt;
}

}  // namespace

PlaneEdges planeEdges(const glm::dvec3& normal) {
    // docs/scene-format.md: the width runs along normalize(a × n), a = x̂
    // unless |n.x| ≥ 0.9 (then ŷ); the height along (that) × n.
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 a = std::fabs(n.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 width = glm::normalize(glm::cross(a, n));
    return {width, glm::cross(width, n)};
}

namespace {

std::optional<UnitHit> planeHit(const Plane& plane, const glm::dvec3& o, const glm::dvec3& d, double tMin,
                                double tMax) {
    const glm::dvec3 n = glm::normalize(plane.normal);
    const double along = glm::dot(d, n);
    if (along == 0.0) return std::nullopt;
    const double t = glm::dot(plane.center - o, n) / along;
    if (!(t > tMin && t < tMax)) return std::nullopt;
    const glm::dvec3 p = o + t * d - plane.center;
    const PlaneEdges edges = planeEdges(plane.normal);
    if (std::fabs(glm::dot(p, edges.width)) > plane.size.x / 2.0 || std::fabs(glm::dot(p, edges.height)) > plane.size.y / 2.0) {
        return std::nullopt;
    }
    return UnitHit{t, n};
}

std::optional<UnitHit> boxHit(const Box& box, const glm::dvec3& origin, const glm::dvec3& d, double tMin,
                              double tMax) {
    const glm::dvec3 o = origin - box.center, half = box.size / 2.0;
    double nearT = -kInfinity, farT = kInfinity;
    int nearAxis = 0, farAxis = 0;
    for (int axis = 0; axis < 3; ++axis) {
        if (d[axis] == 0.0) {
            if (std::fabs(o[axis]) > half[axis]) return std::nullopt;
            continue;
        }
        double a = (-half[axis] - o[axis]) / d[axis];
        double b = (half[axis] - o[axis]) / d[axis];
        if (a > b) std::swap(a, b);
        if (a > nearT) {
            nearT = a;
            nearAxis = axis;
        }
        if (b < farT) {
            farT = b;
            farAxis = axis;
        }
    }
    if (nearT > farT) return std::nullopt;
    auto faceNormal = [&](double t, int axis) {
        glm::dvec3 n(0.0);
        n[axis] = (o + t * d)[axis] > 0.0 ? 1.0 : -1.0;
        return n;
    };
    if (nearT > tMin && nearT < tMax) return UnitHit{nearT, faceNormal(nearT, nearAxis)};
    if (farT > tMin && farT < tMax) return UnitHit{farT, faceNormal(farT, farAxis)};
    return std::nullopt;
}

// Axis along y through the centre, capped at centre.y ± height/2.
std::optional<UnitHit> cylinderHit(const Cylinder& cylinder, const glm::dvec3& origin, const glm::dvec3& d,
                                   double tMin, double tMax) {
    const glm::dvec3 o = origin - cylinder.center;
    const double r2 = cylinder.radius * cylinder.radius, halfHeight = cylinder.height / 2.0;
    std::optional<UnitHit> best;
    auto consider = [&](double t, const glm::dvec3& n) {
        if (t > tMin && t < tMax && (!best || t < best->t)) best = UnitHit{t, n};
    };
    double t0, t1;
    if (solveQuadratic(d.x * d.x + d.z * d.z, 2.0 * (o.x * d.x + o.z * d.z), o.x * o.x + o.z * o.z - r2, t0, t1)) {
        for (double t : {t0, t1}) {
            const glm::dvec3 p = o + t * d;
            if (std::fabs(p.y) <= halfHeight) consider(t, {p.x, 0.0, p.z});
        }
    }
    if (d.y != 0.0) {
        for (double y : {halfHeight, -halfHeight}) {
            const double t = (y - o.y) / d.y;
            const glm::dvec3 p = o + t * d;
            if (p.x * p.x + p.z * p.z <= r2) consider(t, {0.0, y > 0.0 ? 1.0 : -1.0, 0.0});
        }
    }
    return best;
}

// Torus about y, major radius 1, tube radius r: f(p) = (|p|² + 1 − r²)² − 4(x² + z²).
// The quartic in t is found by bracketing sign changes along the ray inside the
// bounding sphere, then bisection to double precision.
std::optional<UnitHit> unitTorus(const glm::dvec3& o, const glm::dvec3& d, double r, double tMin, double tMax) {
    const double bound = 1.0 + r;
    double s0, s1;
    if (!solveQuadratic(glm::dot(d, d), 2.0 * glm::dot(o, d), glm::dot(o, o) - bound * bound, s0, s1)) {
        return std::nullopt;
    }
    const double start = std::max(s0, tMin), end = std::min(s1, tMax);
    if (!(start < end)) return std::nullopt;
    auto f = [&](double t) {
        const glm::dvec3 p = o + t * d;
        const double k = glm::dot(p, p) + 1.0 - r * r;
        return k * k - 4.0 * (p.x * p.x + p.z * p.z);
    };
    // Steps short enough that the tube (diameter 2r) is never crossed twice in
    // one step: a grazing ray whose entry and exit are closer than a step can
    // still be missed, which only happens within a sliver at the silhouette.
    const double length = (end - start) * glm::length(d);
    // Clamped as a double: a tube of 1e-300 (or a NaN) would overflow the int.
    const double wanted = std::ceil(length / (r * 0.05));
    const int steps = wanted < 4096.0 ? std::max(16, static_cast<int>(wanted)) : 4096;
    const double step = (end - start) / steps;
    double a = start, fa = f(a);
    for (int i = 1; i <= steps; ++i) {
        const double b = start + i * step;
        const double fb = f(b);
        if ((fa > 0.0) != (fb > 0.0)) {
            double lo = a, hi = b, flo = fa;
            for (int k = 0; k < 80 && hi - lo > 1e-15 * std::max(1.0, std::fabs(hi)); ++k) {
                const double mid = 0.5 * (lo + hi);
                const double fm = f(mid);
                if ((fm > 0.0) == (flo > 0.0)) {
                    lo = mid;
                    flo = fm;
                } else {
                    hi = mid;
                }
            }
            const double t = 0.5 * (lo + hi);
            const glm::dvec3 p = o + t * d;
            const double k = glm::dot(p, p) + 1.0 - r * r;
            const glm::dvec3 gradient = 4.0 * k * p - 8.0 * glm::dvec3(p.x, 0.0, p.z);
            return UnitHit{t, gradient};
        }
        a = b;
        fa = fb;
    }
    return std::nullopt;
}

// The torus in its own frame: about the y axis through its centre, scaled so
// that the major radius is 1 (the same t: the ray is scaled with it).
std::optional<UnitHit> torusHit(const Torus& torus, const glm::dvec3& o, const glm::dvec3& d, double tMin,
                                double tMax) {
    return unitTorus((o - torus.center) / torus.majorRadius, d / torus.majorRadius,
                     torus.minorRadius / torus.majorRadius, tMin, tMax);
}

}  // namespace

// --- Triangle meshes -------------------------------------------------------

class MeshBvh {
public:
    explicit MeshBvh(const TriangleMesh& source) {
        m_positions.reserve(source.positions.size() / 3);
        for (std::size_t i = 0; i + 2 < source.positions.size(); i += 3) {
            m_positions.emplace_back(source.positions[i], source.positions[i + 1], source.positions[i + 2]);
        }
        m_indices = source.indices;
        // A mesh without normals takes the ones the GL path computes
        // (CreasedNormals.h), as floats: the same surface.
        const std::vector<float> computed =
            source.normals.empty() ? computedVertexNormals(source.positions, source.indices) : std::vector<float>{};
        const std::vector<float>& normals = source.normals.empty() ? computed : source.normals;
        for (std::size_t i = 0; i + 2 < normals.size(); i += 3) m_normals.emplace_back(normals[i], normals[i + 1], normals[i + 2]);
        for (std::size_t i = 0; i + 1 < source.texcoords.size(); i += 2) {
            m_texcoords.emplace_back(source.texcoords[i], source.texcoords[i + 1]);
        }
        const std::size_t triangles = m_indices.size() / 3;
        m_order.resize(triangles);
        std::iota(m_order.begin(), m_order.end(), 0u);
        m_centroids.resize(triangles);
        for (std::size_t t = 0; t < triangles; ++t) {
            m_centroids[t] = (vertex(t, 0) + vertex(t, 1) + vertex(t, 2)) / 3.0;
        }
        if (triangles > 0) {
            m_nodes.emplace_back();
            build(0, 0, static_cast<std::uint32_t>(triangles));
        }
    }

    // The mesh's surface at a hit, beside UnitHit's t and normal.
    struct SurfacePoint {
        glm::dvec3 shadingNormal{0.0};
        std::size_t triangle = 0;
        glm::dvec2 texcoord{0.0};
    };

    std::optional<UnitHit> intersect(const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax,
                                     SurfacePoint& surface) const {
        if (m_nodes.empty()) return std::nullopt;
        std::optional<UnitHit> best;
        const glm::dvec3 inverse(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
        std::array<std::uint32_t, 128> stack;
        std::size_t depth = 0;
        stack[depth++] = 0;
        while (depth > 0) {
            const Node& node = m_nodes[stack[--depth]];
            if (!hitsBox(node, o, inverse, tMin, best ? best->t : tMax)) continue;
            if (node.count > 0) {
                for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                    triangle(m_order[i], o, d, tMin, best ? best->t : tMax, best, surface);
                }
            } else if (depth + 2 <= stack.size()) {
                stack[depth++] = node.first;
                stack[depth++] = node.first + 1;
            }
        }
        return best;
    }

private:
    struct Node {
        glm::dvec3 lo{0.0}, hi{0.0};
        std::uint32_t first = 0;  // leaf: first index into m_order; inner: left child (right = first + 1)
        std::uint32_t count = 0;  // triangles in a leaf, 0 for an inner node
    };

    glm::dvec3 vertex(std::size_t t, int corner) const { return m_positions[m_indices[3 * t + corner]]; }

    // Median split on the longest axis of the centroids: simple, and enough
    // for 100k triangles in seconds. An inner node's children are adjacent.
    void build(std::uint32_t node, std::uint32_t first, std::uint32_t count) {
        glm::dvec3 lo(kInfinity), hi(-kInfinity), clo(kInfinity), chi(-kInfinity);
        for (std::uint32_t i = first; i < first + count; ++i) {
            for (int c = 0; c < 3; ++c) {
                lo = glm::min(lo, vertex(m_order[i], c));
                hi = glm::max(hi, vertex(m_order[i], c));
            }
            clo = glm::min(clo, m_centroids[m_order[i]]);
            chi = glm::max(chi, m_centroids[m_order[i]]);
        }
        m_nodes[node].lo = lo;
        m_nodes[node].hi = hi;
        const glm::dvec3 extent = chi - clo;
        if (count <= 4 || (extent.x == 0.0 && extent.y == 0.0 && extent.z == 0.0)) {
            m_nodes[node].first = first;
            m_nodes[node].count = count;
            return;
        }
        const int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
        const std::uint32_t half = count / 2;
        std::nth_element(m_order.begin() + first, m_order.begin() + first + half, m_order.begin() + first + count,
                         [&](std::uint32_t a, std::uint32_t b) { return m_centroids[a][axis] < m_centroids[b][axis]; });
        const auto left = static_cast<std::uint32_t>(m_nodes.size());
        m_nodes.emplace_back();
        m_nodes.emplace_back();
        m_nodes[node].first = left;
        m_nodes[node].count = 0;
        build(left, first, half);
        build(left + 1, first + half, count - half);
    }

    static bool hitsBox(const Node& node, const glm::dvec3& o, const glm::dvec3& inverse, double tMin, double tMax) {
        for (int axis = 0; axis < 3; ++axis) {
            double a = (node.lo[axis] - o[axis]) * inverse[axis];
            double b = (node.hi[axis] - o[axis]) * inverse[axis];
            if (a > b) std::swap(a, b);
            if (std::isnan(a) || std::isnan(b)) continue;  // ray in the slab's plane
            tMin = std::max(tMin, a);
            tMax = std::min(tMax, b);
            if (tMin > tMax) return false;
        }
        return true;
    }

    // Möller–Trumbore, with the shading normal interpolated barycentrically.
    void triangle(std::uint32_t t, const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax,
                  std::optional<UnitHit>& best, SurfacePoint& surface) const {
        const glm::dvec3 a = vertex(t, 0), b = vertex(t, 1), c = vertex(t, 2);
        const glm::dvec3 e1 = b - a, e2 = c - a;
        const glm::dvec3 p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (det == 0.0) return;
        const double inverseDet = 1.0 / det;
        const glm::dvec3 s = o - a;
        const double u = glm::dot(s, p) * inverseDet;
        if (u < 0.0 || u > 1.0) return;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(d, q) * inverseDet;
        if (v < 0.0 || u + v > 1.0) return;
        const double hitT = glm::dot(e2, q) * inverseDet;
        if (!(hitT > tMin && hitT < tMax)) return;
        best = UnitHit{hitT, glm::cross(e1, e2)};
        surface.shadingNormal = (1.0 - u - v) * m_normals[m_indices[3 * t]] + u * m_normals[m_indices[3 * t + 1]] +
                                v * m_normals[m_indices[3 * t + 2]];
        surface.triangle = t;
        if (!m_texcoords.empty()) {
            surface.texcoord = (1.0 - u - v) * m_texcoords[m_indices[3 * t]] + u * m_texcoords[m_indices[3 * t + 1]] +
                               v * m_texcoords[m_indices[3 * t + 2]];
        }
    }

    std::vector<glm::dvec3> m_positions;
    std::vector<glm::dvec3> m_normals;
    std::vector<glm::dvec2> m_texcoords;  // empty: none
    std::vector<std::uint32_t> m_indices;
    std::vector<std::uint32_t> m_order;
    std::vector<glm::dvec3> m_centroids;
    std::vector<Node> m_nodes;
};

// --- The scene -------------------------------------------------------------

RayGeometry::RayGeometry(const Scene& scene) {
    m_objects.reserve(scene.objects.size());
    for (const Object& object : scene.objects) {
        // Rays go into the object's frame, where each shape is hit from its own
        // fields; normals come back by the inverse transpose (design.md §3).
        Placed placed{&object, glm::inverse(object.worldFromObject),
                      glm::transpose(glm::inverse(glm::dmat3(object.worldFromObject))), nullptr};
        if (auto mesh = std::get_if<TriangleMesh>(&object.shape)) placed.mesh = std::make_unique<MeshBvh>(*mesh);
        m_objects.push_back(std::move(placed));
    }
}

RayGeometry::~RayGeometry() = default;

std::optional<Hit> RayGeometry::intersect(const Ray& ray, double tMin, double tMax) const {
    std::optional<Hit> best;
    for (std::size_t i = 0; i < m_objects.size(); ++i) {
        const Placed& placed = m_objects[i];
        // Into the unit frame: p = o + t·d maps to o' + t·d', with the same t.
        const glm::dvec3 o(placed.objectFromWorld * glm::dvec4(ray.origin, 1.0));
        const glm::dvec3 d(glm::dmat3(placed.objectFromWorld) * ray.direction);
        const double limit = best ? best->t : tMax;
        MeshBvh::SurfacePoint shading;
        const std::optional<UnitHit> hit = std::visit(
            Overloaded{[&](const Sphere& sphere) { return sphereHit(sphere, o, d, tMin, limit); },
                       [&](const Plane& plane) { return planeHit(plane, o, d, tMin, limit); },
                       [&](const Box& box) { return boxHit(box, o, d, tMin, limit); },
                       [&](const Cylinder& cylinder) { return cylinderHit(cylinder, o, d, tMin, limit); },
                       [&](const Torus& torus) { return torusHit(torus, o, d, tMin, limit); },
                       [&](const TriangleMesh&) { return placed.mesh->intersect(o, d, tMin, limit, shading); }},
            placed.object->shape);
        if (!hit) continue;

        Hit world;
        world.t = hit->t;
        world.object = static_cast<int>(i);
        world.position = ray.origin + hit->t * ray.direction;
        const glm::dvec3 geometric = placed.worldNormalFromObject * hit->normal;
        world.geometricNormal = glm::normalize(geometric);
        if (placed.mesh) {
            const glm::dvec3 n = placed.worldNormalFromObject * shading.shadingNormal;
            const double length = glm::length(n);
            world.normal = length > 0.0 ? n / length : glm::dvec3(0.0);
            world.triangle = shading.triangle;
            world.texcoord = shading.texcoord;
        } else {
            world.normal = world.geometricNormal;  // analytic: the exact normal
        }
        best = world;
    }
    return best;
}

}  // namespace phongd::reference
