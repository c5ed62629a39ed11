#pragma once
// Meshes uploaded once (PUT /v1/meshes) and referenced by id in later scenes
// ({"type": "mesh", "mesh": "sha256:…"}), so that a client does not send the
// same triangles with every request, and the service does not read them again.
//
// An id is "sha256:" and the SHA-256 of what was uploaded (MeshUpload.h says
// of which bytes), so a client can compute it before it asks. The store keeps
// each mesh as the parser read it (its parts, their materials and textures)
// and drops the least recently used ones once the bytes held pass its limit;
// a scene naming a mesh it does not hold (never uploaded, or dropped) is
// refused at the field, "unknown mesh, upload it". Thread: any.
#include "FieldReader.h"
#include "Limits.h"
#include "LruMap.h"
#include "Scene.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace phongd {

// What an upload made: the mesh, and the material of its file (the base the
// scene's "material" fields override, as for a mesh "file").
struct StoredMesh {
    TriangleMesh mesh;
    Material material;
    std::size_t bytes = 0;  // what it holds: its arrays and its textures' texels
};

struct MeshStoreStats {
    std::uint64_t uploads = 0;    // meshes stored (an upload of a mesh already held is not one)
    std::uint64_t hits = 0;       // scene references found
    std::uint64_t misses = 0;     // scene references to a mesh not held
    std::uint64_t evictions = 0;  // meshes dropped for room
    std::size_t entries = 0;
    std::size_t bytes = 0;
    std::size_t limitBytes = 0;
};

// The bytes a mesh and its material hold, as the store counts them.
std::size_t storedMeshBytes(const TriangleMesh& mesh, const Material& material);

// Whether `id` is written as an id is: "sha256:" and 64 lower-case hex digits.
bool isMeshId(std::string_view id);

class MeshStore {
public:
    explicit MeshStore(std::size_t limitBytes) : m_meshes(limitBytes) {}

    // Keeps the mesh under `id` unless it alone is over the limit (false:
    // not kept). A second upload of an id held only makes it the most recent.
    bool insert(const std::string& id, std::shared_ptr<const StoredMesh> mesh);
    // A hit moves the entry to the front; a miss is counted.
    std::shared_ptr<const StoredMesh> find(const std::string& id);
    // Held, without counting a hit or a miss or moving it.
    bool contains(const std::string& id) const;
    MeshStoreStats stats() const;

    // While a Use lives, the scenes parsed on its thread resolve "mesh" ids in
    // `store` (SceneParser.cpp); elsewhere every id is unknown.
    class Use {
    public:
        explicit Use(MeshStore& store);
        ~Use();
        Use(const Use&) = delete;
        Use& operator=(const Use&) = delete;

    private:
        MeshStore* m_previous;
    };

private:
    mutable std::mutex m_mutex;
    LruMap<std::string, std::shared_ptr<const StoredMesh>> m_meshes;  // costs in bytes (StoredMesh::bytes)
    std::uint64_t m_uploads = 0, m_hits = 0, m_misses = 0, m_evictions = 0;
};

// A mesh object's "mesh" field (the parser's part): the stored mesh named by
// the id, and its file's material into `material`; a problem at the field
// where the id is malformed or unknown, or where it is combined with another
// source of triangles.
TriangleMesh readStoredMesh(FieldReader& reader, Material& material);

}  // namespace phongd
