#pragma once
// What a frame's analysis (FrameAnalysis.h) needs of a mesh's triangles,
// worked out in one pass over them and kept by the mesh's content digest, so
// that a mesh seen before (uploaded once, or sent again inline or as a file)
// is not walked again:
//  - for the error model: the largest turn between two vertex normals of one
//    triangle, and the longest edge;
//  - for the cost estimate: the triangles' total area (the layers of itself a
//    ray crosses), and the pixels they cover in a given view, kept for the
//    last few views each mesh was seen in.
// A mesh with no content digest (a scene built in code) is walked each time:
// nothing names it, so nothing can be kept for it. Plain data, no GL.
// Thread: any.
#include "LruMap.h"
#include "Scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace phongd {

// In the mesh's own frame, as its arrays give it.
struct MeshFacts {
    // The largest angle between two vertex normals of one triangle (the
    // area-weighted ones where the mesh gives none); π where a normal is zero,
    // since nothing about that triangle's shading is predictable.
    double normalTurn = 0.0;
    double longestEdge = 0.0;  // its own units
    double area = 0.0;         // the sum of its triangles' areas, its own units²
};

// One pass over the mesh's triangles.
MeshFacts measureMesh(const TriangleMesh& mesh);

// The same facts in world units under worldFromObject: from the mesh's own
// where the transform's linear part is a rotation times a uniform scale s
// (edges scale by s, areas by s²); walked again in world space otherwise,
// since a shear or an unequal scale stretches each edge by its own direction.
// normalTurn is the mesh's own either way, as the error model reads it.
MeshFacts worldMeshFacts(const MeshFacts& own, const TriangleMesh& mesh, const glm::dmat4& worldFromObject);
// The walk of the general case, for any transform: what the cached facts stand for.
MeshFacts measureWorldMesh(const TriangleMesh& mesh, const glm::dmat4& worldFromObject);

struct MeshFactsStats {
    std::uint64_t hits = 0;        // facts found
    std::uint64_t misses = 0;      // facts measured (a mesh with a digest not held)
    std::uint64_t viewHits = 0;    // covered pixels found for a view seen before
    std::uint64_t viewMisses = 0;  // covered pixels computed
    std::size_t entries = 0;
};

class MeshFactsCache {
public:
    // At least one entry: facts() returns what insert() keeps.
    explicit MeshFactsCache(std::size_t maxEntries) : m_entries(std::max<std::size_t>(maxEntries, 1)) {}

    // The one every frame's analysis uses.
    static MeshFactsCache& shared();

    // The mesh's facts: kept under its contentDigest, measured where not held
    // (or where the digest is empty, then not kept). An entry also records
    // the sizes of the arrays it was measured from, and is measured again
    // should a mesh carry its digest but other sizes.
    MeshFacts facts(const TriangleMesh& mesh);

    // The pixels the mesh covers in the view clipFromObject at width ×
    // height: `compute()`'s answer, kept with the mesh's entry for the last
    // kViews views (compared exactly); computed each time without a digest.
    double coveredPixels(const TriangleMesh& mesh, const glm::dmat4& clipFromObject, int width, int height,
                         const std::function<double()>& compute);

    MeshFactsStats stats() const;

    static constexpr std::size_t kViews = 4;
    static constexpr std::size_t kSharedEntries = 1024;  // under 1 kB each, its views included

private:
    struct View {
        glm::dmat4 clipFromObject{0.0};
        int width = 0, height = 0;
        double pixels = 0.0;
    };
    struct Entry {
        std::size_t positions = 0, normals = 0, indices = 0;
        MeshFacts facts;
        std::array<View, kViews> views{};
        std::size_t viewCount = 0, nextView = 0;  // a ring: the oldest view is replaced
    };

    // The entry held for the mesh, moved to the front; nullptr where none.
    // Called with m_mutex held.
    Entry* find(const TriangleMesh& mesh);
    Entry& insert(const TriangleMesh& mesh, const MeshFacts& facts);

    mutable std::mutex m_mutex;
    LruMap<std::string, Entry> m_entries;  // by content digest, a cost of 1 an entry
    MeshFactsStats m_stats;
};

}  // namespace phongd
