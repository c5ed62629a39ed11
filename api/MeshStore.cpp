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
    if (!mesh || mesh->bytes > m_limit) return false;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (const auto held = m_byId.find(id); held != m_byId.end()) {
        m_order.splice(m_order.begin(), m_order, held->second);
        return true;
    }
    while (m_bytes + mesh->bytes > m_limit && !m_order.empty()) {
        m_bytes -= m_order.back().mesh->bytes;
        m_byId.erase(m_order.back().id);
        m_order.pop_back();
        ++m_evictions;
    }
    m_bytes += mesh->bytes;
    m_order.push_front(Entry{id, std::move(mesh)});
    m_byId[id] = m_order.begin();
    ++m_uploads;
    return true;
}

std::shared_ptr<const StoredMesh> MeshStore::find(const std::string& id) {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto found = m_byId.find(id);
    if (found == m_byId.end()) {
        ++m_misses;
        return nullptr;
    }
    ++m_hits;
    m_order.splice(m_order.begin(), m_order, found->second);
    return found->second->mesh;
}

bool MeshStore::contains(const std::string& id) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_byId.count(id) != 0;
}

MeshStoreStats MeshStore::stats() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return {m_uploads, m_hits, m_misses, m_evictions, m_order.size(), m_bytes, m_limit};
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
