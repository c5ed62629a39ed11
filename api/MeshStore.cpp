#include "MeshStore.h"

#include <set>

namespace phongd {

namespace {

thread_local MeshStore* t_store = nullptr;

constexpr std::string_view kIdPrefix = "sha256:";

}  // namespace

std::size_t storedMeshBytes(const TriangleMesh& mesh, const Material& material) {
    // The arrays, and each texture once however many parts share it; a round
    // figure for the bookkeeping, so that empty meshes still cost something.
    constexpr std::size_t kOverhead = 256;
    std::size_t bytes = kOverhead + sizeof(float) * (mesh.positions.size() + mesh.normals.size() + mesh.texcoords.size()) +
                        sizeof(std::uint32_t) * mesh.indices.size() + sizeof(MeshPart) * mesh.parts.size();
    std::set<const Texture*> textures;
    const auto count = [&](const Material& m) {
        const Texture* texture = m.colorTexture.get();
        if (texture && textures.insert(texture).second) bytes += sizeof(float) * texture->texels.size();
    };
    count(material);
    for (const MeshPart& part : mesh.parts) count(part.material);
    return bytes;
}

bool isMeshId(std::string_view id) {
    if (id.size() != kIdPrefix.size() + 64 || id.substr(0, kIdPrefix.size()) != kIdPrefix) return false;
    for (char c : id.substr(kIdPrefix.size())) {
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    }
    return true;
}

bool MeshStore::insert(const std::string& id, std::shared_ptr<const StoredMesh> mesh) {
    if (!mesh) return false;
    const std::size_t bytes = mesh->bytes;
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto inserted = m_meshes.insert(id, std::move(mesh), bytes);
    m_uploads += inserted.added;
    m_evictions += inserted.evicted;
    return inserted.value != nullptr;  // held now, whether just kept or kept before
}

std::shared_ptr<const StoredMesh> MeshStore::find(const std::string& id) {
    std::lock_guard<std::mutex> lock(m_mutex);
    const std::shared_ptr<const StoredMesh>* held = m_meshes.find(id);
    if (!held) {
        ++m_misses;
        return nullptr;
    }
    ++m_hits;
    return *held;
}

bool MeshStore::contains(const std::string& id) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_meshes.peek(id) != nullptr;
}

MeshStoreStats MeshStore::stats() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return {m_uploads, m_hits, m_misses, m_evictions, m_meshes.size(), m_meshes.cost(), m_meshes.limit()};
}

MeshStore::Use::Use(MeshStore& store) : m_previous(t_store) { t_store = &store; }

MeshStore::Use::~Use() { t_store = m_previous; }

TriangleMesh readStoredMesh(FieldReader& reader, Material& material) {
    const std::string pointer = reader.pointerOf("mesh");
    for (const char* other : {"positions", "normals", "indices", "gltf", "obj", "mtl", "file"}) {
        if (reader.field(other)) reader.problems().add(reader.pointerOf(other), "cannot be combined with mesh");
    }
    const nlohmann::json* value = reader.field("mesh");
    if (!value->is_string() || !isMeshId(value->get_ref<const std::string&>())) {
        reader.problems().add(pointer, "must be the id of an uploaded mesh: \"sha256:\" and 64 lower-case hex digits, "
                                       "as PUT /v1/meshes answers");
        return {};
    }
    const std::string& id = value->get_ref<const std::string&>();
    const std::shared_ptr<const StoredMesh> stored = t_store ? t_store->find(id) : nullptr;
    if (!stored) {
        reader.problems().add(pointer, "unknown mesh, upload it: " + id +
                                           " was never uploaded here, or has been dropped for room (PUT /v1/meshes)");
        return {};
    }
    material = stored->material;
    return stored->mesh;
}

}  // namespace phongd
