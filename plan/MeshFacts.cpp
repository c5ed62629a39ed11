#include "MeshFacts.h"

#include "CreasedNormals.h"
#include "Tessellation.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace phongd {

namespace {

// The one pass: each triangle's normals, edges and area, its corners where
// `position` puts vertex i.
template <typename Position>
MeshFacts walkTriangles(const TriangleMesh& mesh, Position position) {
    const std::vector<float> computed =
        mesh.normals.size() == mesh.positions.size() ? std::vector<float>{} : computedVertexNormals(mesh.positions, mesh.indices);
    const std::vector<float>& normals = computed.empty() ? mesh.normals : computed;
    auto normal = [&](std::uint32_t i) { return glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]); };
    // acos falls as its argument grows, so the largest angle is the acos of the
    // smallest cosine: one acos per mesh, not three per triangle.
    double smallestCos = 1.0, longestSquared = 0.0, area = 0.0;
    bool zeroNormal = false;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t ia = mesh.indices[t], ib = mesh.indices[t + 1], ic = mesh.indices[t + 2];
        const glm::dvec3 a = normal(ia), b = normal(ib), c = normal(ic);
        for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
            const double lp = glm::length(p), lq = glm::length(q);
            if (lp == 0.0 || lq == 0.0) {
                zeroNormal = true;
                continue;
            }
            smallestCos = std::min(smallestCos, std::clamp(glm::dot(p, q) / (lp * lq), -1.0, 1.0));
        }
        const glm::dvec3 pa = position(ia), pb = position(ib), pc = position(ic);
        longestSquared = std::max({longestSquared, glm::dot(pb - pa, pb - pa), glm::dot(pc - pb, pc - pb),
                                   glm::dot(pa - pc, pa - pc)});
        area += 0.5 * glm::length(glm::cross(pb - pa, pc - pa));
    }
    MeshFacts facts;
    facts.normalTurn = zeroNormal ? glm::pi<double>() : std::acos(smallestCos);
    facts.longestEdge = std::sqrt(longestSquared);
    facts.area = area;
    return facts;
}

// s² where the linear part is a rotation times a uniform scale s (LᵀL = s²I,
// to rounding), else 0.
double similarityScaleSquared(const glm::dmat3& linear) {
    const glm::dmat3 gram = glm::transpose(linear) * linear;
    const double s2 = (gram[0][0] + gram[1][1] + gram[2][2]) / 3.0;
    if (!(s2 > 0.0) || !std::isfinite(s2)) return 0.0;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            if (std::fabs(gram[c][r] - (c == r ? s2 : 0.0)) > 1e-12 * s2) return 0.0;
        }
    }
    return s2;
}

}  // namespace

MeshFacts measureMesh(const TriangleMesh& mesh) {
    return walkTriangles(mesh, [&](std::uint32_t i) {
        return glm::dvec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
    });
}

MeshFacts measureWorldMesh(const TriangleMesh& mesh, const glm::dmat4& worldFromObject) {
    return walkTriangles(mesh, [&](std::uint32_t i) {
        return glm::dvec3(worldFromObject *
                          glm::dvec4(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2], 1.0));
    });
}

MeshFacts worldMeshFacts(const MeshFacts& own, const TriangleMesh& mesh, const glm::dmat4& worldFromObject) {
    const double s2 = similarityScaleSquared(glm::dmat3(worldFromObject));
    if (s2 == 0.0) return measureWorldMesh(mesh, worldFromObject);
    MeshFacts world = own;
    if (s2 != 1.0) {  // a rotation or a translation alone changes neither
        world.longestEdge = own.longestEdge * std::sqrt(s2);
        world.area = own.area * s2;
    }
    return world;
}

MeshFactsCache& MeshFactsCache::shared() {
    static MeshFactsCache cache(kSharedEntries);
    return cache;
}

MeshFactsCache::Entry* MeshFactsCache::find(const TriangleMesh& mesh) {
    const Entry* held = m_entries.peek(mesh.contentDigest);
    if (!held) return nullptr;
    if (held->positions != mesh.positions.size() || held->normals != mesh.normals.size() ||
        held->indices != mesh.indices.size()) {
        // Not the mesh it was measured from: dropped, measured again.
        m_entries.erase(mesh.contentDigest);
        return nullptr;
    }
    return m_entries.find(mesh.contentDigest);
}

MeshFactsCache::Entry& MeshFactsCache::insert(const TriangleMesh& mesh, const MeshFacts& facts) {
    if (Entry* held = find(mesh)) return *held;  // measured meanwhile on another thread
    Entry entry;
    entry.positions = mesh.positions.size();
    entry.normals = mesh.normals.size();
    entry.indices = mesh.indices.size();
    entry.facts = facts;
    return *m_entries.insert(mesh.contentDigest, std::move(entry)).value;
}

MeshFacts MeshFactsCache::facts(const TriangleMesh& mesh) {
    if (mesh.contentDigest.empty()) return measureMesh(mesh);
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (const Entry* held = find(mesh)) {
            ++m_stats.hits;
            return held->facts;
        }
        ++m_stats.misses;
    }
    // Measured without the lock: a large mesh takes milliseconds, which
    // another worker's frame need not wait for.
    const MeshFacts measured = measureMesh(mesh);
    std::lock_guard<std::mutex> lock(m_mutex);
    insert(mesh, measured);
    return measured;
}

double MeshFactsCache::coveredPixels(const TriangleMesh& mesh, const glm::dmat4& clipFromObject, int width, int height,
                                     const std::function<double()>& compute) {
    if (mesh.contentDigest.empty()) return compute();
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (const Entry* held = find(mesh)) {
            for (std::size_t i = 0; i < held->viewCount; ++i) {
                const View& view = held->views[i];
                if (view.width == width && view.height == height && view.clipFromObject == clipFromObject) {
                    ++m_stats.viewHits;
                    return view.pixels;
                }
            }
        }
        ++m_stats.viewMisses;
    }
    const double pixels = compute();
    std::lock_guard<std::mutex> lock(m_mutex);
    // Kept only beside the mesh's facts: an entry is made by facts(), which
    // the analysis asks for first.
    if (Entry* held = find(mesh)) {
        held->views[held->nextView] = View{clipFromObject, width, height, pixels};
        held->nextView = (held->nextView + 1) % kViews;
        held->viewCount = std::min(held->viewCount + 1, kViews);
    }
    return pixels;
}

MeshFactsStats MeshFactsCache::stats() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    MeshFactsStats stats = m_stats;
    stats.entries = m_entries.size();
    return stats;
}

}  // namespace phongd
