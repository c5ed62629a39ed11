#include "CreasedNormals.h"

#include "WorkBudget.h"

#include <glm/glm.hpp>

#include <cmath>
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

}  // namespace

CreasedNormals creasedNormals(const std::vector<float>& positions, const std::vector<std::uint32_t>& cornerPositions,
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
        for (std::uint32_t k = 0; k < 3; ++k) {
            std::uint32_t cornerA = std::uint32_t(3 * t + k), cornerB = std::uint32_t(3 * t + (k + 1) % 3);
            if (cornerPositions[cornerA] == cornerPositions[cornerB]) continue;  // no edge
            if (cornerPositions[cornerA] > cornerPositions[cornerB]) std::swap(cornerA, cornerB);
            const std::uint64_t edge = std::uint64_t(cornerPositions[cornerA]) << 32 | cornerPositions[cornerB];
            const auto [first, added] = firstUse.emplace(edge, FirstUse{std::uint32_t(t), cornerA, cornerB});
            if (added) continue;
            const glm::dvec3& other = direction[first->second.triangle];
            if (glm::dot(direction[t], other) < creaseCosine) continue;  // a hard edge (or a face of no area)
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

}  // namespace phongd
