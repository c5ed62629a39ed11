#include "CreasedNormals.h"

#include "WorkBudget.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace phongd {

namespace {

// Corners joined into groups (union–find, with path halving).
class CornerGroups {
public:
    explicit CornerGroups(std::size_t corners) : m_parent(corners) {
        std::iota(m_parent.begin(), m_parent.end(), std::uint32_t(0));
    }
    std::uint32_t find(std::uint32_t corner) {
        while (m_parent[corner] != corner) {
            m_parent[corner] = m_parent[m_parent[corner]];
            corner = m_parent[corner];
        }
        return corner;
    }
    void join(std::uint32_t a, std::uint32_t b) { m_parent[find(a)] = find(b); }

private:
    std::vector<std::uint32_t> m_parent;
};

// Each position's first position at the same place: in the same cell of a
// grid 2^-20 of the mesh's largest extent on a side. So a mesh that repeats a
// point (a UV sphere's seam and poles, split for their texture coordinates,
// or made of sin and cos, where sin 2π is not 0) has one point there. Equal
// coordinates are always one place. Two points a float's rounding apart fall
// on either side of a cell's side with a chance of about 2^20 × their
// distance ÷ the extent: 3 in 100 for two floats a last bit apart half the
// extent from the lowest point, 10^-9 for sin 2π's 10^-16 beside a 0, the
// cells' sides being at odd multiples of half a cell, where round numbers
// are not. One hash lookup a point.
std::vector<std::uint32_t> firstAtTheSamePlace(const std::vector<float>& positions) {
    const std::size_t count = positions.size() / 3;
    glm::dvec3 low(std::numeric_limits<double>::max()), high(std::numeric_limits<double>::lowest());
    for (std::size_t p = 0; p < count; ++p) {
        const glm::dvec3 at(positions[3 * p], positions[3 * p + 1], positions[3 * p + 2]);
        low = glm::min(low, at);
        high = glm::max(high, at);
    }
    const double extent = count > 0 ? std::max({high.x - low.x, high.y - low.y, high.z - low.z}) : 0.0;
    const double perCell = extent > 0.0 ? std::ldexp(1.0 / extent, 20) : 0.0;
    std::unordered_map<std::uint64_t, std::uint32_t> firstIn;  // by cell: 21 bits an axis (0 … 2^20 + 1)
    firstIn.reserve(count);
    std::vector<std::uint32_t> first(count);
    for (std::size_t p = 0; p < count; ++p) {
        // Cells centred on the multiples of their size from the lowest
        // point: a symmetric mesh's 0 (where sin 2π falls just short of it)
        // is a cell's middle, not its side.
        auto cell = [&](int axis) { return std::uint64_t((double(positions[3 * p + axis]) - low[axis]) * perCell + 0.5); };
        const std::uint64_t key = cell(0) << 42 | cell(1) << 21 | cell(2);
        first[p] = firstIn.emplace(key, std::uint32_t(p)).first->second;
    }
    return first;
}

// creasedNormals() over corners whose positions are already one per place.
CreasedNormals creasedAtPlaces(const std::vector<float>& positions, const std::vector<std::uint32_t>& cornerPositions,
                               double creaseAngleDegrees) {
    const std::size_t triangles = cornerPositions.size() / 3;
    auto at = [&](std::uint32_t p) {
        return glm::dvec3(positions[3 * std::size_t(p)], positions[3 * std::size_t(p) + 1], positions[3 * std::size_t(p) + 2]);
    };
    // Each face's normal weighted by its area (twice it: the cross product),
    // and its direction (zero where it has no area).
    std::vector<glm::dvec3> weighted(triangles), direction(triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        const glm::dvec3 a = at(cornerPositions[3 * t]), b = at(cornerPositions[3 * t + 1]), c = at(cornerPositions[3 * t + 2]);
        weighted[t] = glm::cross(b - a, c - a);
        const double length = glm::length(weighted[t]);
        direction[t] = length > 0.0 ? weighted[t] / length : glm::dvec3(0.0);
    }

    // Across each edge, the corners at either end join those of the first face
    // that used the edge, where the two faces are within the crease angle.
    const double creaseCosine = std::cos(creaseAngleDegrees * 3.14159265358979323846 / 180.0);
    struct FirstUse {
        std::uint32_t triangle;
        std::uint32_t cornerAtLow, cornerAtHigh;  // its corners at the edge's lower and higher position
    };
    std::unordered_map<std::uint64_t, FirstUse> firstUse;
    firstUse.reserve(cornerPositions.size());
    CornerGroups groups(cornerPositions.size());
    for (std::size_t t = 0; t < triangles; ++t) {
        checkWorkBudget();
        // A face of no area claims no edge: a face beside it would meet
        // its zero direction as a hard edge (a UV sphere's pole, where
        // the faces of no area come first). It is joined below.
        if (direction[t] == glm::dvec3(0.0)) continue;
        for (std::uint32_t k = 0; k < 3; ++k) {
            std::uint32_t cornerA = std::uint32_t(3 * t + k), cornerB = std::uint32_t(3 * t + (k + 1) % 3);
            if (cornerPositions[cornerA] == cornerPositions[cornerB]) continue;  // no edge
            if (cornerPositions[cornerA] > cornerPositions[cornerB]) std::swap(cornerA, cornerB);
            const std::uint64_t edge = std::uint64_t(cornerPositions[cornerA]) << 32 | cornerPositions[cornerB];
            const auto [first, added] = firstUse.emplace(edge, FirstUse{std::uint32_t(t), cornerA, cornerB});
            if (added) continue;
            const glm::dvec3& other = direction[first->second.triangle];
            if (glm::dot(direction[t], other) < creaseCosine) continue;  // a hard edge
            groups.join(cornerA, first->second.cornerAtLow);
            groups.join(cornerB, first->second.cornerAtHigh);
        }
    }

    // A face of no area has no direction to join by: each of its corners
    // joins the first corner of a face with area at its position, where there
    // is one (it adds nothing to that normal, and shares it).
    std::vector<std::uint32_t> firstCornerAt(positions.size() / 3, UINT32_MAX);
    for (std::size_t corner = 0; corner < cornerPositions.size(); ++corner) {
        std::uint32_t& first = firstCornerAt[cornerPositions[corner]];
        if (first == UINT32_MAX && direction[corner / 3] != glm::dvec3(0.0)) first = std::uint32_t(corner);
    }
    for (std::size_t corner = 0; corner < cornerPositions.size(); ++corner) {
        const std::uint32_t first = firstCornerAt[cornerPositions[corner]];
        if (direction[corner / 3] == glm::dvec3(0.0) && first != UINT32_MAX) groups.join(std::uint32_t(corner), first);
    }

    // One normal per group: the sum of its faces' weighted normals, in face
    // order, normalised.
    std::vector<glm::dvec3> sums;
    std::vector<std::uint32_t> normalOfGroup(cornerPositions.size(), UINT32_MAX);
    CreasedNormals result;
    result.normalOfCorner.resize(cornerPositions.size());
    for (std::size_t corner = 0; corner < cornerPositions.size(); ++corner) {
        std::uint32_t& normal = normalOfGroup[groups.find(std::uint32_t(corner))];
        if (normal == UINT32_MAX) {
            normal = std::uint32_t(sums.size());
            sums.emplace_back(0.0);
        }
        sums[normal] += weighted[corner / 3];
        result.normalOfCorner[corner] = normal;
    }
    result.normals.reserve(3 * sums.size());
    for (const glm::dvec3& sum : sums) {
        const double length = glm::length(sum);
        const glm::dvec3 n = length > 0.0 ? sum / length : glm::dvec3(0.0);
        result.normals.insert(result.normals.end(), {float(n.x), float(n.y), float(n.z)});
    }
    return result;
}

}  // namespace

CreasedNormals creasedNormals(const std::vector<float>& positions, const std::vector<std::uint32_t>& cornerPositions,
                              double creaseAngleDegrees) {
    const std::vector<std::uint32_t> samePlace = firstAtTheSamePlace(positions);
    std::vector<std::uint32_t> places(cornerPositions.size());
    for (std::size_t corner = 0; corner < places.size(); ++corner) places[corner] = samePlace[cornerPositions[corner]];
    return creasedAtPlaces(positions, places, creaseAngleDegrees);
}

std::vector<float> computedVertexNormals(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices) {
    const std::size_t vertices = positions.size() / 3;
    const std::size_t corners = indices.size() - indices.size() % 3;
    auto at = [&](std::uint32_t v) { return glm::dvec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]); };
    // Over each vertex's own faces first: the whole answer for a vertex alone
    // at its place, whose faces all use it (one group of them or several, the
    // rule gives it the average of them all).
    std::vector<glm::dvec3> sums(vertices, glm::dvec3(0.0));
    for (std::size_t t = 0; t < corners; t += 3) {
        checkWorkBudget();
        const glm::dvec3 a = at(indices[t]);
        const glm::dvec3 weighted = glm::cross(at(indices[t + 1]) - a, at(indices[t + 2]) - a);
        for (std::size_t k = 0; k < 3; ++k) sums[indices[t + k]] += weighted;
    }
    std::vector<float> normals(3 * vertices, 0.0f);
    for (std::size_t v = 0; v < vertices; ++v) {
        const double length = glm::length(sums[v]);
        if (length == 0.0) continue;  // unused, or faces of no area
        const glm::dvec3 n = sums[v] / length;
        normals[3 * v] = float(n.x), normals[3 * v + 1] = float(n.y), normals[3 * v + 2] = float(n.z);
    }

    // Places that hold several vertices: the rule over the faces that touch
    // them (every face around such a place, and so every edge that can join
    // two of them), in the faces' order.
    const std::vector<std::uint32_t> place = firstAtTheSamePlace(positions);
    std::vector<std::uint8_t> shared(vertices, 0);
    for (std::size_t v = 0; v < vertices; ++v) {
        if (place[v] != v) shared[v] = shared[place[v]] = 1;
    }
    std::vector<std::uint32_t> touching;  // corners of those faces: their vertices
    for (std::size_t t = 0; t < corners; t += 3) {
        if (shared[indices[t]] || shared[indices[t + 1]] || shared[indices[t + 2]]) {
            touching.insert(touching.end(), indices.begin() + std::ptrdiff_t(t), indices.begin() + std::ptrdiff_t(t + 3));
        }
    }
    if (touching.empty()) return normals;
    std::vector<std::uint32_t> places(touching.size());
    for (std::size_t corner = 0; corner < touching.size(); ++corner) places[corner] = place[touching[corner]];
    const CreasedNormals creased = creasedAtPlaces(positions, places, kCreaseAngleDegrees);

    // A vertex at a shared place whose corners are all of one group takes its
    // normal; one whose corners are of several keeps its own faces' average.
    constexpr std::uint32_t kNone = UINT32_MAX, kSeveral = UINT32_MAX - 1;
    std::vector<std::uint32_t> groupOf(vertices, kNone);
    for (std::size_t corner = 0; corner < touching.size(); ++corner) {
        const std::uint32_t v = touching[corner];
        if (!shared[v]) continue;
        const std::uint32_t normal = creased.normalOfCorner[corner];
        groupOf[v] = groupOf[v] == kNone || groupOf[v] == normal ? normal : kSeveral;
    }
    for (std::size_t v = 0; v < vertices; ++v) {
        if (groupOf[v] == kNone || groupOf[v] == kSeveral) continue;
        std::copy_n(creased.normals.begin() + 3 * std::ptrdiff_t(groupOf[v]), 3, normals.begin() + 3 * std::ptrdiff_t(v));
    }
    return normals;
}

}  // namespace phongd
