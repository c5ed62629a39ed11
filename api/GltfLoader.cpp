#include "GltfLoader.h"

#include "BudgetedChars.h"
#include "GltfDataUris.h"
#include "GltfTextures.h"
#include "MaterialMapping.h"
#include "GltfBufferUse.h"
#include "TinyGltf.h"
#include "WorkBudget.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace phongd {

namespace {

using nlohmann::json;

// What reading the asset's JSON allocates, per value of each kind: the DOM's
// share (as api/CompactJson.cpp counts it), and for every JSON object the
// largest record tinygltf may fill from it (its Material, some 2 KiB).
constexpr std::size_t kValueBytes = 16;
constexpr std::size_t kArrayElementBytes = 2 * kValueBytes;
constexpr std::size_t kContainerBytes = 64;
constexpr std::size_t kMemberBytes = 96;
constexpr std::size_t kStringBytes = 48;
constexpr std::size_t kRecordBytes = sizeof(tinygltf::Material);

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbJsonChunk = 0x4E4F534A;  // "JSON"

std::string plural(std::size_t count, const char* noun) {
    return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

// A uri of the asset that names another file (not a data: URI).
struct FileReference {
    std::string where;  // "buffers[0].uri"
    std::string uri;
};

// A SAX pass over the asset's JSON before tinygltf reads it: the nesting (tinygltf
// reads "extras" recursively), what reading it would cost, and the buffers'
// and images' URIs that name other files. Strings cost their size, like the
// buffers they hold; the request's body limit bounds them.
class DescriptionCheck {
public:
    explicit DescriptionCheck(int maxDepth) : m_maxDepth(maxDepth) {}

    bool null() { return value(kValueBytes); }
    bool boolean(bool) { return value(kValueBytes); }
    bool number_integer(json::number_integer_t v) { return value(kValueBytes) && countOrIndex(v >= 0); }
    bool number_unsigned(json::number_unsigned_t v) {
        if (inRecord()) use.number(m_keys[0], m_index[1] - 1, m_keys[2], v);
        return value(kValueBytes);
    }
    bool number_float(json::number_float_t, const json::string_t&) { return value(kValueBytes) && countOrIndex(false); }
    bool binary(json::binary_t&) { return value(kValueBytes); }
    bool string(json::string_t& s) {
        // buffers[i].uri, images[i].uri: root object (depth 1), the array (2), its element (3).
        if (m_keys.size() == 3 && (m_keys[0] == "buffers" || m_keys[0] == "images") && m_keys[2] == "uri" &&
            s.rfind("data:", 0) != 0) {
            references.push_back({m_keys[0] + "[" + std::to_string(m_index[1] - 1) + "].uri", s});
        }
        if (m_keys.size() == 3 && (m_keys[0] == "buffers" || m_keys[0] == "images") && m_keys[2] == "uri" &&
            isTinygltfDataUri(s)) {
            ++dataUris;
        }
        if (inRecord()) use.string(m_keys[0], m_index[1] - 1, m_keys[2], s);
        return value(kStringBytes);
    }
    bool start_object(std::size_t) {
        if (!open(false)) return false;
        return charge(kRecordBytes);
    }
    bool key(json::string_t& k) {
        m_keys.back() = k;
        return charge(kMemberBytes + k.size());
    }
    bool end_object() { return close(); }
    bool start_array(std::size_t) { return open(true); }
    bool end_array() { return close(); }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception&) {
        problem = "is not valid JSON (at byte " + std::to_string(position) + " of the asset's JSON)";
        return false;
    }

    std::string problem;
    std::vector<FileReference> references;  // the uris that name another file, in order
    std::size_t dataUris = 0;                // the data: uris tinygltf would decode itself
    GltfBufferUse use;

private:
    // A member of a top-level record, as accessors[3].count: root object
    // (depth 1), the section's array (2), the record (3).
    bool inRecord() const { return m_keys.size() == 3 && m_array[1] && !m_array[2] && m_index[1] > 0; }
    // The schema's offsets, lengths, counts and indices are integers >= 0;
    // tinygltf reads any other number there as 0, so an asset that says
    // "byteOffset": -12 would be read at offset 0 instead of refused.
    bool countOrIndex(bool nonNegativeInteger) {
        static constexpr std::string_view kFields[] = {"byteOffset", "byteLength", "byteStride", "count",
                                                       "buffer", "bufferView", "indices", "material",
                                                       "mesh", "mode", "componentType", "scene",
                                                       "POSITION", "NORMAL"};
        if (nonNegativeInteger || m_array.empty() || m_array.back()) return true;
        const std::string& field = m_keys.back();
        if (std::find(std::begin(kFields), std::end(kFields), field) == std::end(kFields)) return true;
        for (const std::string& key : m_keys) {
            if (key == "extras" || key == "extensions") return true;  // the asset's own data, any numbers
        }
        problem = where() + " must be an integer >= 0";
        return false;
    }
    // The member being read, as "accessors[0].byteOffset".
    std::string where() const {
        std::string path;
        for (std::size_t level = 0; level < m_keys.size(); ++level) {
            if (m_array[level]) {
                path += "[" + std::to_string(m_index[level] - 1) + "]";
            } else {
                path += (path.empty() ? "" : ".") + m_keys[level];
            }
        }
        return path;
    }

    bool open(bool array) {
        if (!value(kContainerBytes)) return false;
        if (static_cast<int>(m_keys.size()) >= m_maxDepth) {
            problem = "nests deeper than " + std::to_string(m_maxDepth) + " levels";
            return false;
        }
        m_keys.emplace_back();
        m_array.push_back(array);
        m_index.push_back(0);
        return true;
    }
    bool close() {
        m_keys.pop_back();
        m_array.pop_back();
        m_index.pop_back();
        return true;
    }
    bool value(std::size_t bytes) {
        checkWorkBudget();
        if (!m_array.empty() && m_array.back()) {
            ++m_index.back();
            bytes += kArrayElementBytes;
        }
        return charge(bytes);
    }
    bool charge(std::size_t bytes) {
        m_cost += bytes;
        if (m_cost > kMaxGltfDescriptionBytes) {
            problem = "has a scene description (its JSON) too large to read: at most " +
                      std::to_string(kMaxGltfDescriptionBytes >> 20) + " MiB once read, about 30,000 JSON objects";
            return false;
        }
        return true;
    }

    int m_maxDepth;
    std::size_t m_cost = 0;
    std::vector<std::string> m_keys;  // per open container: the member being read (objects)
    std::vector<bool> m_array;
    std::vector<std::size_t> m_index;  // per open array: elements begun so far
};

// tinygltf reads a uri's file through these callbacks, from the file set: by
// the path it makes of the uri (it percent-decodes it and turns '+' into a
// space), which ExternalFiles maps to the file its uri was resolved to before
// tinygltf ran. A path not in the map does not exist; nothing is ever written.
struct ExternalFiles {
    std::map<std::string, const std::string*> byPath;
};

// The path tinygltf 2.7.0 (dlib::urldecode) makes of a uri, with the base folder "".
std::string tinygltfPathOf(std::string_view uri) {
    auto hex = [](char c) {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return 0;
    };
    std::string path;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            path += ' ';
        } else if (uri[i] == '%' && uri.size() > i + 2) {
            path += static_cast<char>(hex(uri[i + 1]) << 4 | hex(uri[i + 2]));
            i += 2;
        } else {
            path += uri[i];
        }
    }
    return path;
}

bool externalFileExists(const std::string& path, void* files) {
    return static_cast<const ExternalFiles*>(files)->byPath.count(path) != 0;
}
std::string externalFilePath(const std::string& path, void*) { return path; }
bool readExternalFile(std::vector<unsigned char>* out, std::string* error, const std::string& path, void* files) {
    const auto& byPath = static_cast<const ExternalFiles*>(files)->byPath;
    const auto it = byPath.find(path);
    if (it == byPath.end()) {
        if (error) *error = "not among the scene's files";
        return false;
    }
    out->assign(it->second->begin(), it->second->end());
    return true;
}
bool writeNoFile(std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
    if (error) *error = "phongd writes no files";
    return false;
}

// A .glb with its JSON chunk (ending at jsonEnd) replaced by text, padded with
// spaces to 4 bytes as the format asks, and the chunks after it as they were,
// up to the length its header declares (tinygltf reads no further).
std::string glbWithJson(std::string_view glb, std::size_t jsonEnd, std::string text) {
    text.append((4 - text.size() % 4) % 4, ' ');
    std::uint32_t header[5];
    std::memcpy(header, glb.data(), sizeof header);
    const std::string_view rest = glb.substr(jsonEnd, header[2] - jsonEnd);
    header[2] = static_cast<std::uint32_t>(sizeof header + text.size() + rest.size());
    header[3] = static_cast<std::uint32_t>(text.size());
    std::string out(reinterpret_cast<const char*>(header), sizeof header);
    out += text;
    out += rest;
    return out;
}

std::string firstLine(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    if (line.size() > 200) line = line.substr(0, 200) + "…";
    return line;
}

// One accessor's elements, where they lie in their buffer.
struct AccessorView {
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int componentType = 0;
};

std::size_t componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return 4;
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

class GltfMesh {
public:
    GltfMesh(const tinygltf::Model& model, const GltfImageBytes& images, const Limits& limits)
        : m_model(model), m_limits(limits), m_textures(model, images, limits) {}

    LoadedMesh build();

private:
    struct Instance {
        const tinygltf::Primitive* primitive;
        std::string where;  // "meshes[m].primitives[p]"
        glm::dmat4 world;
        AccessorView positions;
        AccessorView normals;  // count 0: none
        AccessorView texcoords;  // TEXCOORD_0; count 0: none
        AccessorView indices;  // count 0: none, the vertices in order
        std::size_t triangles = 0;
    };

    bool fail(std::string detail) {
        if (!m_problem) m_problem = std::move(detail);
        return false;
    }
    bool collectInstances();
    bool localTransform(const tinygltf::Node& node, std::size_t index, glm::dmat4& local);
    bool planPrimitive(const tinygltf::Primitive& primitive, const std::string& where, const glm::dmat4& world);
    bool accessor(int index, int type, std::initializer_list<int> componentTypes, std::size_t maxCount,
                  const std::string& limit, const std::string& role, AccessorView& view);
    bool emit(const Instance& instance, TriangleMesh& mesh);
    // Each vertex placed by its node, with its texture coordinates where the mesh has any.
    bool emitPlacedVertices(const Instance& instance, const glm::dmat3& normalFromMesh, TriangleMesh& mesh);
    // Vertex i's normal turned by normalFromMesh and made unit length (a zero
    // normal stays zero); false, with the problem, where it is not finite.
    bool placedNormal(const Instance& instance, const glm::dmat3& normalFromMesh, std::size_t i, glm::dvec3& normal);
    // emit's two most common cases, without its per-element work: vertices
    // whose node does not move them (and no texture coordinates), and a
    // triangle list by indices, not mirrored.
    bool emitUnplacedVertices(const Instance& instance, const glm::dmat3& normalFromMesh, TriangleMesh& mesh);
    bool emitListedTriangles(const Instance& instance, std::size_t base, TriangleMesh& mesh);
    bool material(LoadedMesh& loaded);
    bool baseColorTexture(int materialIndex, Material& material);

    const tinygltf::Model& m_model;
    const Limits& m_limits;
    GltfTextures m_textures;
    std::vector<std::pair<int, glm::dmat4>> m_meshNodes;  // mesh index, world from mesh
    std::vector<Instance> m_instances;
    bool m_anyTexcoords = false;  // some primitive has TEXCOORD_0: the mesh carries texture coordinates
    std::optional<std::string> m_problem;
};

bool GltfMesh::localTransform(const tinygltf::Node& node, std::size_t index, glm::dmat4& local) {
    const std::string name = "nodes[" + std::to_string(index) + "]";
    auto finite = [](const std::vector<double>& values) {
        for (double v : values) {
            if (!std::isfinite(v) || std::fabs(v) > double(std::numeric_limits<float>::max())) return false;
        }
        return true;
    };
    if (!finite(node.matrix) || !finite(node.translation) || !finite(node.rotation) || !finite(node.scale)) {
        return fail(name + "'s transform must be finite as 32-bit floats");
    }
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) return fail(name + ".matrix must have 16 numbers");
        local = glm::make_mat4(node.matrix.data());  // both column-major
        if (glm::row(local, 3) != glm::dvec4(0.0, 0.0, 0.0, 1.0)) {
            return fail(name + ".matrix must be affine: its last row must be [0, 0, 0, 1]");
        }
        return true;
    }
    glm::dvec3 translation(0.0), scale(1.0);
    glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3) return fail(name + ".translation must have 3 numbers");
        translation = glm::make_vec3(node.translation.data());
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4) return fail(name + ".rotation must have 4 numbers");
        // glTF writes a quaternion x, y, z, w; glm's constructor takes w first.
        rotation = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double length = glm::length(rotation);
        if (!(length > 0.0)) return fail(name + ".rotation must not be zero");
        rotation = rotation / length;
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3) return fail(name + ".scale must have 3 numbers");
        scale = glm::make_vec3(node.scale.data());
    }
    local = glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation) * glm::scale(glm::dmat4(1.0), scale);
    return true;
}

// The default scene's nodes, depth first, each with its world transform. The
// hierarchy must be a tree (glTF requires it): a node reached twice, which a
// cycle or a shared child would give, is refused, so the walk ends and costs
// no more than the node count.
bool GltfMesh::collectInstances() {
    const std::size_t nodeCount = m_model.nodes.size();
    std::vector<int> roots;
    if (!m_model.scenes.empty()) {
        const int chosen = m_model.defaultScene >= 0 ? m_model.defaultScene : 0;
        if (chosen >= static_cast<int>(m_model.scenes.size())) {
            return fail("scene " + std::to_string(chosen) + " (the default) does not exist");
        }
        roots = m_model.scenes[chosen].nodes;
    } else {
        // No scene: every node that is no other's child is a root.
        std::vector<char> isChild(nodeCount, 0);
        for (const tinygltf::Node& node : m_model.nodes) {
            for (int child : node.children) {
                if (child >= 0 && static_cast<std::size_t>(child) < nodeCount) isChild[child] = 1;
            }
        }
        for (std::size_t i = 0; i < nodeCount; ++i) {
            if (!isChild[i]) roots.push_back(static_cast<int>(i));
        }
    }
    std::vector<char> reached(nodeCount, 0);
    std::vector<std::pair<int, glm::dmat4>> pending;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) pending.emplace_back(*it, glm::dmat4(1.0));
    while (!pending.empty()) {
        const auto [index, parent] = pending.back();
        pending.pop_back();
        if (index < 0 || static_cast<std::size_t>(index) >= nodeCount) {
            return fail("node " + std::to_string(index) + " does not exist");
        }
        if (reached[index]) {
            return fail("nodes[" + std::to_string(index) + "] is reached twice: the node hierarchy must be a tree");
        }
        reached[index] = 1;
        const tinygltf::Node& node = m_model.nodes[index];
        glm::dmat4 local(1.0);
        if (!localTransform(node, static_cast<std::size_t>(index), local)) return false;
        const glm::dmat4 world = parent * local;
        if (node.mesh >= 0) {
            if (static_cast<std::size_t>(node.mesh) >= m_model.meshes.size()) {
                return fail("nodes[" + std::to_string(index) + "].mesh: mesh " + std::to_string(node.mesh) +
                            " does not exist");
            }
            const double det = glm::determinant(glm::dmat3(world));
            if (det == 0.0 || !std::isfinite(det)) {
                return fail("nodes[" + std::to_string(index) + "]'s world transform is singular");
            }
            m_meshNodes.emplace_back(node.mesh, world);
        }
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) pending.emplace_back(*it, world);
    }
    return true;
}

// Checks one accessor against its buffer view and buffer, so that reading
// count elements at stride can never leave the buffer.
// maxCount, in the words of `limit`, bounds the count before anything is read.
bool GltfMesh::accessor(int index, int type, std::initializer_list<int> componentTypes, std::size_t maxCount,
                        const std::string& limit, const std::string& role, AccessorView& view) {
    const std::string name = role + " (accessors[" + std::to_string(index) + "])";
    if (index < 0 || static_cast<std::size_t>(index) >= m_model.accessors.size()) {
        return fail(role + ": accessor " + std::to_string(index) + " does not exist");
    }
    const tinygltf::Accessor& a = m_model.accessors[index];
    if (a.sparse.isSparse) return fail(name + " is sparse, which phongd does not read");
    if (a.type != type) {
        return fail(name + " must be " + (type == TINYGLTF_TYPE_VEC3 ? "VEC3" : type == TINYGLTF_TYPE_VEC2 ? "VEC2" : "SCALAR"));
    }
    bool componentOk = false;
    for (int c : componentTypes) componentOk = componentOk || a.componentType == c;
    if (!componentOk) {
        return fail(name + (type == TINYGLTF_TYPE_VEC3   ? " must hold 32-bit floats"
                            : type == TINYGLTF_TYPE_VEC2 ? " must hold 32-bit floats, or normalized unsigned bytes or shorts"
                                                         : " must hold unsigned bytes, shorts or ints"));
    }
    if (a.count == 0) return fail(name + " is empty");
    if (a.count > maxCount) {
        return fail(name + " has " + std::to_string(a.count) + " elements: " + limit);
    }
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m_model.bufferViews.size()) {
        return fail(name + " has no buffer view (phongd does not read all-zero accessors)");
    }
    const tinygltf::BufferView& bv = m_model.bufferViews[a.bufferView];
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m_model.buffers.size()) {
        return fail("bufferViews[" + std::to_string(a.bufferView) + "]: buffer " + std::to_string(bv.buffer) +
                    " does not exist");
    }
    const std::vector<unsigned char>& buffer = m_model.buffers[bv.buffer].data;
    if (bv.byteLength > buffer.size() || bv.byteOffset > buffer.size() - bv.byteLength) {
        return fail("bufferViews[" + std::to_string(a.bufferView) + "] reaches past the end of buffers[" +
                    std::to_string(bv.buffer) + "] (" + plural(buffer.size(), "byte") + ")");
    }
    const std::size_t element =
        componentSize(a.componentType) * (type == TINYGLTF_TYPE_VEC3 ? 3 : type == TINYGLTF_TYPE_VEC2 ? 2 : 1);
    const std::size_t stride = bv.byteStride != 0 ? bv.byteStride : element;
    if (stride < element || stride > bv.byteLength) {
        return fail("bufferViews[" + std::to_string(a.bufferView) + "].byteStride " + std::to_string(stride) +
                    " does not fit " + name);
    }
    // count ≤ maxCount and stride ≤ byteLength ≤ buffer size: no overflow.
    if (a.byteOffset > bv.byteLength || (a.count - 1) * stride + element > bv.byteLength - a.byteOffset) {
        return fail(name + " reads past the end of bufferViews[" + std::to_string(a.bufferView) + "] (" +
                    plural(bv.byteLength, "byte") + ")");
    }
    view.data = buffer.data() + bv.byteOffset + a.byteOffset;
    view.stride = stride;
    view.count = a.count;
    view.componentType = a.componentType;
    return true;
}

// Checks one primitive and counts what it gives, before anything is read.
bool GltfMesh::planPrimitive(const tinygltf::Primitive& primitive, const std::string& where, const glm::dmat4& world) {
    switch (primitive.mode) {
    case TINYGLTF_MODE_TRIANGLES:
    case TINYGLTF_MODE_TRIANGLE_STRIP:
    case TINYGLTF_MODE_TRIANGLE_FAN: break;
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP: return true;  // no surface to light: skipped
    default: return fail(where + ".mode " + std::to_string(primitive.mode) + " is not a glTF primitive mode");
    }
    Instance instance{&primitive, where, world, {}, {}, {}, {}, 0};
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) return fail(where + " has no POSITION attribute");
    const std::size_t maxVertices = static_cast<std::size_t>(m_limits.maxMeshVertices);
    const std::string vertexLimit = "a mesh may have at most " + std::to_string(maxVertices) + " vertices";
    if (!accessor(position->second, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, maxVertices, vertexLimit,
                  where + " POSITION", instance.positions)) {
        return false;
    }
    if (const auto normal = primitive.attributes.find("NORMAL"); normal != primitive.attributes.end()) {
        if (!accessor(normal->second, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, maxVertices, vertexLimit,
                      where + " NORMAL", instance.normals)) {
            return false;
        }
        if (instance.normals.count != instance.positions.count) {
            return fail(where + " NORMAL must have as many elements as POSITION");
        }
    }
    if (const auto uv = primitive.attributes.find("TEXCOORD_0"); uv != primitive.attributes.end()) {
        if (!accessor(uv->second, TINYGLTF_TYPE_VEC2,
                      {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                      maxVertices, vertexLimit, where + " TEXCOORD_0", instance.texcoords)) {
            return false;
        }
        if (instance.texcoords.count != instance.positions.count) {
            return fail(where + " TEXCOORD_0 must have as many elements as POSITION");
        }
    }
    std::size_t corners = instance.positions.count;
    if (primitive.indices >= 0) {
        if (!accessor(primitive.indices, TINYGLTF_TYPE_SCALAR,
                      {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                      static_cast<std::size_t>(m_limits.maxTriangles) * 3 + 2,
                      "a scene may have at most " + std::to_string(m_limits.maxTriangles) + " triangles",
                      where + " indices", instance.indices)) {
            return false;
        }
        corners = instance.indices.count;
    }
    if (primitive.mode == TINYGLTF_MODE_TRIANGLES) {
        if (corners % 3 != 0) return fail(where + " has " + std::to_string(corners) + " corners: not whole triangles");
        instance.triangles = corners / 3;
    } else {
        instance.triangles = corners >= 3 ? corners - 2 : 0;
    }
    m_instances.push_back(instance);
    return true;
}

// TEXCOORD_0's component c: a float, or a normalized unsigned byte or short.
float readTexcoord(int componentType, const unsigned char* at, int c) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return float(at[c]) / 255.0f;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t value;
        std::memcpy(&value, at + 2 * c, sizeof value);
        return float(value) / 65535.0f;
    }
    default: {
        float value;
        std::memcpy(&value, at + 4 * c, sizeof value);
        return value;
    }
    }
}

float readFloat(const unsigned char* at) {
    float value;
    std::memcpy(&value, at, sizeof value);
    return value;
}

std::uint32_t readIndex(const AccessorView& view, std::size_t i) {
    const unsigned char* at = view.data + i * view.stride;
    switch (view.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *at;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t value;
        std::memcpy(&value, at, sizeof value);
        return value;
    }
    default: {
        std::uint32_t value;
        std::memcpy(&value, at, sizeof value);
        return value;
    }
    }
}

// Appends one primitive, placed by its node, triangulated by its mode.
bool GltfMesh::emit(const Instance& instance, TriangleMesh& mesh) {
    const std::size_t base = mesh.positions.size() / 3;
    const std::size_t vertices = instance.positions.count;
    const glm::dmat3 normalFromMesh = glm::transpose(glm::inverse(glm::dmat3(instance.world)));
    // The arrays' room for this primitive at once (grown by push_back, a
    // large mesh's arrays were copied about once more over), still growing
    // geometrically across a mesh of many primitives.
    auto roomFor = [](auto& values, std::size_t more) {
        if (values.capacity() - values.size() < more) values.reserve(std::max(2 * values.capacity(), values.size() + more));
    };
    roomFor(mesh.positions, 3 * vertices);
    if (instance.normals.count > 0) roomFor(mesh.normals, 3 * vertices);
    if (m_anyTexcoords) roomFor(mesh.texcoords, 2 * vertices);
    roomFor(mesh.indices, 3 * instance.triangles);
    // A primitive its node leaves where it is (most files: no transform, or
    // an identity one) is read without placing each position: the same
    // floats, a float made a double and back being itself.
    const bool placed = instance.world == glm::dmat4(1.0) && !m_anyTexcoords
                            ? emitUnplacedVertices(instance, normalFromMesh, mesh)
                            : emitPlacedVertices(instance, normalFromMesh, mesh);
    if (!placed) return false;
    auto corner = [&](std::size_t i, std::uint32_t& out) {
        const std::uint32_t index = instance.indices.count > 0 ? readIndex(instance.indices, i) : static_cast<std::uint32_t>(i);
        if (index >= vertices) {
            return fail(instance.where + " indices: element " + std::to_string(i) + " is " + std::to_string(index) +
                        ", past the primitive's " + std::to_string(vertices) + " vertices");
        }
        out = static_cast<std::uint32_t>(base + index);
        return true;
    };
    // A mirroring node transform turns the winding inside out; swapping two
    // corners keeps the file's front faces in front.
    const bool mirrored = glm::determinant(glm::dmat3(instance.world)) < 0.0;
    if (instance.primitive->mode == TINYGLTF_MODE_TRIANGLES && instance.indices.count > 0 && !mirrored) {
        return emitListedTriangles(instance, base, mesh);
    }
    for (std::size_t t = 0; t < instance.triangles; ++t) {
        std::size_t c[3];
        switch (instance.primitive->mode) {
        case TINYGLTF_MODE_TRIANGLES: c[0] = 3 * t, c[1] = 3 * t + 1, c[2] = 3 * t + 2; break;
        case TINYGLTF_MODE_TRIANGLE_STRIP:  // glTF: {v_i, v_i+(1+i%2), v_i+(2-i%2)}
            c[0] = t, c[1] = t + 1 + t % 2, c[2] = t + 2 - t % 2;
            break;
        default: c[0] = t + 1, c[1] = t + 2, c[2] = 0; break;  // fan: {v_i+1, v_i+2, v_0}
        }
        std::uint32_t v[3];
        for (int k = 0; k < 3; ++k) {
            if (!corner(c[k], v[k])) return false;
        }
        if (mirrored) std::swap(v[1], v[2]);
        mesh.indices.insert(mesh.indices.end(), {v[0], v[1], v[2]});
    }
    return true;
}

bool GltfMesh::emitPlacedVertices(const Instance& instance, const glm::dmat3& normalFromMesh, TriangleMesh& mesh) {
    const std::size_t vertices = instance.positions.count;
    const double floatMax = double(std::numeric_limits<float>::max());
    for (std::size_t i = 0; i < vertices; ++i) {
        checkWorkBudget();
        const unsigned char* at = instance.positions.data + i * instance.positions.stride;
        const glm::dvec3 p(readFloat(at), readFloat(at + 4), readFloat(at + 8));
        const glm::dvec3 placed = glm::dvec3(instance.world * glm::dvec4(p, 1.0));
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(placed[c]) || std::fabs(placed[c]) > floatMax) {
                return fail(instance.where + " POSITION " + std::to_string(i) +
                            " is not finite as a 32-bit float once placed by its node");
            }
            mesh.positions.push_back(static_cast<float>(placed[c]));
        }
        if (instance.normals.count > 0) {
            glm::dvec3 normal;
            if (!placedNormal(instance, normalFromMesh, i, normal)) return false;
            for (int c = 0; c < 3; ++c) mesh.normals.push_back(static_cast<float>(normal[c]));
        }
        if (m_anyTexcoords) {  // a primitive without TEXCOORD_0 reads (0, 0): it has no texture (material())
            float uv[2] = {0.0f, 0.0f};
            if (instance.texcoords.count > 0) {
                const unsigned char* t = instance.texcoords.data + i * instance.texcoords.stride;
                for (int c = 0; c < 2; ++c) uv[c] = readTexcoord(instance.texcoords.componentType, t, c);
                if (!std::isfinite(uv[0]) || !std::isfinite(uv[1])) {
                    return fail(instance.where + " TEXCOORD_0 " + std::to_string(i) + " is not finite");
                }
            }
            mesh.texcoords.insert(mesh.texcoords.end(), {uv[0], uv[1]});
        }
    }
    return true;
}

bool GltfMesh::placedNormal(const Instance& instance, const glm::dmat3& normalFromMesh, std::size_t i,
                            glm::dvec3& normal) {
    const unsigned char* n = instance.normals.data + i * instance.normals.stride;
    normal = normalFromMesh * glm::dvec3(readFloat(n), readFloat(n + 4), readFloat(n + 8));
    const double length = glm::length(normal);
    if (!std::isfinite(length)) return fail(instance.where + " NORMAL " + std::to_string(i) + " is not finite");
    if (length > 0.0) normal /= length;  // a zero normal stays zero: it faces the viewer
    return true;
}

bool GltfMesh::emitUnplacedVertices(const Instance& instance, const glm::dmat3& normalFromMesh, TriangleMesh& mesh) {
    const std::size_t vertices = instance.positions.count;
    const std::size_t first = mesh.positions.size();
    const bool withNormals = instance.normals.count > 0;
    mesh.positions.resize(first + 3 * vertices);
    if (withNormals) mesh.normals.resize(first + 3 * vertices);
    float* positions = mesh.positions.data() + first;
    float* normals = withNormals ? mesh.normals.data() + first : nullptr;
    // The budget counted as emit's loop counts it, a unit a vertex, in blocks.
    constexpr std::size_t kBlock = 1024;
    for (std::size_t start = 0; start < vertices; start += kBlock) {
        const std::size_t end = std::min(vertices, start + kBlock);
        checkWorkBudget(end - start);
        for (std::size_t i = start; i < end; ++i) {
            const unsigned char* at = instance.positions.data + i * instance.positions.stride;
            for (int c = 0; c < 3; ++c) {
                const float p = readFloat(at + 4 * c);
                if (!std::isfinite(p)) {
                    return fail(instance.where + " POSITION " + std::to_string(i) +
                                " is not finite as a 32-bit float once placed by its node");
                }
                // + 0: a -0 placed by the identity matrix is +0 (its last term,
                // 0 · 1, is), and so it is here.
                positions[3 * i + c] = p + 0.0f;
            }
            if (withNormals) {
                // Through its matrix as the placed vertices' are (the identity's
                // inverse has signed zeros): the same floats.
                glm::dvec3 normal;
                if (!placedNormal(instance, normalFromMesh, i, normal)) return false;
                for (int c = 0; c < 3; ++c) normals[3 * i + c] = static_cast<float>(normal[c]);
            }
        }
    }
    return true;
}

bool GltfMesh::emitListedTriangles(const Instance& instance, std::size_t base, TriangleMesh& mesh) {
    const std::size_t vertices = instance.positions.count;
    const std::size_t corners = 3 * instance.triangles;
    const std::size_t first = mesh.indices.size();
    mesh.indices.resize(first + corners);
    std::uint32_t* out = mesh.indices.data() + first;
    std::size_t bad = corners;  // the first corner past the vertices, if any
    auto copy = [&](auto read) {
        for (std::size_t i = 0; i < corners; ++i) {
            const std::uint32_t index = read(instance.indices.data + i * instance.indices.stride);
            if (index >= vertices && bad == corners) bad = i;
            out[i] = static_cast<std::uint32_t>(base + index);
        }
    };
    switch (instance.indices.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: copy([](const unsigned char* at) { return std::uint32_t(*at); }); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        copy([](const unsigned char* at) {
            std::uint16_t value;
            std::memcpy(&value, at, sizeof value);
            return std::uint32_t(value);
        });
        break;
    default:
        copy([](const unsigned char* at) {
            std::uint32_t value;
            std::memcpy(&value, at, sizeof value);
            return value;
        });
        break;
    }
    if (bad != corners) {
        return fail(instance.where + " indices: element " + std::to_string(bad) + " is " +
                    std::to_string(readIndex(instance.indices, bad)) + ", past the primitive's " +
                    std::to_string(vertices) + " vertices");
    }
    return true;
}

// materials[i]'s baseColorTexture, where it has one, as the part's Od texture.
bool GltfMesh::baseColorTexture(int materialIndex, Material& material) {
    const tinygltf::TextureInfo& info = m_model.materials[std::size_t(materialIndex)].pbrMetallicRoughness.baseColorTexture;
    if (info.index < 0) return true;
    const std::string where = "materials[" + std::to_string(materialIndex) + "].pbrMetallicRoughness.baseColorTexture";
    if (info.texCoord != 0) return fail(where + " reads TEXCOORD_" + std::to_string(info.texCoord) + ": phongd reads TEXCOORD_0 only");
    std::string problem;
    material.colorTexture = m_textures.texture(info.index, problem);
    if (!material.colorTexture) return fail(where + ": " + problem);
    return true;
}

// Each primitive keeps its own material (MaterialMapping.h), one part per run
// of primitives that name the same; the first part's is the object's base.
bool GltfMesh::material(LoadedMesh& loaded) {
    std::size_t firstTriangle = 0;
    int previous = -2;
    for (const Instance& instance : m_instances) {
        const int index = instance.primitive->material;
        if (index >= 0 && static_cast<std::size_t>(index) >= m_model.materials.size()) {
            return fail(instance.where + ".material: material " + std::to_string(index) + " does not exist");
        }
        std::vector<MeshPart>& parts = loaded.mesh.parts;
        // A primitive without TEXCOORD_0 has nothing to read its material's
        // texture by: drawn in the material without it, a part of its own.
        const bool textured = instance.texcoords.count > 0;
        const int key = index < 0 ? -1 : 2 * index + (textured ? 1 : 0);
        if (key == previous) {
            parts.back().triangleCount += instance.triangles;
        } else {
            MeshPart part{firstTriangle, instance.triangles, Material{}};
            if (index >= 0) {
                if (auto bad = mapGltfMaterial(m_model, index, part.material)) return fail(*bad);
                if (textured && !baseColorTexture(index, part.material)) return false;
            }
            parts.push_back(part);
            previous = key;
        }
        firstTriangle += instance.triangles;
    }
    if (!loaded.mesh.parts.empty()) loaded.material = loaded.mesh.parts.front().material;
    if (loaded.mesh.parts.size() == 1) loaded.mesh.parts.clear();  // one material: the object's own
    return true;
}

LoadedMesh GltfMesh::build() {
    LoadedMesh loaded;
    auto refuse = [&]() {
        loaded.problem = MeshFileProblem{"gltf", *m_problem, {}};
        return loaded;
    };
    if (!m_model.extensionsRequired.empty()) {
        m_problem = "requires the extension " + m_model.extensionsRequired.front() + ", which phongd does not read";
        return refuse();
    }
    if (!collectInstances()) return refuse();
    for (const auto& [meshIndex, world] : m_meshNodes) {
        const tinygltf::Mesh& mesh = m_model.meshes[meshIndex];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const std::string where = "meshes[" + std::to_string(meshIndex) + "].primitives[" + std::to_string(p) + "]";
            if (!planPrimitive(mesh.primitives[p], where, world)) return refuse();
        }
    }
    // The limits, from the accessors' counts, before any vector is sized.
    std::size_t vertices = 0, triangles = 0;
    bool everyNormal = !m_instances.empty();
    for (const Instance& instance : m_instances) {
        vertices += instance.positions.count;
        triangles += instance.triangles;
        everyNormal = everyNormal && instance.normals.count > 0;
        if (vertices > static_cast<std::size_t>(m_limits.maxMeshVertices)) {
            m_problem = "its default scene holds more than " + std::to_string(m_limits.maxMeshVertices) +
                        " vertices, the most a mesh may have";
            return refuse();
        }
        if (triangles > static_cast<std::size_t>(m_limits.maxTriangles)) {
            m_problem = "its default scene holds more than " + std::to_string(m_limits.maxTriangles) +
                        " triangles, the most a scene may have";
            return refuse();
        }
    }
    if (triangles == 0) {
        m_problem = "its default scene has no triangles (points and lines are not drawn)";
        return refuse();
    }
    TriangleMesh& mesh = loaded.mesh;
    mesh.positions.reserve(3 * vertices);
    mesh.indices.reserve(3 * triangles);
    // Normals come from the file only where every primitive has them; else all
    // are computed (area-weighted), as for an inline mesh without normals.
    if (everyNormal) mesh.normals.reserve(3 * vertices);
    for (const Instance& instance : m_instances) m_anyTexcoords = m_anyTexcoords || instance.texcoords.count > 0;
    if (m_anyTexcoords) mesh.texcoords.reserve(2 * vertices);
    for (Instance& instance : m_instances) {
        if (!everyNormal) instance.normals.count = 0;
        if (!emit(instance, mesh)) {
            loaded.mesh = TriangleMesh{};
            return refuse();
        }
    }
    if (!material(loaded)) {
        loaded.mesh = TriangleMesh{};
        return refuse();
    }
    return loaded;
}

}  // namespace

LoadedMesh loadGltf(std::string_view bytes, const Limits& limits) { return loadGltf(bytes, EmptyFileSet{}, "", limits); }

LoadedMesh loadGltf(std::string_view bytes, const FileSet& files, std::string_view name, const Limits& limits) {
    LoadedMesh loaded;
    auto refuse = [&](std::string detail) {
        loaded.problem = MeshFileProblem{"gltf", std::move(detail), {}};
        return loaded;
    };
    // tinygltf takes sizes as unsigned int.
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) return refuse("is larger than 4 GiB");

    // The JSON a .glb holds in its first chunk, or the whole of a .gltf.
    const bool binary = bytes.size() >= 4 && [&] {
        std::uint32_t magic;
        std::memcpy(&magic, bytes.data(), 4);
        return magic == kGlbMagic;
    }();
    std::string_view description = bytes;
    std::size_t jsonEnd = 0;  // a .glb's: where its JSON chunk ends
    if (binary) {
        std::uint32_t header[5];
        if (bytes.size() < sizeof header) return refuse("is a .glb too short for its header");
        std::memcpy(header, bytes.data(), sizeof header);
        if (header[1] != 2) return refuse("is a .glb of version " + std::to_string(header[1]) + ", not 2");
        if (header[4] != kGlbJsonChunk || header[3] > bytes.size() - sizeof header) {
            return refuse("is a .glb whose first chunk is not JSON within the file");
        }
        description = bytes.substr(sizeof header, header[3]);
        // Its declared length within the file and past the JSON, or tinygltf refuses it at once.
        if (header[2] >= sizeof header + header[3] && header[2] <= bytes.size()) jsonEnd = sizeof header + header[3];
    } else if (bytes.empty() || (bytes.front() != '{' && bytes.front() != ' ' && bytes.front() != '\n' &&
                                 bytes.front() != '\r' && bytes.front() != '\t')) {
        return refuse("is neither a .glb (magic \"glTF\") nor a .gltf (a JSON object)");
    }
    DescriptionCheck check(limits.maxJsonDepth);
    if (!json::sax_parse(budgetedBegin(description), budgetedEnd(description), &check) || !check.problem.empty()) {
        return refuse(check.problem.empty() ? "is not valid JSON" : check.problem);
    }
    // Before tinygltf decodes a data: buffer whole.
    if (auto unused = check.use.unusedDataBuffer()) return refuse(*unused);

    // Every uri naming a file resolves to a file of the set, or the asset is refused here.
    ExternalFiles external;
    for (const FileReference& reference : check.references) {
        const ResolvedName resolved = resolveUriReference(name, reference.uri);
        if (resolved.problem) return refuse(reference.where + " \"" + reference.uri.substr(0, 200) + "\" " + *resolved.problem);
        std::string problem;
        const std::string* file = files.find(resolved.name, problem);
        if (!file) {
            loaded.problem = MeshFileProblem{"gltf",
                                             reference.where + " names the file \"" + resolved.name +
                                                 "\", which is not among the scene's files" +
                                                 (problem.empty() ? "" : ": " + problem),
                                             resolved.name};
            return loaded;
        }
        external.byPath.emplace(tinygltfPathOf(reference.uri), file);
    }

    // tinygltf would decode each data: URI inside itself, past any deadline:
    // phongd decodes them under the budget, and tinygltf reads them as files.
    DecodedDataUris decoded;
    std::string rewritten;  // the asset with its data: URIs taken out
    if (check.dataUris > 0 && (!binary || jsonEnd > 0)) {
        decoded = decodeDataUris(description, [&](const std::string& file) { return external.byPath.count(file) != 0; });
        if (!decoded.problem.empty()) return refuse(decoded.problem);
        for (const auto& [file, content] : decoded.files) external.byPath.emplace(file, &content);
        rewritten = binary ? glbWithJson(bytes, jsonEnd, std::move(decoded.description)) : std::move(decoded.description);
        bytes = rewritten;
    }

    tinygltf::TinyGLTF reader;
    GltfImageBytes images;  // decoded later, only those a material uses (GltfTextures.h)
    reader.SetImageLoader(&keepImageBytes, &images);
    reader.SetFsCallbacks({&externalFileExists, &externalFilePath, &readExternalFile, &writeNoFile, &external});
    tinygltf::Model model;
    std::string error, warning;
    const bool ok =
        binary ? reader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()), "")
               : reader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                            static_cast<unsigned int>(bytes.size()), "");
    if (!ok) return refuse("is not a glTF 2.0 asset phongd can read: " + firstLine(error.empty() ? warning : error));
    return GltfMesh(model, images, limits).build();
}

}  // namespace phongd
